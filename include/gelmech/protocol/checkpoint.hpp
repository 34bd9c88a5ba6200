// Checkpoints of a consolidation run, taken between target phis: the run's identity and scene, the index of the
// next target, the step count, the checksums of the measurement files written so far, the whole particle state and
// the contact histories, in a binary file written atomically (a crash while writing leaves the previous checkpoint)
// and closed by an XXH3-128 checksum of everything before it. Reading verifies the checksum (a bit flip anywhere is
// refused), the identity (a checkpoint of another scene, seed, law or gelmech version cannot continue this run)
// and the state itself (array sizes, unique ids, finite values, radii and masses > 0, known motion modes and
// groups, contacts between existing particles), so a resume either continues exactly or says why it cannot.
//
// Layout (format 2): "GELMCKPT", u32 format, u64 header length, header JSON, binary arrays (u64 length + data
// each: id, x, v, omega, f, torque, radius, mass, mode, group, image, contact records), 16 checksum bytes.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/io/atomic_file.hpp"
#include "gelmech/protocol/build.hpp"
#include "gelmech/protocol/consolidation.hpp"
#include "gelmech/protocol/integrity.hpp"
#include "gelmech/protocol/scene.hpp"

namespace gelmech::protocol {

namespace detail {
inline constexpr char checkpoint_magic[8] = {'G', 'E', 'L', 'M', 'C', 'K', 'P', 'T'};
inline constexpr std::uint32_t checkpoint_version = 2;
inline constexpr std::size_t checksum_size = 16;

template <class T>
void put(std::string& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void put_vector(std::string& out, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  put(out, static_cast<std::uint64_t>(v.size()));
  if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
}

/// Reads from a checked byte string; every read past its end is "truncated", naming the file.
class byte_reader {
 public:
  byte_reader(std::string_view bytes, std::string path) : b_(bytes), path_(std::move(path)) {}
  template <class T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
  }
  std::string_view take(std::size_t n) {
    need(n);
    const auto s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  template <class T>
  void get_vector(std::vector<T>& v, std::uint64_t expected, const char* what) {
    std::uint64_t n = 0;
    get(n);
    if (n != expected)
      fail(std::string("has ") + std::to_string(n) + " " + what + " entries where its header says " +
           std::to_string(expected));
    if (n > (b_.size() - pos_) / sizeof(T)) fail("is truncated");
    v.resize(static_cast<std::size_t>(n));
    if (n) std::memcpy(v.data(), b_.data() + pos_, static_cast<std::size_t>(n) * sizeof(T));
    pos_ += static_cast<std::size_t>(n) * sizeof(T);
  }
  bool at_end() const noexcept { return pos_ == b_.size(); }
  [[noreturn]] void fail(const std::string& what) const {
    throw runtime_error("gelmech::protocol::read_checkpoint: " + path_ + " " + what);
  }

 private:
  void need(std::size_t n) const {
    if (n > b_.size() - pos_) fail("is truncated");
  }
  std::string_view b_;
  std::string path_;
  std::size_t pos_ = 0;
};

/// "mu = 0.4 in the file, 0.5 in this run" for the first scene key that differs ("" if none).
inline std::string first_scene_difference(const nlohmann::json& saved, const nlohmann::json& mine) {
  if (!saved.is_object()) return "the file's scene is not a JSON object";
  for (auto it = mine.begin(); it != mine.end(); ++it) {
    const auto s = saved.find(it.key());
    if (s == saved.end()) return it.key() + " is missing in the file";
    if (*s != it.value()) return it.key() + " = " + s->dump() + " in the file, " + it.value().dump() + " in this run";
  }
  for (auto it = saved.begin(); it != saved.end(); ++it)
    if (!mine.contains(it.key())) return it.key() + " is in the file but not a parameter of this run";
  return "";
}
}  // namespace detail

/// Writes the run state of a consolidation<Law, Thermostat> (between target phis) to path, atomically.
/// `measurement_checksums` are those of the measurement files written so far (one per target done).
template <class Consolidation>
void write_checkpoint(const std::string& path, const scene& sc, const typename Consolidation::state_type& st,
                      const std::vector<std::string>& measurement_checksums) {
  using record = typename Consolidation::record_type;
  constexpr const char* where = "gelmech::protocol::write_checkpoint";
  if (measurement_checksums.size() != st.next_target)
    throw_invalid_argument(where, "measurement_checksums.size()", measurement_checksums.size(),
                           ("must equal the targets done, " + std::to_string(st.next_target)).c_str());
  const auto& p = st.particles;
  for (std::size_t i = 0; i < p.type.size(); ++i)
    if (p.type[i] != 0)
      throw_invalid_argument(where, ("material type of particle id " + std::to_string(p.id[i])).c_str(), p.type[i],
                             "is not 0: the experiment's checkpoint (version 1) holds scenes of one material");
  nlohmann::json header;
  header["identity"] =
      identity_of<typename Consolidation::law_type, typename Consolidation::thermostat_type>(sc).to_json();
  header["scene"] = to_json(sc);
  header["next_target"] = st.next_target;
  header["step"] = st.step;
  header["measurement_checksums"] = measurement_checksums;
  header["particles"] = p.size();
  header["contacts"] = st.contacts.size();
  header["record_bytes"] = sizeof(record);
  const std::string hj = header.dump();
  std::string bytes(detail::checkpoint_magic, sizeof(detail::checkpoint_magic));
  detail::put(bytes, detail::checkpoint_version);
  detail::put(bytes, static_cast<std::uint64_t>(hj.size()));
  bytes += hj;
  detail::put_vector(bytes, p.id);
  detail::put_vector(bytes, p.x);
  detail::put_vector(bytes, p.v);
  detail::put_vector(bytes, p.omega);
  detail::put_vector(bytes, p.f);
  detail::put_vector(bytes, p.torque);
  detail::put_vector(bytes, p.radius);
  detail::put_vector(bytes, p.mass);
  detail::put_vector(bytes, p.mode);
  detail::put_vector(bytes, p.group);
  detail::put_vector(bytes, p.image);
  detail::put_vector(bytes, st.contacts);
  bytes += checksum_bytes(bytes);
  io::write_file_atomically(path, [&](std::ostream& os) { os.write(bytes.data(), std::streamsize(bytes.size())); });
}

/// A checkpoint as read back: the state and the measurement checksums it vouches for.
template <class Consolidation>
struct checkpoint_data {
  typename Consolidation::state_type state;
  std::vector<std::string> measurement_checksums;
};

/// Reads a checkpoint written by write_checkpoint for the same run (scene, seed, law, thermostat, gelmech version).
/// Throws gelmech::runtime_error for a missing, truncated, corrupt (checksum) or inconsistent file, and
/// gelmech::invalid_argument for a file of another run, saying what differs.
template <class Consolidation>
checkpoint_data<Consolidation> read_checkpoint(const std::string& path, const scene& sc) {
  using record = typename Consolidation::record_type;
  constexpr const char* where = "gelmech::protocol::read_checkpoint";
  std::string bytes;
  {
    std::ifstream is(path, std::ios::binary);
    if (!is) throw runtime_error(std::string(where) + ": cannot open " + path);
    std::ostringstream ss;
    ss << is.rdbuf();
    if (is.bad()) throw runtime_error(std::string(where) + ": cannot read " + path);
    bytes = std::move(ss).str();
  }
  detail::byte_reader in(bytes, path);
  if (bytes.size() < sizeof(detail::checkpoint_magic) ||
      std::memcmp(bytes.data(), detail::checkpoint_magic, sizeof(detail::checkpoint_magic)) != 0)
    in.fail("is not a gelmech checkpoint");
  in.take(sizeof(detail::checkpoint_magic));
  std::uint32_t version = 0;
  in.get(version);
  if (version != detail::checkpoint_version)
    in.fail("has format version " + std::to_string(version) + ", this build reads " +
            std::to_string(detail::checkpoint_version) + " (rerun the study without --resume)");
  if (bytes.size() < sizeof(detail::checkpoint_magic) + 4 + 8 + detail::checksum_size) in.fail("is truncated");
  const std::string_view body(bytes.data(), bytes.size() - detail::checksum_size);
  if (checksum_bytes(body) != bytes.substr(body.size()))
    in.fail("is corrupt: its checksum does not match its contents (truncated, or changed after it was written)");
  detail::byte_reader rd(body, path);
  rd.take(sizeof(detail::checkpoint_magic) + sizeof(version));
  std::uint64_t hlen = 0;
  rd.get(hlen);
  if (hlen > body.size()) rd.fail("is truncated");
  const auto header = nlohmann::json::parse(rd.take(static_cast<std::size_t>(hlen)), nullptr, false);
  if (header.is_discarded() || !header.is_object()) rd.fail("has a corrupt header");

  // Identity first: a file of another run is a usage error, said precisely.
  const auto mine =
      identity_of<typename Consolidation::law_type, typename Consolidation::thermostat_type>(sc);
  const auto saved = run_identity::from_json(header.value("identity", nlohmann::json{}), path);
  if (saved.scene_hash != mine.scene_hash && saved.version == mine.version) {
    scene theirs;
    try {
      apply_json(theirs, header.at("scene"));
    } catch (const std::exception&) {
      rd.fail("has a scene that does not read back");
    }
    const auto diff = detail::first_scene_difference(identity_scene_json(theirs), identity_scene_json(sc));
    if (!diff.empty())
      throw_invalid_argument(where, "checkpoint", path.c_str(), ("belongs to a different scene: " + diff).c_str());
  }
  if (const auto why = mine.mismatch(saved); !why.empty())
    throw_invalid_argument(where, "checkpoint", path.c_str(), ("belongs to another run: it " + why).c_str());

  checkpoint_data<Consolidation> out;
  auto& st = out.state;
  std::uint64_t n = 0, ncontacts = 0, record_bytes = 0;
  try {
    st.next_target = header.at("next_target").get<std::size_t>();
    st.step = header.at("step").get<std::uint64_t>();
    out.measurement_checksums = header.at("measurement_checksums").get<std::vector<std::string>>();
    n = header.at("particles").get<std::uint64_t>();
    ncontacts = header.at("contacts").get<std::uint64_t>();
    record_bytes = header.at("record_bytes").get<std::uint64_t>();
  } catch (const nlohmann::json::exception&) {
    rd.fail("has a header without the run state's fields");
  }
  if (record_bytes != sizeof(record)) rd.fail("holds contact records of another size (another contact law)");
  if (st.next_target < 1 || st.next_target > sc.phi_targets.size())
    rd.fail("says the next target is " + std::to_string(st.next_target) + " of " +
            std::to_string(sc.phi_targets.size()) + " (a checkpoint is written after each target)");
  if (out.measurement_checksums.size() != st.next_target)
    rd.fail("lists " + std::to_string(out.measurement_checksums.size()) + " measurement checksums for " +
            std::to_string(st.next_target) + " targets done");
  auto& p = st.particles;
  rd.get_vector(p.id, n, "id");
  rd.get_vector(p.x, 3 * n, "x");
  rd.get_vector(p.v, 3 * n, "v");
  rd.get_vector(p.omega, 3 * n, "omega");
  rd.get_vector(p.f, 3 * n, "f");
  rd.get_vector(p.torque, 3 * n, "torque");
  rd.get_vector(p.radius, n, "radius");
  rd.get_vector(p.mass, n, "mass");
  rd.get_vector(p.mode, n, "mode");
  rd.get_vector(p.group, n, "group");
  rd.get_vector(p.image, 3 * n, "image");
  rd.get_vector(st.contacts, ncontacts, "contact");
  p.type.assign(n, 0);  // the experiment's scenes have one material: the format (version 1) stores no types
  if (!rd.at_end()) rd.fail("has bytes after its contact records");

  // The state itself (a valid checksum over a state this run cannot have written is still refused).
  std::set<std::int64_t> ids;
  std::int64_t free_particles = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!ids.insert(p.id[i]).second) rd.fail("repeats particle id " + std::to_string(p.id[i]));
    if (!(p.radius[i] > 0 && std::isfinite(p.radius[i])) || !(p.mass[i] > 0 && std::isfinite(p.mass[i])))
      rd.fail("has particle " + std::to_string(p.id[i]) + " with a radius or mass that is not finite and > 0");
    const auto mode = static_cast<std::uint8_t>(p.mode[i]);
    if (mode > static_cast<std::uint8_t>(dem::motion::prescribed))
      rd.fail("has particle " + std::to_string(p.id[i]) + " with an unknown motion mode " + std::to_string(mode));
    if (p.group[i] != network && p.group[i] != bottom_wall && p.group[i] != top_wall)
      rd.fail("has particle " + std::to_string(p.id[i]) + " in an unknown group " + std::to_string(p.group[i]));
    free_particles += p.group[i] == network;
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(p.x[3 * i + k]) || !std::isfinite(p.v[3 * i + k]) || !std::isfinite(p.omega[3 * i + k]) ||
          !std::isfinite(p.f[3 * i + k]) || !std::isfinite(p.torque[3 * i + k]))
        rd.fail("has particle " + std::to_string(p.id[i]) + " with a position, velocity or force that is not finite");
  }
  // Positions near the run's box: the kernel wraps periodic coordinates into it at neighbour-list rebuilds, so
  // between rebuilds one may have left it by up to half a skin; more than a box length outside, no run goes.
  const dem::box<double> run_box = scene_box(sc);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!(p.x[3 * i + k] >= run_box.lo[k] - run_box.length(k) &&
            p.x[3 * i + k] <= run_box.hi[k] + run_box.length(k)))
        rd.fail("has particle " + std::to_string(p.id[i]) + " outside the run's box (coordinate " +
                std::to_string(k) + " = " + gelmech::detail::format_value(p.x[3 * i + k]) + ")");
  if (free_particles != sc.n)
    rd.fail("holds " + std::to_string(free_particles) + " free particles, the scene " + std::to_string(sc.n));
  for (const auto& r : st.contacts) {
    if (r.id_i == r.id_j || !ids.count(r.id_i) || !ids.count(r.id_j))
      rd.fail("has a contact between particles " + std::to_string(r.id_i) + " and " + std::to_string(r.id_j) +
              " that are not two of its particles");
    for (const auto h : r.history)
      if (!std::isfinite(h)) rd.fail("has a contact history that is not finite");
    for (const auto h : r.history_j)
      if (!std::isfinite(h)) rd.fail("has a contact history that is not finite");
  }
  return out;
}

}  // namespace gelmech::protocol
