// Small vector helpers shared by the contact-law pieces.
#pragma once

#include <cmath>

#include "gelmech/contact/types.hpp"
#include "gelmech/core/attributes.hpp"

namespace gelmech::contact::detail {

/// Dot product, squared norm and cross product with a fixed operation order: Eigen's reductions may associate
/// differently with the surrounding expression and the target's packet size, and the law's lane form
/// (contact/lanes.hpp) must repeat the scalar law's rounding exactly.
template <class Real>
inline Real dot3(const vec3<Real>& a, const vec3<Real>& b) noexcept {
  return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2];
}
template <class Real>
inline Real norm2(const vec3<Real>& a) noexcept {
  return dot3(a, a);
}
template <class Real>
inline vec3<Real> cross3(const vec3<Real>& a, const vec3<Real>& b) noexcept {
  return vec3<Real>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
}

/// Remove the component of h along the unit normal n.
template <class Real>
inline vec3<Real> tangent_part(const vec3<Real>& h, const vec3<Real>& n) noexcept {
  return h - dot3(h, n) * n;
}

/// Carry a history vector into the tangent plane of the new normal n.
/// rotate_then_increment: project and restore the old length (LAMMPS' "rotate keeping the magnitude"), so a
/// rigid rotation of the pair leaves the stored spring unchanged; increment_then_project just projects.
template <class Real>
inline void rotate_into_plane(vec3<Real>& h, const vec3<Real>& n) noexcept {
  const Real old2 = norm2(h);
  if (old2 == Real(0)) return;
  // 1/|h|^2 depends only on the stored history, not on this step's normal: it is computed while the contact
  // geometry still is, which takes a division off the contact's critical path (and x = (h.n)^2/|h|^2 below
  // becomes a product; it differs from the quotient by at most an ulp of x, x/2 < 5e-5: invisible in scale).
  const Real inv_old2 = 1 / old2;
  const Real hn = dot3(h, n);
  h -= hn * n;
  // |h - (h.n) n|^2 = |h|^2 - (h.n)^2 for unit n; h is nearly tangent (it was last step), so no cancellation.
  const Real hn2 = hn * hn;
  const Real new2 = old2 - hn2;
  if (!(new2 > Real(0))) return;
  // Restore the length: scale = sqrt(old2/new2) = (1 - x)^(-1/2), x = (h.n)^2/|h|^2. A contact turns by a tiny
  // angle per step, so x is tiny: the series 1 + x/2 + 3x^2/8 + 5x^3/16 (next term 35x^4/128 < eps/4 for
  // x < 1e-4) replaces the square root.
  const Real x = hn2 * inv_old2;
  const Real scale = x < Real(1e-4) ? Real(1) + x * (Real(0.5) + x * (Real(0.375) + x * Real(0.3125)))
                                    : std::sqrt(old2 / new2);
  h *= scale;
}

/// LAMMPS' frame update: project onto the tangent plane and restore the length, only if |h.n| k > 1e-10 f_crit
/// (pair_granular.cpp). The projection and rescale are written as LAMMPS does (sqrt of both magnitudes).
template <class Real>
inline void lammps_frame_update(vec3<Real>& h, const vec3<Real>& n, Real k, Real f_crit) noexcept {
  const Real rsht = h[0] * n[0] + h[1] * n[1] + h[2] * n[2];
  if (!(std::abs(rsht) * k > Real(1e-10) * f_crit)) return;
  const Real shrmag = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  for (int d = 0; d < 3; ++d) h[d] -= rsht * n[d];
  const Real prjmag = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  const Real scalefac = prjmag > Real(0) ? shrmag / prjmag : Real(0);
  h *= scalefac;
}

}  // namespace gelmech::contact::detail
