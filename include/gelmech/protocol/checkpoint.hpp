// Checkpoints of a consolidation run, taken between target phis: the scene (JSON), the index of the next target,
// the step count and the whole particle state and contact histories, in a binary file written atomically (a crash
// while writing leaves the previous checkpoint). Reading checks the magic, the format version, the history size and
// that the file's scene is the run's, so a checkpoint cannot continue a different experiment.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <istream>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/io/atomic_file.hpp"
#include "gelmech/protocol/consolidation.hpp"
#include "gelmech/protocol/scene.hpp"

namespace gelmech::protocol {

namespace detail {
inline constexpr char checkpoint_magic[8] = {'G', 'E', 'L', 'M', 'C', 'K', 'P', 'T'};
inline constexpr std::uint32_t checkpoint_version = 1;

template <class T>
void put(std::ostream& os, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  os.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void put_vector(std::ostream& os, const std::vector<T>& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  put(os, static_cast<std::uint64_t>(v.size()));
  if (!v.empty()) os.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
void get(std::istream& is, T& v, const std::string& path) {
  is.read(reinterpret_cast<char*>(&v), sizeof(T));
  if (!is) throw runtime_error("gelmech::protocol::read_checkpoint: " + path + " is truncated");
}
template <class T>
void get_vector(std::istream& is, std::vector<T>& v, const std::string& path, std::uint64_t max_size) {
  std::uint64_t n = 0;
  get(is, n, path);
  if (n > max_size) throw runtime_error("gelmech::protocol::read_checkpoint: " + path + " has a corrupt array size");
  v.resize(static_cast<std::size_t>(n));
  if (n) is.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
  if (!is) throw runtime_error("gelmech::protocol::read_checkpoint: " + path + " is truncated");
}
}  // namespace detail

/// Writes the run state of `run` (between target phis) to path, atomically.
template <class Consolidation>
void write_checkpoint(const std::string& path, const scene& sc, const typename Consolidation::state_type& st) {
  using record = typename Consolidation::record_type;
  io::write_file_atomically(path, [&](std::ostream& os) {
    os.write(detail::checkpoint_magic, sizeof(detail::checkpoint_magic));
    detail::put(os, detail::checkpoint_version);
    detail::put(os, static_cast<std::uint32_t>(sizeof(record)));
    const std::string js = to_json(sc).dump();
    detail::put(os, static_cast<std::uint64_t>(js.size()));
    os.write(js.data(), static_cast<std::streamsize>(js.size()));
    detail::put(os, static_cast<std::uint64_t>(st.next_target));
    detail::put(os, st.step);
    const auto& p = st.particles;
    detail::put_vector(os, p.id);
    detail::put_vector(os, p.x);
    detail::put_vector(os, p.v);
    detail::put_vector(os, p.omega);
    detail::put_vector(os, p.f);
    detail::put_vector(os, p.torque);
    detail::put_vector(os, p.radius);
    detail::put_vector(os, p.mass);
    detail::put_vector(os, p.mode);
    detail::put_vector(os, p.group);
    detail::put_vector(os, p.image);
    detail::put_vector(os, st.contacts);
  });
}

/// Reads a checkpoint written by write_checkpoint for the same scene and law; throws gelmech::runtime_error for a
/// missing, truncated or foreign file, gelmech::invalid_argument if it belongs to another scene.
template <class Consolidation>
typename Consolidation::state_type read_checkpoint(const std::string& path, const scene& sc) {
  using record = typename Consolidation::record_type;
  constexpr const char* where = "gelmech::protocol::read_checkpoint";
  std::ifstream is(path, std::ios::binary);
  if (!is) throw runtime_error(std::string(where) + ": cannot open " + path);
  char magic[8];
  is.read(magic, 8);
  if (!is || std::memcmp(magic, detail::checkpoint_magic, 8) != 0)
    throw runtime_error(std::string(where) + ": " + path + " is not a gelmech checkpoint");
  std::uint32_t version = 0, rec = 0;
  detail::get(is, version, path);
  if (version != detail::checkpoint_version)
    throw runtime_error(std::string(where) + ": " + path + " has format version " + std::to_string(version) +
                        ", this build reads " + std::to_string(detail::checkpoint_version));
  detail::get(is, rec, path);
  if (rec != sizeof(record))
    throw runtime_error(std::string(where) + ": " + path + " was written by a run with another contact law");
  std::uint64_t len = 0;
  detail::get(is, len, path);
  if (len > (1u << 24)) throw runtime_error(std::string(where) + ": " + path + " has a corrupt header");
  std::string js(static_cast<std::size_t>(len), '\0');
  is.read(js.data(), static_cast<std::streamsize>(len));
  if (!is) throw runtime_error(std::string(where) + ": " + path + " is truncated");
  auto saved = nlohmann::json::parse(js, nullptr, false);
  auto mine = to_json(sc);
  if (!saved.is_discarded()) saved.erase("threads");  // results do not depend on the thread count
  mine.erase("threads");
  if (saved.is_discarded() || saved != mine)
    throw_invalid_argument(where, "checkpoint", path.c_str(), "belongs to a different scene");
  typename Consolidation::state_type st;
  std::uint64_t next = 0;
  detail::get(is, next, path);
  st.next_target = static_cast<std::size_t>(next);
  detail::get(is, st.step, path);
  const std::uint64_t cap = std::uint64_t(1) << 32;
  auto& p = st.particles;
  detail::get_vector(is, p.id, path, cap);
  detail::get_vector(is, p.x, path, cap);
  detail::get_vector(is, p.v, path, cap);
  detail::get_vector(is, p.omega, path, cap);
  detail::get_vector(is, p.f, path, cap);
  detail::get_vector(is, p.torque, path, cap);
  detail::get_vector(is, p.radius, path, cap);
  detail::get_vector(is, p.mass, path, cap);
  detail::get_vector(is, p.mode, path, cap);
  detail::get_vector(is, p.group, path, cap);
  detail::get_vector(is, p.image, path, cap);
  detail::get_vector(is, st.contacts, path, cap);
  const std::size_t n = p.id.size();
  if (p.x.size() != 3 * n || p.v.size() != 3 * n || p.omega.size() != 3 * n || p.radius.size() != n ||
      p.mass.size() != n || p.mode.size() != n || p.group.size() != n || p.image.size() != 3 * n)
    throw runtime_error(std::string(where) + ": " + path + " has inconsistent particle arrays");
  return st;
}

}  // namespace gelmech::protocol
