// LAMMPS data files of `atom_style sphere` to and from dem::particles + dem::box, so that gelmech and LAMMPS can
// start from the identical configuration. Format: LAMMPS' read_data/write_data (Atoms `id type diameter density
// x y z [ix iy iz]`, Velocities `id vx vy vz wx wy wz`, box bounds); mass = density*(((4pi/3*r)*r)*r) exactly as
// LAMMPS forms it (docs/engines.md §1). Numbers are written with max_digits10 (%.17g for double): exact round trip.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

#include "gelmech/core/error.hpp"
#include "gelmech/dem/box.hpp"
#include "gelmech/dem/particles.hpp"

namespace gelmech::io {

/// What a LAMMPS atom type stands for in gelmech: how the particle moves, its group label and its material (the
/// row of the law's contact::type_table, particles::type; 0 by default: one material, whatever the atom types).
struct particle_kind {
  dem::motion mode = dem::motion::free;
  std::int32_t group = 0;
  std::int32_t material = 0;
};

/// LAMMPS' mass of a sphere from its data-file density: `density*(((c*r)*r)*r)` with c = 4.0*MY_PI/3.0, in this
/// order (atom_vec_sphere.cpp: data_atom_post). For diameter 1 and density 6/pi this is 0.9999999999999999, not 1.
template <class Real>
Real lammps_sphere_volume(Real radius) noexcept {
  const Real c = Real(4) * static_cast<Real>(3.14159265358979323846264338327950288L) / Real(3);
  return ((c * radius) * radius) * radius;
}
template <class Real>
Real lammps_sphere_mass(Real density, Real radius) noexcept {
  return density * lammps_sphere_volume(radius);
}

/// A density that LAMMPS turns back into exactly `mass` (lammps_sphere_mass(density, radius) == mass): mass/V
/// or one of its nearest neighbours (a few ulp). Empty when no double does it: the product density*V skips
/// some masses when V's mantissa exceeds the mass's, e.g. about 5 % of the masses near 1 for D = 1.
template <class Real>
std::optional<Real> lammps_sphere_density(Real mass, Real radius) noexcept {
  const Real d0 = mass / lammps_sphere_volume(radius);
  if (lammps_sphere_mass(d0, radius) == mass) return d0;
  Real up = d0, down = d0;
  for (int k = 0; k < 4; ++k) {
    up = std::nextafter(up, std::numeric_limits<Real>::infinity());
    down = std::nextafter(down, Real(0));
    if (lammps_sphere_mass(up, radius) == mass) return up;
    if (lammps_sphere_mass(down, radius) == mass) return down;
  }
  return std::nullopt;
}

/// A kind-of-atom function for read_lammps_data from a table type -> kind; an atom of a type missing from the
/// table is an error (reported with the file and line of the atom).
template <class Real>
std::function<particle_kind(int, const std::array<Real, 3>&)> kinds_by_type(std::map<int, particle_kind> table) {
  return [table = std::move(table)](int type, const std::array<Real, 3>&) {
    const auto it = table.find(type);
    if (it == table.end()) {
      std::string known;
      for (const auto& kv : table) known += (known.empty() ? "" : ", ") + std::to_string(kv.first);
      throw invalid_argument("atom type " + std::to_string(type) + " has no particle kind in the caller's map (" +
                             (known.empty() ? std::string("empty") : "types " + known) + ")");
    }
    return it->second;
  };
}

template <class Real>
struct lammps_read_options {
  /// Kind of each atom from its type (and position, e.g. to split wall layers). Default: free, group = type.
  std::function<particle_kind(int type, const std::array<Real, 3>& x)> kind;
  /// Periodicity of the box (LAMMPS' `boundary`; a data file does not store it). The seed: p p f.
  std::array<bool, 3> periodic{true, true, false};
};

/// What read_lammps_data returns. Particles are in file order; positions are as in the file (not wrapped:
/// dem::system wraps them into the periodic box when it is built).
template <class Real>
struct lammps_data {
  std::string title;              ///< the file's first line
  dem::particles<Real> particles;
  dem::box<Real> box;
  std::vector<int> type;          ///< LAMMPS atom type of each particle
  int atom_types = 0;             ///< the header's `atom types`
  bool has_velocities = false;    ///< a Velocities section was present (else v = omega = 0)
  bool has_images = false;        ///< the Atoms lines carried ix iy iz (else 0)
};

template <class Real>
struct lammps_write_options {
  /// LAMMPS atom type of particle i. Default: group + 1.
  std::function<int(const dem::particles<Real>&, std::size_t)> type;
  int atom_types = 0;         ///< the header's `atom types`; 0 = the largest type written
  std::string title = "LAMMPS data file (atom_style sphere) written by gelmech";
  bool images = true;         ///< write ix iy iz
  bool velocities = true;     ///< write the Velocities section
  /// When no density gives a particle's mass exactly in LAMMPS' arithmetic, write the nearest one instead of
  /// throwing (the mass LAMMPS and read_lammps_data then use differs by ~1 ulp).
  bool allow_inexact_mass = false;
};

namespace detail {

inline constexpr const char* reader = "gelmech::io::read_lammps_data";
inline constexpr const char* writer = "gelmech::io::write_lammps_data";

inline std::string_view trim(std::string_view s) noexcept {
  const auto b = s.find_first_not_of(" \t\r\f\v");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\f\v");
  return s.substr(b, e - b + 1);
}

inline std::vector<std::string_view> split(std::string_view s) {
  std::vector<std::string_view> w;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::string_view(" \t\r\f\v").find(s[i]) != std::string_view::npos) ++i;
    if (i >= s.size()) break;
    std::size_t j = i;
    while (j < s.size() && std::string_view(" \t\r\f\v").find(s[j]) == std::string_view::npos) ++j;
    w.push_back(s.substr(i, j - i));
    i = j;
  }
  return w;
}

/// One line of the file: its number (1-based), the text without its comment, and the comment.
struct line {
  std::size_t number;
  std::string_view text;
  std::string_view comment;
};

inline std::vector<line> split_lines(std::string_view all) {
  std::vector<line> out;
  std::size_t start = 0, number = 1;
  while (start <= all.size()) {
    std::size_t end = all.find('\n', start);
    if (end == std::string_view::npos) end = all.size();
    std::string_view l = all.substr(start, end - start);
    std::string_view comment;
    const auto hash = l.find('#');
    if (hash != std::string_view::npos) {
      comment = trim(l.substr(hash + 1));
      l = l.substr(0, hash);
    }
    out.push_back({number, trim(l), comment});
    if (end == all.size()) break;
    start = end + 1;
    ++number;
  }
  return out;
}

class parse_context {
 public:
  explicit parse_context(std::string name) : name_(std::move(name)) {}
  const std::string& name() const noexcept { return name_; }
  std::string at(std::size_t line_number) const { return std::string(reader) + ": " + name_ + ":" + std::to_string(line_number) + ": "; }
  [[noreturn]] void fail(std::size_t line_number, const std::string& what) const { throw runtime_error(at(line_number) + what); }
  [[noreturn]] void invalid(std::size_t line_number, const std::string& what) const {
    throw invalid_argument(at(line_number) + what);
  }

  template <class T>
  T number(const line& l, std::string_view section, std::string_view field, std::string_view token) const {
    std::string_view t = token;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    T value{};
    const auto r = std::from_chars(t.data(), t.data() + t.size(), value);
    if (r.ec == std::errc::result_out_of_range)
      fail(l.number, std::string(section) + " field '" + std::string(field) + "' = '" + std::string(token) + "' is out of range");
    if (r.ec != std::errc() || r.ptr != t.data() + t.size() || t.empty())
      fail(l.number, std::string(section) + " field '" + std::string(field) + "' = '" + std::string(token) + "' is not " +
                         (std::is_integral_v<T> ? "an integer" : "a number"));
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(value))
        invalid(l.number, std::string(section) + " field '" + std::string(field) + "' = '" + std::string(token) + "' must be finite");
    }
    return value;
  }

 private:
  std::string name_;
};

inline bool is_section(std::string_view t) {
  static const char* const names[] = {"Atoms", "Velocities", "Masses", "Ellipsoids", "Lines", "Triangles", "Bodies",
                                      "Bonds", "Angles", "Dihedrals", "Impropers", "Pair Coeffs", "PairIJ Coeffs",
                                      "Bond Coeffs", "Angle Coeffs", "Dihedral Coeffs", "Improper Coeffs",
                                      "BondBond Coeffs", "BondAngle Coeffs", "MiddleBondTorsion Coeffs",
                                      "EndBondTorsion Coeffs", "AngleTorsion Coeffs", "AngleAngleTorsion Coeffs",
                                      "BondBond13 Coeffs", "AngleAngle Coeffs"};
  for (const char* n : names)
    if (t == n) return true;
  return false;
}

template <class Int>
void append_int(std::string& out, Int v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

template <class Real>
void append_real(std::string& out, Real v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, std::numeric_limits<Real>::max_digits10);
  out.append(buf, r.ptr);
}

}  // namespace detail

/// Parses the text of a LAMMPS data file; `name` is used in error messages. Throws gelmech::runtime_error for a
/// malformed file (syntax, structure, counts) and gelmech::invalid_argument for values outside their domain
/// (diameter <= 0, an unmapped type, ...); both name the file, the line and the field.
template <class Real>
lammps_data<Real> parse_lammps_data(std::string_view text, const std::string& name,
                                    const lammps_read_options<Real>& options = {}) {
  using detail::line;
  const detail::parse_context ctx(name);
  const std::vector<line> lines = detail::split_lines(text);
  lammps_data<Real> out;
  if (lines.empty() || (lines.size() == 1 && lines[0].text.empty() && lines[0].comment.empty()))
    ctx.fail(1, "empty file (expected a LAMMPS data file)");
  {
    // the title line is taken verbatim (a '#' in it is not a comment)
    const std::size_t e = text.find('\n');
    out.title = std::string(detail::trim(text.substr(0, e)));
  }

  // ---- header
  std::optional<std::int64_t> natoms;
  std::array<bool, 3> have_axis{};
  std::array<Real, 3> lo{}, hi{};
  std::size_t k = 1;
  for (; k < lines.size(); ++k) {
    const line& l = lines[k];
    if (l.text.empty()) continue;
    if (detail::is_section(l.text)) break;
    const auto w = detail::split(l.text);
    auto ends_with = [&](std::initializer_list<std::string_view> tail) {
      if (w.size() < tail.size()) return false;
      std::size_t off = w.size() - tail.size();
      for (std::string_view t : tail)
        if (w[off++] != t) return false;
      return true;
    };
    if (w.size() == 2 && w[1] == "atoms") {
      natoms = ctx.number<std::int64_t>(l, "header", "atoms", w[0]);
      if (*natoms < 0) ctx.invalid(l.number, "header field 'atoms' = " + std::to_string(*natoms) + " must be >= 0");
    } else if (w.size() == 3 && ends_with({"atom", "types"})) {
      out.atom_types = ctx.number<int>(l, "header", "atom types", w[0]);
      if (out.atom_types < 1)
        ctx.invalid(l.number, "header field 'atom types' = " + std::to_string(out.atom_types) + " must be >= 1");
    } else if (w.size() == 2 && (w[1] == "bonds" || w[1] == "angles" || w[1] == "dihedrals" || w[1] == "impropers" ||
                                 w[1] == "ellipsoids" || w[1] == "lines" || w[1] == "triangles" || w[1] == "bodies")) {
      if (ctx.number<std::int64_t>(l, "header", w[1], w[0]) != 0)
        ctx.fail(l.number, "header: " + std::string(w[1]) + " are not supported (atom_style sphere only)");
    } else if (w.size() == 3 && w[2] == "types") {
      (void)ctx.number<std::int64_t>(l, "header", std::string(w[1]) + " types", w[0]);  // bond/angle/... types: unused
    } else if (w.size() >= 3 && w[1] == "extra") {
      (void)ctx.number<std::int64_t>(l, "header", "extra", w[0]);  // per-atom extra storage: unused
    } else if (w.size() == 4 && (ends_with({"xlo", "xhi"}) || ends_with({"ylo", "yhi"}) || ends_with({"zlo", "zhi"}))) {
      const int d = w[2][0] - 'x';
      const std::string axis(1, "xyz"[d]);
      lo[d] = ctx.number<Real>(l, "header", axis + "lo", w[0]);
      hi[d] = ctx.number<Real>(l, "header", axis + "hi", w[1]);
      if (!(lo[d] < hi[d]))
        ctx.invalid(l.number, "header: " + axis + "lo = " + std::string(w[0]) + " must be < " + axis + "hi = " + std::string(w[1]));
      have_axis[d] = true;
    } else if (w.size() == 6 && ends_with({"xy", "xz", "yz"})) {
      ctx.fail(l.number, "header: triclinic boxes (xy xz yz) are not supported");
    } else {
      ctx.fail(l.number, "unknown header line '" + std::string(l.text) + "'");
    }
  }
  const std::size_t header_end_line = k < lines.size() ? lines[k].number : lines.back().number;
  if (!natoms) ctx.fail(header_end_line, "the header has no 'atoms' line");
  if (out.atom_types == 0) ctx.fail(header_end_line, "the header has no 'atom types' line");
  for (int d = 0; d < 3; ++d)
    if (!have_axis[d])
      ctx.fail(header_end_line, std::string("the header has no '") + "xyz"[d] + "lo " + "xyz"[d] + "hi' line");
  const auto n = static_cast<std::size_t>(*natoms);
  // Every atom takes a line of the Atoms section: a count beyond the file's lines is refused before anything is
  // allocated for it (found by fuzzing: "333333333333332 atoms" asked for petabytes).
  if (n > lines.size())
    ctx.fail(header_end_line, "the header says " + std::to_string(n) + " atoms, but the file has only " +
                                  std::to_string(lines.size()) + " lines");

  // ---- sections
  struct atom_row {
    std::int64_t id;
    int type;
    Real radius, density;
    std::array<Real, 3> x;
    std::array<std::int32_t, 3> image;
    std::size_t line_number;
  };
  std::vector<atom_row> atoms;
  std::vector<std::array<Real, 6>> vel;  // per atom row
  std::vector<char> has_vel;
  std::unordered_map<std::int64_t, std::size_t> row_of;
  bool seen_atoms = false, seen_velocities = false;

  // Reads the `count` lines of the section that starts at lines[k] (blank lines skipped); calls f(line).
  auto read_section = [&](std::string_view section, std::size_t count, auto&& f) {
    const std::size_t keyword_line = lines[k].number;
    ++k;
    std::size_t got = 0;
    while (got < count) {
      if (k >= lines.size())
        ctx.fail(lines.back().number, std::string(section) + " section (line " + std::to_string(keyword_line) + ") has " +
                                          std::to_string(got) + " of " + std::to_string(count) + " lines at the end of the file");
      const line& l = lines[k];
      if (!l.text.empty()) {
        if (detail::is_section(l.text))
          ctx.fail(l.number, std::string(section) + " section (line " + std::to_string(keyword_line) + ") has " +
                                 std::to_string(got) + " of " + std::to_string(count) + " lines before '" + std::string(l.text) + "'");
        f(l);
        ++got;
      }
      ++k;
    }
    // whatever follows must be blank or the next section keyword
    while (k < lines.size() && lines[k].text.empty()) ++k;
    if (k < lines.size() && !detail::is_section(lines[k].text))
      ctx.fail(lines[k].number, std::string(section) + " section (line " + std::to_string(keyword_line) + ") has more than " +
                                    std::to_string(count) + " lines (header: " + std::to_string(*natoms) + " atoms)");
  };

  std::size_t atom_fields = 0;
  while (k < lines.size()) {
    const line& kw = lines[k];
    if (kw.text.empty()) {
      ++k;
      continue;
    }
    if (kw.text == "Atoms") {
      if (seen_atoms) ctx.fail(kw.number, "a second Atoms section");
      seen_atoms = true;
      if (!kw.comment.empty() && kw.comment != "sphere")
        ctx.fail(kw.number, "Atoms section is for atom_style '" + std::string(kw.comment) + "', expected 'sphere'");
      atoms.reserve(n);
      read_section("Atoms", n, [&](const line& l) {
        static const char* const fields[] = {"id", "type", "diameter", "density", "x", "y", "z", "ix", "iy", "iz"};
        const auto w = detail::split(l.text);
        if (atom_fields == 0) {
          if (w.size() != 7 && w.size() != 10)
            ctx.fail(l.number, "Atoms: expected 7 or 10 fields (id type diameter density x y z [ix iy iz]), found " +
                                   std::to_string(w.size()));
          atom_fields = w.size();
        } else if (w.size() != atom_fields) {
          ctx.fail(l.number, "Atoms: expected " + std::to_string(atom_fields) + " fields as on the first atom line, found " +
                                 std::to_string(w.size()));
        }
        atom_row a{};
        a.line_number = l.number;
        a.id = ctx.number<std::int64_t>(l, "Atoms", fields[0], w[0]);
        if (a.id < 1) ctx.invalid(l.number, "Atoms field 'id' = " + std::string(w[0]) + " must be >= 1");
        a.type = ctx.number<int>(l, "Atoms", fields[1], w[1]);
        if (a.type < 1 || a.type > out.atom_types)
          ctx.invalid(l.number, "Atoms field 'type' = " + std::string(w[1]) + " must lie in [1, " +
                                    std::to_string(out.atom_types) + "] (header: atom types)");
        const Real diameter = ctx.number<Real>(l, "Atoms", fields[2], w[2]);
        if (!(diameter > 0)) ctx.invalid(l.number, "Atoms field 'diameter' = " + std::string(w[2]) + " must be > 0");
        a.radius = Real(0.5) * diameter;
        a.density = ctx.number<Real>(l, "Atoms", fields[3], w[3]);
        if (!(a.density > 0)) ctx.invalid(l.number, "Atoms field 'density' = " + std::string(w[3]) + " must be > 0");
        for (int d = 0; d < 3; ++d) a.x[d] = ctx.number<Real>(l, "Atoms", fields[4 + d], w[4 + d]);
        for (int d = 0; d < 3; ++d)
          a.image[d] = atom_fields == 10 ? ctx.number<std::int32_t>(l, "Atoms", fields[7 + d], w[7 + d]) : 0;
        if (!row_of.emplace(a.id, atoms.size()).second)
          ctx.fail(l.number, "Atoms field 'id' = " + std::string(w[0]) + " appears twice (first on line " +
                                 std::to_string(atoms[row_of[a.id]].line_number) + ")");
        atoms.push_back(a);
      });
    } else if (kw.text == "Velocities") {
      if (!seen_atoms) ctx.fail(kw.number, "Velocities section before the Atoms section");
      if (seen_velocities) ctx.fail(kw.number, "a second Velocities section");
      seen_velocities = true;
      vel.assign(n, {});
      has_vel.assign(n, 0);
      read_section("Velocities", n, [&](const line& l) {
        static const char* const fields[] = {"id", "vx", "vy", "vz", "wx", "wy", "wz"};
        const auto w = detail::split(l.text);
        if (w.size() != 7)
          ctx.fail(l.number, "Velocities: expected 7 fields (id vx vy vz wx wy wz), found " + std::to_string(w.size()));
        const auto id = ctx.number<std::int64_t>(l, "Velocities", fields[0], w[0]);
        const auto it = row_of.find(id);
        if (it == row_of.end()) ctx.fail(l.number, "Velocities field 'id' = " + std::string(w[0]) + " is not an atom of the Atoms section");
        if (has_vel[it->second]) ctx.fail(l.number, "Velocities field 'id' = " + std::string(w[0]) + " appears twice");
        has_vel[it->second] = 1;
        for (int c = 0; c < 6; ++c) vel[it->second][c] = ctx.number<Real>(l, "Velocities", fields[1 + c], w[1 + c]);
      });
    } else if (kw.text == "Pair Coeffs" || kw.text == "PairIJ Coeffs") {
      // force-field coefficients: not part of the configuration (LAMMPS' write_data without `nocoeff`)
      const auto t = static_cast<std::size_t>(out.atom_types);
      const std::size_t count = kw.text == "Pair Coeffs" ? t : t * (t + 1) / 2;
      const std::string section(kw.text);
      read_section(section, count, [](const line&) {});
    } else if (detail::is_section(kw.text)) {
      ctx.fail(kw.number, "section '" + std::string(kw.text) + "' is not supported (atom_style sphere: Atoms, Velocities)");
    } else {
      ctx.fail(kw.number, "unknown section keyword '" + std::string(kw.text) + "'");
    }
  }
  if (!seen_atoms && n > 0) ctx.fail(lines.back().number, "no Atoms section (header: " + std::to_string(n) + " atoms)");

  // ---- particles, in file order
  out.has_velocities = seen_velocities;
  out.has_images = atom_fields == 10;
  out.box.lo = lo;
  out.box.hi = hi;
  out.box.periodic = options.periodic;
  out.particles.reserve(n);
  out.type.reserve(n);
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    const atom_row& a = atoms[i];
    particle_kind kind{dem::motion::free, a.type, 0};
    if (options.kind) {
      try {
        kind = options.kind(a.type, a.x);
      } catch (const std::exception& e) {
        ctx.invalid(a.line_number, std::string("Atoms field 'type' = ") + std::to_string(a.type) + ": " + e.what());
      }
    }
    std::array<Real, 3> v{}, w{};
    if (seen_velocities)
      for (int d = 0; d < 3; ++d) {
        v[d] = vel[i][d];
        w[d] = vel[i][3 + d];
      }
    if (kind.material < 0)
      ctx.invalid(a.line_number, std::string("Atoms field 'type' = ") + std::to_string(a.type) +
                                     ": the kind's material = " + std::to_string(kind.material) + " must be >= 0");
    out.particles.add(a.id, a.x, a.radius, lammps_sphere_mass(a.density, a.radius), kind.mode, kind.group, v, w,
                      kind.material);
    for (int d = 0; d < 3; ++d) out.particles.image[3 * i + d] = a.image[d];
    out.type.push_back(a.type);
  }
  return out;
}

/// Reads a LAMMPS data file (atom_style sphere). Errors as parse_lammps_data; a file that cannot be read is a
/// gelmech::runtime_error naming it.
template <class Real>
lammps_data<Real> read_lammps_data(const std::string& path, const lammps_read_options<Real>& options = {}) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw runtime_error(std::string(detail::reader) + ": cannot open '" + path + "' for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw runtime_error(std::string(detail::reader) + ": error while reading '" + path + "'");
  const std::string text = ss.str();
  return parse_lammps_data<Real>(text, path, options);
}

/// The text of a LAMMPS data file for these particles. Validates everything first (throws
/// gelmech::invalid_argument naming the particle and the field): LAMMPS needs ids >= 1 (32-bit) and unique,
/// types in [1, atom types], and positions inside the box along its non-periodic axes.
template <class Real>
std::string format_lammps_data(const dem::particles<Real>& ps, const dem::box<Real>& box,
                               const lammps_write_options<Real>& options = {}) {
  constexpr const char* where = detail::writer;
  const std::size_t n = ps.size();
  auto bad = [&](std::size_t i, const std::string& what) {
    throw invalid_argument(std::string(where) + ": particle id " + std::to_string(ps.id[i]) + " (index " +
                           std::to_string(i) + "): " + what);
  };
  for (int d = 0; d < 3; ++d) {
    require_finite(where, "box.lo", box.lo[d]);
    require_finite(where, "box.hi", box.hi[d]);
    if (!(box.lo[d] < box.hi[d]))
      throw_invalid_argument(where, (std::string("box.hi along ") + "xyz"[d]).c_str(), box.hi[d],
                             ("must be > box.lo = " + gelmech::detail::format_value(box.lo[d])).c_str());
  }
  std::vector<int> types(n);
  std::vector<Real> density(n);
  std::unordered_set<std::int64_t> ids;
  ids.reserve(n);
  int max_type = 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (ps.id[i] < 1 || ps.id[i] > std::numeric_limits<std::int32_t>::max())
      bad(i, "LAMMPS needs ids in [1, 2^31 - 1]");
    if (!ids.insert(ps.id[i]).second) bad(i, "the id is not unique");
    types[i] = options.type ? options.type(ps, i) : ps.group[i] + 1;
    if (types[i] < 1) bad(i, "atom type " + std::to_string(types[i]) + " must be >= 1");
    max_type = std::max(max_type, types[i]);
    if (!(ps.radius[i] > 0) || !std::isfinite(ps.radius[i])) bad(i, "radius = " + gelmech::detail::format_value(ps.radius[i]) + " must be finite and > 0");
    if (!(ps.mass[i] > 0) || !std::isfinite(ps.mass[i])) bad(i, "mass = " + gelmech::detail::format_value(ps.mass[i]) + " must be finite and > 0");
    for (int d = 0; d < 3; ++d) {
      const Real x = ps.x[3 * i + d];
      if (!std::isfinite(x) || !std::isfinite(ps.v[3 * i + d]) || !std::isfinite(ps.omega[3 * i + d]))
        bad(i, std::string("non-finite position, velocity or angular velocity along ") + "xyz"[d]);
      if (!box.periodic[d] && (x < box.lo[d] || x > box.hi[d]))
        bad(i, std::string("position ") + "xyz"[d] + " = " + gelmech::detail::format_value(x) +
                   " lies outside the non-periodic box [" + gelmech::detail::format_value(box.lo[d]) + ", " +
                   gelmech::detail::format_value(box.hi[d]) + "] (LAMMPS would lose the atom)");
    }
    if (const auto dens = lammps_sphere_density(ps.mass[i], ps.radius[i])) {
      density[i] = *dens;
    } else {
      density[i] = ps.mass[i] / lammps_sphere_volume(ps.radius[i]);
      if (!options.allow_inexact_mass)
        bad(i, "mass = " + gelmech::detail::format_value(ps.mass[i]) + " is not density*(4pi/3 r^3) for any density in "
               "LAMMPS' arithmetic (nearest: " + gelmech::detail::format_value(lammps_sphere_mass(density[i], ps.radius[i])) +
               "); set allow_inexact_mass to write the nearest");
    }
  }
  const int atom_types = options.atom_types > 0 ? options.atom_types : max_type;
  if (max_type > atom_types)
    throw_invalid_argument(where, "atom_types", atom_types, ("must be >= the largest type written, " + std::to_string(max_type)).c_str());

  std::string out;
  out.reserve(128 + n * (options.velocities ? 230 : 130));
  std::string title = options.title;
  std::replace(title.begin(), title.end(), '\n', ' ');
  out += title;
  out += "\n\n";
  detail::append_int(out, n);
  out += " atoms\n";
  detail::append_int(out, atom_types);
  out += " atom types\n\n";
  for (int d = 0; d < 3; ++d) {
    detail::append_real(out, box.lo[d]);
    out += ' ';
    detail::append_real(out, box.hi[d]);
    out += std::string(" ") + "xyz"[d] + "lo " + "xyz"[d] + "hi\n";
  }
  out += "\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < n; ++i) {
    detail::append_int(out, ps.id[i]);
    out += ' ';
    detail::append_int(out, types[i]);
    out += ' ';
    detail::append_real(out, Real(2) * ps.radius[i]);
    out += ' ';
    detail::append_real(out, density[i]);
    for (int d = 0; d < 3; ++d) {
      out += ' ';
      detail::append_real(out, ps.x[3 * i + d]);
    }
    if (options.images)
      for (int d = 0; d < 3; ++d) {
        out += ' ';
        detail::append_int(out, ps.image[3 * i + d]);
      }
    out += '\n';
  }
  if (options.velocities) {
    out += "\nVelocities\n\n";
    for (std::size_t i = 0; i < n; ++i) {
      detail::append_int(out, ps.id[i]);
      for (int d = 0; d < 3; ++d) {
        out += ' ';
        detail::append_real(out, ps.v[3 * i + d]);
      }
      for (int d = 0; d < 3; ++d) {
        out += ' ';
        detail::append_real(out, ps.omega[3 * i + d]);
      }
      out += '\n';
    }
  }
  return out;
}

/// Writes a LAMMPS data file atomically: the text goes to a temporary file next to `path`, is flushed to disk,
/// and replaces `path` by rename, so a reader never sees a partial file and a failure leaves `path` untouched.
/// Throws gelmech::invalid_argument for particles LAMMPS cannot represent (see format_lammps_data) and
/// gelmech::runtime_error when the file cannot be written.
template <class Real>
void write_lammps_data(const std::string& path, const dem::particles<Real>& ps, const dem::box<Real>& box,
                       const lammps_write_options<Real>& options = {}) {
  const std::string text = format_lammps_data(ps, box, options);
  std::string tmp = path + ".tmp";
#if defined(__unix__) || defined(__APPLE__)
  tmp += "." + std::to_string(static_cast<long long>(::getpid()));
#endif
  auto fail = [&](const std::string& what) {
    std::remove(tmp.c_str());
    throw runtime_error(std::string(detail::writer) + ": " + what);
  };
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw runtime_error(std::string(detail::writer) + ": cannot create '" + tmp + "' (the temporary file for '" + path + "')");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
#if defined(__unix__) || defined(__APPLE__)
  const bool synced = written && ::fsync(::fileno(f)) == 0;
#else
  const bool synced = written;
#endif
  const bool closed = std::fclose(f) == 0;
  if (!written || !synced || !closed) fail("error while writing '" + tmp + "' (disk full?)");
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("cannot rename '" + tmp + "' to '" + path + "'");
}

}  // namespace gelmech::io
