// The region a structural measurement samples: a rectangular box, periodic or bounded along each axis (seed,
// SIMULATION PROCEDURE: a 30 D x 30 D x 200 D cell, periodic in x and y, bounded in z by wall layers of particles).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

#include "gelmech/core/error.hpp"
#include "gelmech/dem/box.hpp"
#include "gelmech/dem/particles.hpp"

namespace gelmech::analysis {

template <class Real>
struct region {
  std::array<Real, 3> lo{};                          ///< lower corner [D]
  std::array<Real, 3> hi{};                          ///< upper corner [D]
  std::array<bool, 3> periodic{true, true, false};   ///< periodic axes: positions are wrapped into [lo, hi)
  Real length(int d) const noexcept { return hi[d] - lo[d]; }
  Real volume() const noexcept { return length(0) * length(1) * length(2); }
  void validate(const char* where) const {
    for (int d = 0; d < 3; ++d) {
      require_finite(where, "region.lo", lo[d]);
      require_finite(where, "region.hi", hi[d]);
      const std::string name = std::string("region length along ") + "xyz"[d];
      require_positive(where, name.c_str(), length(d));
    }
  }
};

/// The region between two wall layers: x-y from the (periodic) box, z from the inner surfaces of the layers,
/// max over `bottom_group` of (z + R) to min over `top_group` of (z - R). Throws if a group is empty or the
/// walls do not enclose a positive gap.
template <class Real>
region<Real> region_between_walls(const dem::particles<Real>& ps, const dem::box<Real>& b, std::int32_t bottom_group,
                                  std::int32_t top_group) {
  constexpr const char* where = "gelmech::analysis::region_between_walls";
  Real zb = -std::numeric_limits<Real>::infinity(), zt = std::numeric_limits<Real>::infinity();
  bool has_b = false, has_t = false;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const Real z = ps.x[3 * i + 2];
    if (ps.group[i] == bottom_group) {
      zb = std::max(zb, z + ps.radius[i]);
      has_b = true;
    }
    if (ps.group[i] == top_group) {
      zt = std::min(zt, z - ps.radius[i]);
      has_t = true;
    }
  }
  if (!has_b) throw_invalid_argument(where, "bottom_group", bottom_group, "has no particles");
  if (!has_t) throw_invalid_argument(where, "top_group", top_group, "has no particles");
  region<Real> r;
  for (int d = 0; d < 2; ++d) {
    r.lo[d] = b.lo[d];
    r.hi[d] = b.hi[d];
    r.periodic[d] = b.periodic[d];
  }
  r.lo[2] = zb;
  r.hi[2] = zt;
  r.periodic[2] = false;
  if (!(zt > zb)) throw_invalid_argument(where, "top_group", top_group, "lies below the bottom wall's inner surface");
  return r;
}

}  // namespace gelmech::analysis
