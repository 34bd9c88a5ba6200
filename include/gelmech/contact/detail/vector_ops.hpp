// Small vector helpers shared by the contact-law pieces.
#pragma once

#include <cmath>

#include "gelmech/contact/types.hpp"

#if defined(__has_cpp_attribute)
#if __has_cpp_attribute(no_unique_address)
#define GELMECH_NO_UNIQUE_ADDRESS [[no_unique_address]]
#endif
#endif
#ifndef GELMECH_NO_UNIQUE_ADDRESS
#define GELMECH_NO_UNIQUE_ADDRESS
#endif

namespace gelmech::contact::detail {

/// Remove the component of h along the unit normal n.
template <class Real>
inline vec3<Real> tangent_part(const vec3<Real>& h, const vec3<Real>& n) noexcept {
  return h - h.dot(n) * n;
}

/// Carry a history vector into the tangent plane of the new normal n.
/// rotate_then_increment: project and restore the old length (LAMMPS' "rotate keeping the magnitude"), so a
/// rigid rotation of the pair leaves the stored spring unchanged; increment_then_project just projects.
template <class Real>
inline void rotate_into_plane(vec3<Real>& h, const vec3<Real>& n) noexcept {
  const Real old2 = h.squaredNorm();
  if (old2 == Real(0)) return;
  h = tangent_part(h, n);
  const Real new2 = h.squaredNorm();
  if (new2 > Real(0)) h *= std::sqrt(old2 / new2);
}

}  // namespace gelmech::contact::detail
