// Checkpoints of a consolidation run, taken between target phis and, by wall time, at safe points inside a target:
// the run's identity and scene, the index of the next target (or of the one in progress), the step count, the
// checksums of the measurement files written so far, the whole particle state and the contact histories (inside a
// target: the system's exact state, the stage's progress and the measurement so far), in a binary file written
// atomically (a crash while writing leaves the previous checkpoint) and closed by an XXH3-128 checksum of
// everything before it. Reading verifies the checksum (a bit flip anywhere is
// refused), the identity (a checkpoint of another scene, seed, law or gelmech version cannot continue this run)
// and the state itself (array sizes, unique ids, finite values, radii and masses > 0, known motion modes and
// groups, contacts between existing particles), so a resume either continues exactly or says why it cannot.
//
// Layout (format 3): "GELMCKPT", u32 format, u64 header length, header JSON, binary arrays (u64 length + data
// each: id, x, v, omega, f, torque, radius, mass, mode, group, image, contact records; inside a target, then the
// exact state's x0, step0, x_build, history, history_j, active, partner forces, and the relaxed state's snapshot:
// id ... image and its coordination numbers), 16 checksum bytes. Format 2 (between targets only, the same arrays)
// is read as well.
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
#include "gelmech/protocol/measurement_json.hpp"
#include "gelmech/protocol/scene.hpp"

namespace gelmech::protocol {

namespace detail {
inline constexpr char checkpoint_magic[8] = {'G', 'E', 'L', 'M', 'C', 'K', 'P', 'T'};
inline constexpr std::uint32_t checkpoint_version = 3;
inline constexpr std::uint32_t checkpoint_oldest_readable = 2;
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

namespace detail {
inline void put_particles(std::string& bytes, const dem::particles<double>& p) {
  put_vector(bytes, p.id);
  put_vector(bytes, p.x);
  put_vector(bytes, p.v);
  put_vector(bytes, p.omega);
  put_vector(bytes, p.f);
  put_vector(bytes, p.torque);
  put_vector(bytes, p.radius);
  put_vector(bytes, p.mass);
  put_vector(bytes, p.mode);
  put_vector(bytes, p.group);
  put_vector(bytes, p.image);
}
inline void get_particles(byte_reader& rd, dem::particles<double>& p, std::uint64_t n) {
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
  p.type.assign(n, 0);  // the experiment's scenes have one material: the format stores no types
}
// A target's progress as JSON: the stage's own fields and the measurement so far, whose costs are the target's
// costs so far (the snapshot goes to the binary part).
inline nlohmann::json progress_json(const target_progress& t) {
  phi_measurement m = t.measurement;
  m.costs = t.costs;
  return {{"stage", t.stage},       {"h_start", t.h_start}, {"planned", t.planned},   {"done", t.done},
          {"relax_steps", t.relax_steps}, {"quiet", t.quiet}, {"h_ref", t.h_ref},   {"increment", t.increment},
          {"modulus", t.modulus},   {"base", t.base},       {"measurement", to_json(m)}};
}
inline target_progress progress_from(const nlohmann::json& j) {
  target_progress t;
  t.stage = j.at("stage").get<std::string>();
  t.h_start = j.at("h_start").get<double>();
  t.planned = j.at("planned").get<std::uint64_t>();
  t.done = j.at("done").get<std::uint64_t>();
  t.relax_steps = j.at("relax_steps").get<std::uint64_t>();
  t.quiet = j.at("quiet").get<bool>();
  t.h_ref = j.at("h_ref").get<double>();
  t.increment = j.at("increment").get<int>();
  t.modulus = j.at("modulus").get<double>();
  t.base = j.at("base").get<double>();
  t.measurement = phi_measurement_from(j.at("measurement"));
  t.costs = t.measurement.costs;
  t.measurement.costs = {};
  return t;
}
}  // namespace detail

/// Writes the run state of a consolidation<Law, Thermostat> (between target phis, or inside one: st.inside) to
/// path, atomically.
/// `measurement_checksums` are those of the measurement files written so far (one per target done).
template <class Consolidation>
void write_checkpoint(const std::string& path, const scene& sc, const typename Consolidation::state_type& st,
                      const std::vector<std::string>& measurement_checksums) {
  using record = typename Consolidation::record_type;
  constexpr const char* where = "gelmech::protocol::write_checkpoint";
  static_assert(std::is_empty_v<decltype(st.exact.terms)>,
                "the experiment's force terms (thermostats) keep no records; a term with records needs them saved here");
  if (measurement_checksums.size() != st.next_target)
    throw_invalid_argument(where, "measurement_checksums.size()", measurement_checksums.size(),
                           ("must equal the targets done, " + std::to_string(st.next_target)).c_str());
  const auto& p = st.particles;
  for (std::size_t i = 0; i < p.type.size(); ++i)
    if (p.type[i] != 0)
      throw_invalid_argument(where, ("material type of particle id " + std::to_string(p.id[i])).c_str(), p.type[i],
                             "is not 0: the experiment's checkpoint holds scenes of one material");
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
  const auto& e = st.exact;
  const auto& snap = st.inside ? st.inside->measurement.snapshot : dem::particles<double>{};
  if (st.inside) {
    header["inside"] = detail::progress_json(*st.inside);
    header["exact"] = {{"builds", e.builds},
                       {"list_fingerprint", e.list_fingerprint},
                       {"history", e.history.size()},
                       {"history_j", e.history_j.size()},
                       {"entries", e.active.size()},
                       {"snapshot_particles", snap.size()},
                       {"snapshot_coordination", st.inside->measurement.snapshot_coordination.size()}};
  }
  const std::string hj = header.dump();
  std::string bytes(detail::checkpoint_magic, sizeof(detail::checkpoint_magic));
  detail::put(bytes, detail::checkpoint_version);
  detail::put(bytes, static_cast<std::uint64_t>(hj.size()));
  bytes += hj;
  detail::put_particles(bytes, p);
  detail::put_vector(bytes, st.contacts);
  if (st.inside) {
    detail::put_vector(bytes, e.x0);
    detail::put_vector(bytes, e.step0);
    detail::put_vector(bytes, e.x_build);
    detail::put_vector(bytes, e.history);
    detail::put_vector(bytes, e.history_j);
    detail::put_vector(bytes, e.active);
    detail::put_vector(bytes, e.partner_forces);
    detail::put_particles(bytes, snap);
    detail::put_vector(bytes, st.inside->measurement.snapshot_coordination);
  }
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
  if (version < detail::checkpoint_oldest_readable || version > detail::checkpoint_version)
    in.fail("has format version " + std::to_string(version) + ", this build reads " +
            std::to_string(detail::checkpoint_oldest_readable) + " to " + std::to_string(detail::checkpoint_version) +
            " (rerun the study without --resume)");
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
  std::uint64_t n_snapshot = 0, n_coordination = 0, n_history = 0, n_history_j = 0, n_entries = 0;
  if (version >= 3 && header.contains("inside")) {
    try {
      st.inside = detail::progress_from(header.at("inside"));
      const auto& x = header.at("exact");
      st.exact.builds = x.at("builds").get<std::uint64_t>();
      st.exact.list_fingerprint = x.at("list_fingerprint").get<std::uint64_t>();
      n_history = x.at("history").get<std::uint64_t>();
      n_history_j = x.at("history_j").get<std::uint64_t>();
      n_entries = x.at("entries").get<std::uint64_t>();
      n_snapshot = x.at("snapshot_particles").get<std::uint64_t>();
      n_coordination = x.at("snapshot_coordination").get<std::uint64_t>();
    } catch (const nlohmann::json::exception&) {
      rd.fail("has a header whose state inside a target does not read back");
    }
    const auto& stage = st.inside->stage;
    if (stage != "flocculate" && stage != "compress" && stage != "relax" && stage != "test")
      rd.fail("is inside a target at an unknown stage \"" + stage + "\"");
    if (stage == "flocculate" && (st.next_target != 0 || !(sc.flocculate_time > 0)))
      rd.fail("is inside a flocculation stage, which only a scene with flocculate_time > 0 runs, before target 0");
    if (st.next_target >= sc.phi_targets.size())
      rd.fail("is inside target " + std::to_string(st.next_target) + " of " + std::to_string(sc.phi_targets.size()));
    if (ncontacts != 0) rd.fail("is inside a target and also holds contact records");
  } else if (st.next_target < 1 || st.next_target > sc.phi_targets.size()) {
    rd.fail("says the next target is " + std::to_string(st.next_target) + " of " +
            std::to_string(sc.phi_targets.size()) + " (a checkpoint is written after each target)");
  }
  if (out.measurement_checksums.size() != st.next_target)
    rd.fail("lists " + std::to_string(out.measurement_checksums.size()) + " measurement checksums for " +
            std::to_string(st.next_target) + " targets done");
  auto& p = st.particles;
  detail::get_particles(rd, p, n);
  rd.get_vector(st.contacts, ncontacts, "contact");
  if (st.inside) {
    auto& e = st.exact;
    rd.get_vector(e.x0, 3 * n, "x0");
    rd.get_vector(e.step0, n, "step0");
    rd.get_vector(e.x_build, 3 * n, "x_build");
    rd.get_vector(e.history, n_history, "history");
    rd.get_vector(e.history_j, n_history_j, "history_j");
    rd.get_vector(e.active, n_entries, "active");
    rd.get_vector(e.partner_forces, 6 * n_entries, "partner force");
    auto& m = st.inside->measurement;
    detail::get_particles(rd, m.snapshot, n_snapshot);
    rd.get_vector(m.snapshot_coordination, n_coordination, "snapshot coordination");
    e.state = p;
    e.step = st.step;
    for (const auto* a : {&e.x0, &e.x_build, &e.history, &e.history_j, &e.partner_forces})
      for (const double v : *a)
        if (!std::isfinite(v)) rd.fail("has an exact state (positions, histories or forces) that is not finite");
    for (const auto a : e.active)
      if (a > 2) rd.fail("has a contact flag " + std::to_string(a) + " (0, 1 or 2)");
    for (const auto s0 : e.step0)
      if (s0 > st.step) rd.fail("has a prescribed particle's reference step after the saved step");
    for (const double v : m.snapshot.x)
      if (!std::isfinite(v)) rd.fail("has a snapshot position that is not finite");
    // the list is rebuilt from the build positions: inside the run's box (they were wrapped into it)
    const dem::box<double> build_box = scene_box(sc);
    for (std::size_t i = 0; i < e.x_build.size(); ++i) {
      const int k = int(i % 3);
      if (!(e.x_build[i] >= build_box.lo[k] - build_box.length(k) && e.x_build[i] <= build_box.hi[k] + build_box.length(k)))
        rd.fail("has a build position outside the run's box (coordinate " + std::to_string(k) + " = " +
                gelmech::detail::format_value(e.x_build[i]) + ")");
    }
  }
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
