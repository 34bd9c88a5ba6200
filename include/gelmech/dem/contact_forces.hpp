// The contact network of a DEM system with its forces: every contact (overlap > 0) with its branch vector and the
// normal and tangential parts of the force it carries, for viewers (VTK lines, LAMMPS "dump local") and for
// force-chain analyses. The forces are those of the system's last step (what the particles felt).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gelmech::dem {

template <class Real>
struct contact_force {
  std::size_t i = 0, j = 0;         ///< particle indices in the system's arrays
  std::int64_t id_i = 0, id_j = 0;  ///< their user ids
  std::array<Real, 3> branch{};     ///< x_j - x_i through the periodic boundary (the image j touches) [D]
  Real overlap = 0;                 ///< R_i + R_j - |branch| [D]
  Real normal = 0;                  ///< F.n on i, n = -branch/|branch|: > 0 repulsive, < 0 cohesive [k_n D]
  Real tangential = 0;              ///< |F - (F.n) n|: the friction the contact carries [k_n D]
  std::array<Real, 3> force{};      ///< total contact force on i (j feels -force) [k_n D]
};

/// Every contact of `sys` (any gelmech::dem::system) with its forces, in the neighbour list's order.
template <class System>
std::vector<contact_force<typename System::real>> contact_forces(const System& sys) {
  using Real = typename System::real;
  std::vector<contact_force<Real>> out;
  const auto& ids = sys.state().id;
  sys.for_each_contact([&](std::size_t i, std::size_t j, const auto& s, const auto& f, const Real*) {
    contact_force<Real> c;
    c.i = i;
    c.j = j;
    c.id_i = ids[i];
    c.id_j = ids[j];
    Real fn = 0;
    for (int k = 0; k < 3; ++k) {
      c.branch[k] = -s.r * s.n[k];  // n points from j to i
      c.force[k] = f[k];
      fn += f[k] * s.n[k];
    }
    Real ft2 = 0;
    for (int k = 0; k < 3; ++k) {
      const Real t = f[k] - fn * s.n[k];
      ft2 += t * t;
    }
    c.overlap = s.delta;
    c.normal = fn;
    c.tangential = std::sqrt(ft2);
    out.push_back(c);
  });
  return out;
}

}  // namespace gelmech::dem
