// Affine kinematics of a contact point under uniaxial compression, Eq. (5)-(8) of the seed's THEORY section.
// The strain e_ij = -delta_3i delta_3j e_o acts on the lever L: L = D/2 for a particle contact (Eq. 5),
// L = q for the ends of a chain of length q (Eq. 17). The lever is a parameter everywhere in this module.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "gelmech/theory/detail/math.hpp"

namespace gelmech::theory {

template <class Real>
using vec3 = Eigen::Matrix<Real, 3, 1>;

/// n_j = (cos(varphi) sin(theta), sin(varphi) sin(theta), cos(theta)): the unit contact normal, theta the polar
/// angle from the compression axis 3.
template <class Real>
vec3<Real> contact_normal(Real theta, Real varphi) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::theory::contact_normal";
  require_finite(where, "theta", theta);
  require_finite(where, "varphi", varphi);
  using std::cos;
  using std::sin;
  return vec3<Real>(cos(varphi) * sin(theta), sin(varphi) * sin(theta), cos(theta));
}

/// Eq. (5)-(6): u_i = L e_ij n_j with e_ij = -delta_3i delta_3j e_o, as a Cartesian vector [length].
template <class Real>
vec3<Real> affine_displacement_vector(Real e_o, Real theta, Real varphi, Real lever) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::theory::affine_displacement_vector";
  require_nonnegative(where, "e_o", e_o);
  require_positive(where, "lever", lever);
  Eigen::Matrix<Real, 3, 3> e = Eigen::Matrix<Real, 3, 3>::Zero();
  e(2, 2) = -e_o;
  return lever * (e * contact_normal(theta, varphi));
}

/// Magnitudes of the contact-point displacement, Eq. (7)-(8), and the 3-component of the tangential part.
template <class Real>
struct affine_displacement {
  Real normal;        ///< delta = L e_o cos^2(theta) (Eq. 7): approach along -n [length]
  Real tangential;    ///< s = L e_o sin(theta) cos(theta) (Eq. 8): along e_theta [length]
  Real tangential_3;  ///< s_3 = -L e_o sin^2(theta) cos(theta), the '3' component of s e_theta (Eq. 19) [length]
};

/// Eq. (7)-(8) for 0 <= theta <= pi/2, e_o >= 0 (compressive), lever L > 0 (D/2 or q).
template <class Real>
affine_displacement<Real> affine_kinematics(Real e_o, Real theta, Real lever) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::theory::affine_kinematics";
  require_nonnegative(where, "e_o", e_o);
  // Eq. (7)-(8) hold on one octant of the sphere of normals; the closed forms integrate over theta in [0, pi/2]
  // (pi/2 rounded up: an angle computed as pi/2 may round to either neighbour).
  using std::nextafter;
  require_closed_interval(where, "theta", theta, Real(0), nextafter(detail::half_pi<Real>(), Real(2)));
  require_positive(where, "lever", lever);
  using std::cos;
  using std::sin;
  const Real s = sin(theta);
  const Real c = cos(theta);
  const Real le = lever * e_o;
  return {le * c * c, le * s * c, -le * s * s * c};
}

}  // namespace gelmech::theory
