// The volume fraction of a packing of spheres as a profile along one axis (issue 15: "whether the compressed sample
// stays homogeneous (phi profile along z at every target)"; docs/reproduction.md found dense cakes at the walls
// and phi0 in the middle at the seed's scale). Each sphere contributes the exact volume of its intersection with
// each slab, so the profile integrates to the spheres' volume to rounding, at any bin width.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::analysis {

/// Volume of the part of a sphere (centre c, radius R along the axis) between the planes a <= b:
/// the integral of pi (R^2 - (z - c)^2) over [max(a, c - R), min(b, c + R)], 0 if they do not meet.
template <class Real>
Real sphere_slab_volume(Real c, Real R, Real a, Real b) noexcept {
  const Real lo = std::max(a, c - R) - c, hi = std::min(b, c + R) - c;  // relative to the centre
  if (!(hi > lo)) return Real(0);
  constexpr Real pi = Real(3.14159265358979323846264338327950288L);
  // pi [R^2 u - u^3 / 3] from lo to hi, written as a product so that thin slices keep their digits
  return pi * (hi - lo) * (R * R - (hi * hi + hi * lo + lo * lo) / Real(3));
}

template <class Real>
struct volume_profile {
  std::vector<Real> edges;  ///< bins + 1 plane positions along the axis, from lo to hi
  std::vector<Real> phi;    ///< per bin: sphere volume in the slab / (area x bin width)
  Real volume = 0;          ///< the spheres' volume between lo and hi (the sum over the bins)
};

/// The volume fraction of spheres (centres x, 3 per sphere; radius[i], or one radius for all when radius has one
/// element) in `bins` slabs of equal width between lo and hi along `axis` (0, 1, 2), each of cross-section `area`
/// (the box's area perpendicular to the axis, e.g. L^2). Exact per sphere and slab (sphere_slab_volume). Throws
/// gelmech::invalid_argument naming the argument for bins < 1, hi <= lo, area <= 0, an axis other than 0-2, radii of
/// the wrong count or not > 0, non-finite centres.
template <class Real = double>
volume_profile<Real> volume_fraction_profile(const std::vector<Real>& x, const std::vector<Real>& radius, Real lo,
                                             Real hi, std::size_t bins, Real area, int axis = 2) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::volume_fraction_profile";
  if (x.size() % 3 != 0) throw_invalid_argument(where, "x.size()", x.size(), "must be a multiple of 3");
  const std::size_t n = x.size() / 3;
  if (radius.size() != 1 && radius.size() != n)
    throw_invalid_argument(where, "radius.size()", radius.size(),
                           ("must be 1 or the number of spheres, " + std::to_string(n)).c_str());
  for (std::size_t i = 0; i < radius.size(); ++i)
    if (!(radius[i] > 0) || !std::isfinite(radius[i]))
      throw_invalid_argument(where, detail::indexed("radius", i).c_str(), radius[i], "must be finite and > 0");
  if (axis < 0 || axis > 2) throw_invalid_argument(where, "axis", axis, "must be 0, 1 or 2");
  if (bins < 1) throw_invalid_argument(where, "bins", bins, "must be >= 1");
  require_finite(where, "lo", lo);
  require_finite(where, "hi", hi);
  if (!(hi > lo))
    throw_invalid_argument(where, "hi", hi, ("must be > lo = " + gelmech::detail::format_value(lo)).c_str());
  require_positive(where, "area", area);
  volume_profile<Real> p;
  const Real w = (hi - lo) / Real(bins);
  p.edges.resize(bins + 1);
  for (std::size_t k = 0; k <= bins; ++k) p.edges[k] = k == bins ? hi : lo + w * Real(k);
  std::vector<Real> vol(bins, Real(0));
  for (std::size_t i = 0; i < n; ++i) {
    const Real c = x[3 * i + std::size_t(axis)];
    if (!std::isfinite(c))
      throw_invalid_argument(where, detail::indexed("x", 3 * i + std::size_t(axis)).c_str(), c, "must be finite");
    const Real R = radius.size() == 1 ? radius[0] : radius[i];
    if (c + R <= lo || c - R >= hi) continue;
    // the bins the sphere reaches
    const auto first = static_cast<std::size_t>(std::max(Real(0), std::floor((c - R - lo) / w)));
    const auto last = std::min(bins - 1, static_cast<std::size_t>(std::max(Real(0), std::floor((c + R - lo) / w))));
    for (std::size_t k = first; k <= last; ++k) vol[k] += sphere_slab_volume(c, R, p.edges[k], p.edges[k + 1]);
  }
  p.phi.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) {
    p.volume += vol[k];
    p.phi[k] = vol[k] / (area * (p.edges[k + 1] - p.edges[k]));
  }
  return p;
}

}  // namespace gelmech::analysis
