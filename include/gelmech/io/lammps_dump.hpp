// LAMMPS text dump frames ("dump custom" layout): read by LAMMPS' read_dump and rerun, OVITO, VMD, MDAnalysis.
// Columns: id type x y z radius vx vy vz [c_coord] [extra...], type = group + 1 (LAMMPS types start at 1).
// Numbers are written with max_digits10 digits of Real, so a reader gets back exactly the stored values.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/dem/box.hpp"
#include "gelmech/dem/contact_forces.hpp"
#include "gelmech/dem/particles.hpp"
#include "gelmech/io/atomic_file.hpp"
#include "gelmech/io/csv.hpp"
#include "gelmech/io/particle_column.hpp"

namespace gelmech::io {

namespace detail {

inline const std::vector<std::string>& dump_standard_columns() {
  static const std::vector<std::string> c{"id", "type", "x", "y", "z", "radius", "vx", "vy", "vz", "c_coord"};
  return c;
}

template <class Real>
void check_dump_input(const char* where, const dem::particles<Real>& p, const dem::box<Real>& b,
                      const std::vector<int>& coordination, const std::vector<particle_column>& extra) {
  check_particles(where, p);
  b.validate(where);
  for (int d = 0; d < 3; ++d)
    if (!b.periodic[d] && !(b.hi[d] >= b.lo[d]))
      throw_invalid_argument(where, (std::string("box.hi[") + "xyz"[d] + "] - box.lo[" + "xyz"[d] + "]").c_str(),
                             b.hi[d] - b.lo[d], "must be >= 0");
  check_coordination(where, coordination, p.size());
  check_columns(where, extra, p.size(), dump_standard_columns());
}

}  // namespace detail

/// The bounds a dump gives axis d: the box's along a periodic axis; along a bounded one the box's, widened for
/// every particle whose centre lies outside [lo, hi) to enclose that whole sphere. gelmech does not confine
/// particles to the box along a bounded axis (dem/box.hpp), while LAMMPS loses an atom outside [lo, hi) of a
/// fixed boundary ("Lost atoms" at the next run, even for an atom exactly at hi).
template <class Real>
std::array<Real, 2> lammps_dump_bounds(const dem::particles<Real>& p, const dem::box<Real>& b, int d) noexcept {
  Real lo = b.lo[d], hi = b.hi[d];
  if (!b.periodic[d])
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Real xi = p.x[3 * i + d], r = p.radius[i];
      if (xi < b.lo[d] && xi - r < lo) lo = xi - r;
      if (xi >= b.hi[d] && xi + r > hi) hi = xi + r;
    }
  return {lo, hi};
}

namespace detail {
/// The flags and bounds of a dump's "ITEM: BOX BOUNDS" line (after its text): pp/ff, then lo hi per axis.
template <class Real>
void dump_box_bounds(std::ostream& os, const dem::particles<Real>& p, const dem::box<Real>& b) {
  for (int d = 0; d < 3; ++d) os << (b.periodic[d] ? " pp" : " ff");
  os << '\n';
  for (int d = 0; d < 3; ++d) {
    const auto bounds = lammps_dump_bounds(p, b, d);
    put_number(os, bounds[0]);
    os << ' ';
    put_number(os, bounds[1]);
    os << '\n';
  }
}
}  // namespace detail

/// Writes one frame to a stream (no validation: the path overloads validate first). Box bounds: "pp" along
/// periodic axes, "ff" along bounded ones, values from lammps_dump_bounds.
template <class Real>
void write_lammps_dump_frame(std::ostream& os, std::uint64_t timestep, const dem::particles<Real>& p,
                             const dem::box<Real>& b, const std::vector<int>& coordination = {},
                             const std::vector<particle_column>& extra = {}) {
  const std::size_t n = p.size();
  const detail::classic_locale numbers(os);
  os << "ITEM: TIMESTEP\n" << timestep << "\nITEM: NUMBER OF ATOMS\n" << n << "\nITEM: BOX BOUNDS";
  detail::dump_box_bounds(os, p, b);
  os << "ITEM: ATOMS id type x y z radius vx vy vz";
  if (!coordination.empty()) os << " c_coord";
  for (const auto& c : extra) os << ' ' << c.name;
  os << '\n';
  for (std::size_t i = 0; i < n; ++i) {
    os << p.id[i] << ' ' << (static_cast<std::int64_t>(p.group[i]) + 1);
    for (int k = 0; k < 3; ++k) {
      os << ' ';
      detail::put_number(os, p.x[3 * i + k]);
    }
    os << ' ';
    detail::put_number(os, p.radius[i]);
    for (int k = 0; k < 3; ++k) {
      os << ' ';
      detail::put_number(os, p.v[3 * i + k]);
    }
    if (!coordination.empty()) os << ' ' << coordination[i];
    for (const auto& c : extra) {
      os << ' ';
      detail::put_number(os, c.values[i]);
    }
    os << '\n';
  }
}

/// Writes a one-frame dump file (one file per frame: OVITO and LAMMPS' rerun load `dump.*.lammpstrj` as a
/// sequence), atomically. `coordination` (empty = no column) is written as c_coord, e.g. system::contact_numbers().
/// Throws gelmech::invalid_argument for arrays whose size is not N, gelmech::runtime_error for I/O failures.
template <class Real>
void write_lammps_dump(const std::filesystem::path& path, std::uint64_t timestep, const dem::particles<Real>& p,
                       const dem::box<Real>& b, const std::vector<int>& coordination = {},
                       const std::vector<particle_column>& extra = {}) {
  detail::check_dump_input("gelmech::io::write_lammps_dump", p, b, coordination, extra);
  write_file_atomically(path, [&](std::ostream& os) { write_lammps_dump_frame(os, timestep, p, b, coordination, extra); });
}

/// Appends a frame to a multi-frame dump (created if absent). Atomic like every write here: the file is
/// rewritten through a temporary, old frames first, so a crash never leaves a torn last frame, at the cost of
/// copying the file on every call (for long series prefer one file per frame).
template <class Real>
void append_lammps_dump(const std::filesystem::path& path, std::uint64_t timestep, const dem::particles<Real>& p,
                        const dem::box<Real>& b, const std::vector<int>& coordination = {},
                        const std::vector<particle_column>& extra = {}) {
  constexpr const char* where = "gelmech::io::append_lammps_dump";
  detail::check_dump_input(where, p, b, coordination, extra);
  std::error_code ec;
  const bool exists = std::filesystem::exists(path, ec);
  write_file_atomically(path, [&](std::ostream& os) {
    if (exists) {
      std::ifstream in(path, std::ios::binary);
      if (!in) detail::throw_io(where, "cannot read the existing frames of " + detail::quoted(path));
      if (in.peek() != std::ifstream::traits_type::eof()) os << in.rdbuf();  // << of an empty buffer sets failbit
      if (in.bad()) detail::throw_io(where, "reading the existing frames of " + detail::quoted(path) + " failed");
    }
    write_lammps_dump_frame(os, timestep, p, b, coordination, extra);
  });
}

/// The contact network of one frame in the layout of LAMMPS' `dump local` (what `compute pair/local` and
/// `compute property/local patom1 patom2` give; OVITO loads it as bonds, columns by name): one entry per contact,
/// "index id_i id_j normal_force tangential_force overlap branch_x branch_y branch_z fx fy fz" (normal_force > 0
/// repulsive; branch = x_j - x_i through the periodic boundary; f = the contact force on i, j feels -f). Box
/// bounds as in write_lammps_dump_frame.
template <class Real>
void write_lammps_dump_local_frame(std::ostream& os, std::uint64_t timestep, const dem::particles<Real>& p,
                                   const dem::box<Real>& b, const std::vector<dem::contact_force<Real>>& contacts) {
  const detail::classic_locale numbers(os);
  os << "ITEM: TIMESTEP\n" << timestep << "\nITEM: NUMBER OF ENTRIES\n" << contacts.size() << "\nITEM: BOX BOUNDS";
  detail::dump_box_bounds(os, p, b);
  os << "ITEM: ENTRIES index id_i id_j normal_force tangential_force overlap branch_x branch_y branch_z fx fy fz\n";
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const auto& e = contacts[c];
    os << c + 1 << ' ' << e.id_i << ' ' << e.id_j;
    for (const Real v : {e.normal, e.tangential, e.overlap, e.branch[0], e.branch[1], e.branch[2], e.force[0],
                         e.force[1], e.force[2]}) {
      os << ' ';
      detail::put_number(os, v);
    }
    os << '\n';
  }
}

/// Writes one contact-network frame (write_lammps_dump_local_frame) as a file, atomically.
template <class Real>
void write_lammps_dump_local(const std::filesystem::path& path, std::uint64_t timestep, const dem::particles<Real>& p,
                             const dem::box<Real>& b, const std::vector<dem::contact_force<Real>>& contacts) {
  constexpr const char* where = "gelmech::io::write_lammps_dump_local";
  detail::check_dump_input(where, p, b, {}, {});
  write_file_atomically(path, [&](std::ostream& os) { write_lammps_dump_local_frame(os, timestep, p, b, contacts); });
}

}  // namespace gelmech::io
