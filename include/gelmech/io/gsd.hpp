// GSD trajectories (the binary format of HOOMD-blue, read by OVITO, VMD's plugin, freud, MDAnalysis and the `gsd`
// Python package), written in the "hoomd" schema: one frame per call, appended to one file. The file layer is
// GSD 2.0 (gsd.readthedocs.io, "File layer"): a 256-byte header, a name list of NUL-terminated chunk names, an index
// of 32-byte entries {frame, N, location, M, id, type, flags} sorted by frame, and the data chunks.
//
// Crash safety: a frame's data is appended and flushed before its index entries are written, last entry first, so
// the entry that makes the frame visible (readers stop at the first entry whose location is 0) is written last. When
// the index is full it is copied to a twice larger block at the end of the file and the header (one 256-byte write)
// then points at it. A reader therefore sees complete frames only, however a run ends. A resumed run drops the frames
// after its checkpoint by writing a new index without them (their bytes stay in the file, unreferenced).
//
// The hoomd schema (schema version 1.4) fixes the units of nothing and the layout of everything: positions are
// float32 in a box centred on the origin (gelmech's box [lo, hi) is shifted by its centre), periodic coordinates
// wrapped into it with image counts; particles are stored in increasing id (gelmech sorts its arrays spatially,
// viewers need the same particle at the same index in every frame). N and types are written in frame 0 only;
// typeid, mass and diameter in frame 0 and later only in a frame where they changed: the schema defines a missing
// chunk as frame 0's value.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/core/version.hpp"
#include "gelmech/dem/box.hpp"
#include "gelmech/dem/particles.hpp"
#include "gelmech/io/particle_column.hpp"

namespace gelmech::io {

namespace detail {

inline constexpr std::uint64_t gsd_magic = 0x65DF65DF65DF65DFull;
inline constexpr std::uint32_t gsd_file_version = 2u << 16;         // 2.0
inline constexpr std::uint32_t gsd_hoomd_version = (1u << 16) | 4;  // hoomd schema 1.4

enum class gsd_type : std::uint8_t { u8 = 1, u32 = 3, u64 = 4, i8 = 5, i32 = 7, f32 = 9, f64 = 10 };
inline std::size_t gsd_type_size(gsd_type t) noexcept {
  switch (t) {
    case gsd_type::u8:
    case gsd_type::i8: return 1;
    case gsd_type::u32:
    case gsd_type::i32:
    case gsd_type::f32: return 4;
    case gsd_type::u64:
    case gsd_type::f64: return 8;
  }
  return 0;
}

#pragma pack(push, 1)
struct gsd_header {
  std::uint64_t magic, index_location, index_allocated_entries, namelist_location, namelist_allocated_entries;
  std::uint32_t schema_version, gsd_version;
  char application[64], schema[64], reserved[80];
};
struct gsd_index_entry {
  std::uint64_t frame, N;
  std::int64_t location;
  std::uint32_t M;
  std::uint16_t id;
  std::uint8_t type, flags;
};
#pragma pack(pop)
static_assert(sizeof(gsd_header) == 256 && sizeof(gsd_index_entry) == 32, "GSD 2.0 on-disk layout");

}  // namespace detail

/// A GSD trajectory in the hoomd schema, open for appending frames.
class gsd_trajectory {
 public:
  /// Creates `path` (replacing a file there) with no frames. `types`: the particle type names, typeid = group;
  /// `log_names`: per-frame scalars written as chunks "log/<name>" (gsd.hoomd: frame.log["<name>"]).
  gsd_trajectory(std::filesystem::path path, std::vector<std::string> types, std::vector<std::string> log_names = {})
      : path_(std::move(path)), types_(std::move(types)), logs_(std::move(log_names)) {
    constexpr const char* where = "gelmech::io::gsd_trajectory";
    check_names(where);
    std::ofstream create(path_, std::ios::binary | std::ios::trunc);
    if (!create) throw_file(where, "cannot create");
    create.close();
    open_stream(where);
    detail::gsd_header h = make_header();
    const std::vector<char> names = name_buffer();
    h.namelist_location = sizeof(detail::gsd_header);
    h.namelist_allocated_entries = names.size() / 64;
    h.index_location = h.namelist_location + names.size();
    h.index_allocated_entries = initial_index;
    write_at(0, &h, sizeof h);
    write_at(h.namelist_location, names.data(), names.size());
    const std::vector<detail::gsd_index_entry> empty(initial_index, detail::gsd_index_entry{});
    write_at(h.index_location, empty.data(), empty.size() * sizeof(detail::gsd_index_entry));
    header_ = h;
    end_ = h.index_location + empty.size() * sizeof(detail::gsd_index_entry);
    flush(where);
  }

  /// Reopens a trajectory this class wrote with the same types and log names and keeps its frames up to and
  /// including step `keep_through_step`: later frames are dropped (a run resumed from a checkpoint at that step
  /// writes them again). Throws gelmech::runtime_error for a file that is not such a trajectory.
  static gsd_trajectory resume(std::filesystem::path path, std::vector<std::string> types,
                               std::vector<std::string> log_names, std::uint64_t keep_through_step) {
    constexpr const char* where = "gelmech::io::gsd_trajectory::resume";
    gsd_trajectory t(std::move(path), std::move(types), std::move(log_names), reopen_tag{});
    t.check_names(where);
    t.open_stream(where);
    t.end_ = static_cast<std::uint64_t>(std::filesystem::file_size(t.path_));
    t.read_at(where, 0, &t.header_, sizeof t.header_);
    const auto& h = t.header_;
    if (h.magic != detail::gsd_magic || h.gsd_version != detail::gsd_file_version ||
        h.schema_version != detail::gsd_hoomd_version || std::strncmp(h.schema, "hoomd", 64) != 0)
      t.throw_file(where, "is not a GSD 2.0 file of the hoomd schema 1.4");
    const std::vector<char> names = t.name_buffer();
    std::vector<char> stored(h.namelist_allocated_entries * 64);
    if (stored.size() < names.size() || h.namelist_location + stored.size() > t.end_)
      t.throw_file(where, "has a name list other than the trajectory's (other types or log names)");
    t.read_at(where, h.namelist_location, stored.data(), stored.size());
    if (!std::equal(names.begin(), names.end(), stored.begin()))
      t.throw_file(where, "has a name list other than the trajectory's (other types or log names)");
    if (h.index_location + h.index_allocated_entries * sizeof(detail::gsd_index_entry) > t.end_)
      t.throw_file(where, "has an index beyond its end");
    std::vector<detail::gsd_index_entry> index(h.index_allocated_entries);
    t.read_at(where, h.index_location, index.data(), index.size() * sizeof(detail::gsd_index_entry));
    std::size_t used = 0;
    while (used < index.size() && index[used].location != 0) ++used;
    index.resize(used);
    // Each frame's step (chunk configuration/step, id 0); keep frames until the first one past the step.
    std::uint64_t keep_frames = 0;
    for (const auto& e : index) {
      if (e.id != name_step) continue;
      if (e.frame != keep_frames || e.type != std::uint8_t(detail::gsd_type::u64) || e.N != 1 || e.M != 1 ||
          e.location < 0 || std::uint64_t(e.location) + 8 > t.end_)
        t.throw_file(where, "has a corrupt index");
      std::uint64_t step = 0;
      t.read_at(where, std::uint64_t(e.location), &step, sizeof step);
      if (step > keep_through_step) break;
      ++keep_frames;
    }
    t.index_.clear();
    for (const auto& e : index) {
      if (e.frame >= keep_frames) continue;
      t.index_.push_back(e);
      if (e.frame != 0) continue;
      // frame 0's particle count and per-particle defaults, which later frames are compared with
      auto read = [&](auto& v, detail::gsd_type type, std::uint64_t rows) {
        if (e.type != std::uint8_t(type) || e.M != 1 || e.N != rows || e.location < 0 ||
            std::uint64_t(e.location) + rows * detail::gsd_type_size(type) > t.end_)
          t.throw_file(where, "has a corrupt frame 0");
        v.resize(rows);
        t.read_at(where, std::uint64_t(e.location), v.data(), rows * detail::gsd_type_size(type));
      };
      if (e.id == name_n) {
        std::vector<std::uint32_t> n;
        read(n, detail::gsd_type::u32, 1);
        t.n_ = n[0];
      }
      if (e.id == name_typeid) read(t.typeid0_, detail::gsd_type::u32, e.N);
      if (e.id == name_mass) read(t.mass0_, detail::gsd_type::f32, e.N);
      if (e.id == name_diameter) read(t.diameter0_, detail::gsd_type::f32, e.N);
    }
    if (keep_frames > 0 && (t.typeid0_.size() != t.n_ || t.mass0_.size() != t.n_ || t.diameter0_.size() != t.n_))
      t.throw_file(where, "has a corrupt frame 0");
    t.frames_ = keep_frames;
    t.write_index_block(where, std::max<std::uint64_t>(initial_index, 2 * t.index_.size()));
    return t;
  }

  gsd_trajectory(gsd_trajectory&&) = default;
  gsd_trajectory& operator=(gsd_trajectory&&) = default;

  /// Appends one frame: step, the box, the particles (in increasing id), and one value per log name.
  /// Throws gelmech::invalid_argument for a group outside the types, a particle count that changed, or a log
  /// value count other than the log names'.
  template <class Real>
  void append(std::uint64_t step, const dem::box<Real>& b, const dem::particles<Real>& p,
              const std::vector<double>& log_values = {}) {
    constexpr const char* where = "gelmech::io::gsd_trajectory::append";
    detail::check_particles(where, p);
    b.validate(where);
    const std::size_t n = p.size();
    if (p.id.size() != n) throw_invalid_argument(where, "particles.id.size()", p.id.size(), "must equal N");
    if (p.mass.size() != n) throw_invalid_argument(where, "particles.mass.size()", p.mass.size(), "must equal N");
    if (p.image.size() != 3 * n)
      throw_invalid_argument(where, "particles.image.size()", p.image.size(), "must equal 3 N");
    if (log_values.size() != logs_.size())
      throw_invalid_argument(where, "log_values.size()", log_values.size(),
                             ("must equal the log names' count " + std::to_string(logs_.size())).c_str());
    if (frames_ > 0 && n != n_) throw_invalid_argument(where, "particle count", n, "differs from frame 0's");
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return p.id[a] < p.id[c]; });
    for (std::size_t i = 0; i < n; ++i)
      if (p.group[i] < 0 || std::size_t(p.group[i]) >= types_.size())
        throw_invalid_argument(where, ("group of particle id " + std::to_string(p.id[i])).c_str(), p.group[i],
                               ("must name one of the " + std::to_string(types_.size()) + " types").c_str());

    std::vector<detail::gsd_index_entry> entries;
    auto chunk = [&](std::uint16_t id, detail::gsd_type type, std::uint64_t rows, std::uint32_t cols,
                     const void* data) {
      detail::gsd_index_entry e{};
      e.frame = frames_;
      e.N = rows;
      e.M = cols;
      e.id = id;
      e.type = static_cast<std::uint8_t>(type);
      e.location = static_cast<std::int64_t>(end_);
      const std::size_t bytes = rows * cols * detail::gsd_type_size(type);
      if (bytes > 0) write_at(end_, data, bytes);
      end_ += bytes;
      entries.push_back(e);
    };
    const std::array<float, 6> box{float(b.length(0)), float(b.length(1)), float(b.length(2)), 0.f, 0.f, 0.f};
    std::vector<float> pos(3 * n), vel(3 * n);
    std::vector<std::int32_t> image(3 * n);
    for (std::size_t r = 0; r < n; ++r) {
      const std::size_t i = order[r];
      for (int k = 0; k < 3; ++k) {
        Real x = p.x[3 * i + k];
        std::int32_t im = p.image[3 * i + k];
        if (b.periodic[k]) {  // the kernel wraps at list rebuilds only: between them x may lie up to skin/2 outside
          if (x < b.lo[k]) x += b.length(k), --im;
          if (x >= b.hi[k]) x -= b.length(k), ++im;
        }
        pos[3 * r + k] = float(x - (b.lo[k] + b.hi[k]) / 2);
        vel[3 * r + k] = float(p.v[3 * i + k]);
        image[3 * r + k] = im;
      }
    }
    chunk(name_step, detail::gsd_type::u64, 1, 1, &step);
    if (frames_ == 0) {
      const std::uint8_t dims = 3;
      chunk(name_dimensions, detail::gsd_type::u8, 1, 1, &dims);
    }
    chunk(name_box, detail::gsd_type::f32, 6, 1, box.data());
    std::vector<std::uint32_t> typeid_(n);
    std::vector<float> mass(n), diameter(n);
    for (std::size_t r = 0; r < n; ++r) {
      typeid_[r] = static_cast<std::uint32_t>(p.group[order[r]]);
      mass[r] = float(p.mass[order[r]]);
      diameter[r] = float(2 * p.radius[order[r]]);
    }
    if (frames_ == 0) {
      const auto n32 = static_cast<std::uint32_t>(n);
      chunk(name_n, detail::gsd_type::u32, 1, 1, &n32);
      std::size_t width = 1;
      for (const auto& t : types_) width = std::max(width, t.size() + 1);
      std::vector<std::int8_t> types(types_.size() * width, 0);
      for (std::size_t t = 0; t < types_.size(); ++t)
        std::memcpy(types.data() + t * width, types_[t].data(), types_[t].size());
      chunk(name_types, detail::gsd_type::i8, types_.size(), static_cast<std::uint32_t>(width), types.data());
      n_ = n;
    }
    // typeid, mass and diameter: in frame 0, and in a later frame only where they differ from frame 0's (the
    // schema's default for a missing chunk)
    if (frames_ == 0 || typeid_ != typeid0_) chunk(name_typeid, detail::gsd_type::u32, n, 1, typeid_.data());
    if (frames_ == 0 || mass != mass0_) chunk(name_mass, detail::gsd_type::f32, n, 1, mass.data());
    if (frames_ == 0 || diameter != diameter0_) chunk(name_diameter, detail::gsd_type::f32, n, 1, diameter.data());
    if (frames_ == 0) {
      typeid0_ = std::move(typeid_);
      mass0_ = std::move(mass);
      diameter0_ = std::move(diameter);
    }
    chunk(name_position, detail::gsd_type::f32, n, 3, pos.data());
    chunk(name_velocity, detail::gsd_type::f32, n, 3, vel.data());
    chunk(name_image, detail::gsd_type::i32, n, 3, image.data());
    for (std::size_t l = 0; l < logs_.size(); ++l)
      chunk(static_cast<std::uint16_t>(fixed_names + l), detail::gsd_type::f64, 1, 1, &log_values[l]);
    flush(where);  // the data is on disk before any entry points at it

    const std::size_t first = index_.size();
    index_.insert(index_.end(), entries.begin(), entries.end());
    if (index_.size() < header_.index_allocated_entries) {
      for (std::size_t k = index_.size(); k-- > first;)  // last first: the frame appears with its first entry
        write_at(header_.index_location + k * sizeof(detail::gsd_index_entry), &index_[k], sizeof index_[k]);
      flush(where);
    } else {
      write_index_block(where, 2 * header_.index_allocated_entries + entries.size());
    }
    ++frames_;
  }

  std::uint64_t frames() const noexcept { return frames_; }
  const std::filesystem::path& path() const noexcept { return path_; }

 private:
  struct reopen_tag {};
  gsd_trajectory(std::filesystem::path path, std::vector<std::string> types, std::vector<std::string> log_names,
                 reopen_tag)
      : path_(std::move(path)), types_(std::move(types)), logs_(std::move(log_names)) {}

  // Chunk ids: the position of the name in the name list.
  static constexpr std::uint16_t name_step = 0, name_dimensions = 1, name_box = 2, name_n = 3, name_types = 4,
                                 name_typeid = 5, name_mass = 6, name_diameter = 7, name_position = 8,
                                 name_velocity = 9, name_image = 10, fixed_names = 11;
  static constexpr std::uint64_t initial_index = 256;

  static const char* const* chunk_names() noexcept {
    static const char* const n[fixed_names] = {
        "configuration/step", "configuration/dimensions", "configuration/box", "particles/N",
        "particles/types",    "particles/typeid",         "particles/mass",    "particles/diameter",
        "particles/position", "particles/velocity",       "particles/image"};
    return n;
  }

  void check_names(const char* where) const {
    if (types_.empty()) throw invalid_argument(std::string(where) + ": types is empty (a trajectory needs a type)");
    for (const auto& t : types_)
      if (t.empty() || t.find('\0') != std::string::npos)
        throw invalid_argument(std::string(where) + ": type name '" + t + "' must be non-empty, without NUL");
    for (const auto& l : logs_)
      if (l.empty() || l.find('\0') != std::string::npos || l.size() > 59)
        throw invalid_argument(std::string(where) + ": log name '" + l +
                               "' must be non-empty, without NUL, at most 59 characters");
    if (fixed_names + logs_.size() > 0xFFFF) throw_invalid_argument(where, "log names", logs_.size(), "are too many");
  }

  // The name list: NUL-terminated names, padded with NULs to a multiple of 64 bytes.
  std::vector<char> name_buffer() const {
    std::vector<char> b;
    auto add = [&](const std::string& s) {
      b.insert(b.end(), s.begin(), s.end());
      b.push_back('\0');
    };
    for (std::uint16_t k = 0; k < fixed_names; ++k) add(chunk_names()[k]);
    for (const auto& l : logs_) add("log/" + l);
    b.resize((b.size() / 64 + 1) * 64, '\0');
    return b;
  }

  detail::gsd_header make_header() const {
    detail::gsd_header h{};
    h.magic = detail::gsd_magic;
    h.schema_version = detail::gsd_hoomd_version;
    h.gsd_version = detail::gsd_file_version;
    const std::string app = std::string("gelmech ") + gelmech::version_string;
    std::memcpy(h.application, app.data(), std::min<std::size_t>(app.size(), 63));
    std::memcpy(h.schema, "hoomd", 5);
    return h;
  }

  // A new index block of `capacity` entries at the end of the file, then the header pointing at it.
  void write_index_block(const char* where, std::uint64_t capacity) {
    std::vector<detail::gsd_index_entry> block(capacity, detail::gsd_index_entry{});
    std::copy(index_.begin(), index_.end(), block.begin());
    const std::uint64_t at = end_;
    write_at(at, block.data(), block.size() * sizeof(detail::gsd_index_entry));
    end_ += block.size() * sizeof(detail::gsd_index_entry);
    flush(where);
    header_.index_location = at;
    header_.index_allocated_entries = capacity;
    write_at(0, &header_, sizeof header_);
    flush(where);
  }

  void open_stream(const char* where) {
    f_.open(path_, std::ios::binary | std::ios::in | std::ios::out);
    if (!f_) throw_file(where, "cannot be opened for writing");
  }
  void write_at(std::uint64_t at, const void* data, std::size_t bytes) {
    f_.seekp(static_cast<std::streamoff>(at));
    f_.write(static_cast<const char*>(data), static_cast<std::streamsize>(bytes));
    if (!f_) throw_file("gelmech::io::gsd_trajectory", "write failed (disk full?)");
  }
  void read_at(const char* where, std::uint64_t at, void* data, std::size_t bytes) {
    f_.seekg(static_cast<std::streamoff>(at));
    f_.read(static_cast<char*>(data), static_cast<std::streamsize>(bytes));
    if (!f_) throw_file(where, "is truncated");
  }
  void flush(const char* where) {
    f_.flush();
    if (!f_) throw_file(where, "flush failed (disk full?)");
  }
  [[noreturn]] void throw_file(const char* where, const char* what) const {
    throw runtime_error(std::string(where) + ": '" + path_.string() + "' " + what);
  }

  std::filesystem::path path_;
  std::vector<std::string> types_, logs_;
  std::fstream f_;
  detail::gsd_header header_{};
  std::vector<detail::gsd_index_entry> index_;
  std::uint64_t end_ = 0, frames_ = 0;
  std::size_t n_ = 0;
  std::vector<std::uint32_t> typeid0_;  // frame 0's values, in id order
  std::vector<float> mass0_, diameter0_;
};

}  // namespace gelmech::io
