// The angular integrals of the orientation-averaged stress, Eq. (18) and (20) (corrected, see docs/theory.md),
// in cancellation-free forms. With c = cos(theta), s = sin(theta):
//   int_0^theta   sin^3 cos^2 = 2/15 - c^3/3 + c^5/5 = (1-c)^2 (3c^3 + 6c^2 + 4c + 2)/15   (seed: 2/15 - (c^3 - c^5))
//   int_theta^pi/2 sin^3 cos^2 = c^3 (5 - 3c^2)/15
//   int_0^theta   cos^3 sin^2 = s^3 (5 - 3s^2)/15
//   int_theta^pi/2 cos^3 sin^2 = 2/15 - s^3/3 + s^5/5 = (1-s)^2 (3s^3 + 6s^2 + 4s + 2)/15   (seed: c^3 - c^5)
//   int_0^theta   sin^2 cos = s^3/3,    int_theta^pi/2 sin^2 cos = (1-s)(1 + s + s^2)/3
//   int_0^theta   cos^4 sin = (1-c)(1 + c + c^2 + c^3 + c^4)/5,   int_theta^pi/2 cos^4 sin = c^5/5  (Eq. 18: 1/5)
// with 1 - c = sin^2/(1 + c) and 1 - s = cos^2/(1 + s). Over an interior interval [a, b] the quartics
// x^2 (1 - x^2) (x = cos or sin) are integrated exactly by 3-node Gauss-Legendre, with 1 - x at each node formed as
// a sum of non-negative terms, so no form subtracts nearly equal numbers.
#pragma once

#include <cmath>

#include "gelmech/core/error.hpp"
#include "gelmech/theory/detail/angle.hpp"
#include "gelmech/theory/detail/math.hpp"

namespace gelmech::theory {

namespace detail {

// ---- one-sided forms: integrals from 0 to theta, and from theta to pi/2 -------------------------------------
template <class Real>
Real sin3cos2_from_zero(const angle<Real>& t) {
  const Real c = t.cos, u = t.one_minus_cos;
  return u * u * (((Real(3) * c + Real(6)) * c + Real(4)) * c + Real(2)) / Real(15);
}
template <class Real>
Real sin3cos2_to_right(const angle<Real>& t) {
  const Real c = t.cos;
  return c * c * c * (Real(5) - Real(3) * c * c) / Real(15);
}
template <class Real>
Real cos3sin2_from_zero(const angle<Real>& t) {
  const Real s = t.sin;
  return s * s * s * (Real(5) - Real(3) * s * s) / Real(15);
}
template <class Real>
Real cos3sin2_to_right(const angle<Real>& t) {
  const Real s = t.sin, u = t.one_minus_sin;
  return u * u * (((Real(3) * s + Real(6)) * s + Real(4)) * s + Real(2)) / Real(15);
}
template <class Real>
Real sin2cos_from_zero(const angle<Real>& t) {
  return t.sin * t.sin * t.sin / Real(3);
}
template <class Real>
Real sin2cos_to_right(const angle<Real>& t) {
  const Real s = t.sin;
  return t.one_minus_sin * ((s + Real(1)) * s + Real(1)) / Real(3);
}
template <class Real>
Real cos4sin_from_zero(const angle<Real>& t) {
  const Real c = t.cos;
  return t.one_minus_cos * ((((c + Real(1)) * c + Real(1)) * c + Real(1)) * c + Real(1)) / Real(5);
}
template <class Real>
Real cos4sin_to_right(const angle<Real>& t) {
  const Real c2 = t.cos * t.cos;
  return c2 * c2 * t.cos / Real(5);
}

// ---- interior intervals ---------------------------------------------------------------------------------------
/// int_{x0}^{x0+dx} x^2 (1 - x^2) dx for 0 <= x0 <= x0 + dx <= 1, given u1 = 1 - (x0 + dx) >= 0.
/// 3-node Gauss-Legendre is exact for this quartic; at each node x = x0 + dx t and 1 - x = u1 + dx (1 - t) are
/// sums of non-negative terms, and the weights are positive, so the result has a small relative error.
template <class Real>
Real quartic_gl3(Real x0, Real dx, Real u1) {
  const Real t1 = Real(0.11270166537925831148207346002176003891670782947084L);  // (1 - sqrt(3/5))/2
  const Real t2 = Real(0.5);
  const Real t3 = Real(0.88729833462074168851792653997823996108329217052916L);  // (1 + sqrt(3/5))/2
  auto g = [&](Real t, Real one_minus_t) {
    const Real x = x0 + dx * t;
    const Real u = u1 + dx * one_minus_t;
    return x * x * u * (Real(1) + x);
  };
  return dx * (Real(5) * g(t1, t3) + Real(8) * g(t2, t2) + Real(5) * g(t3, t1)) / Real(18);
}

/// An interval [lo, hi] of [0, pi/2] with dcos = cos(lo) - cos(hi) >= 0 and dsin = sin(hi) - sin(lo) >= 0.
template <class Real>
struct arc {
  angle<Real> lo, hi;
  Real dcos, dsin;
};

template <class Real>
Real sin3cos2_over(const arc<Real>& a) {  // x = cos: from cos(hi) to cos(lo)
  return quartic_gl3(a.hi.cos, a.dcos, a.lo.one_minus_cos);
}
template <class Real>
Real cos3sin2_over(const arc<Real>& a) {  // y = sin: from sin(lo) to sin(hi)
  return quartic_gl3(a.lo.sin, a.dsin, a.hi.one_minus_sin);
}
template <class Real>
Real sin2cos_over(const arc<Real>& a) {  // (y1^3 - y0^3)/3 = dy (y0^2 + y0 y1 + y1^2)/3
  const Real y0 = a.lo.sin, y1 = a.hi.sin;
  return a.dsin * (y0 * y0 + y0 * y1 + y1 * y1) / Real(3);
}
template <class Real>
Real cos4sin_over(const arc<Real>& a) {  // (x1^5 - x0^5)/5 = dx (x0^4 + x0^3 x1 + ... + x1^4)/5
  const Real x0 = a.hi.cos, x1 = a.lo.cos;
  const Real h = (((x0 + x1) * x0 + x1 * x1) * x0 + x1 * x1 * x1) * x0 + x1 * x1 * x1 * x1;
  return a.dcos * h / Real(5);
}

/// The interval [a, b] from two angles given as numbers: differences by product formulas (no cancellation).
template <class Real>
arc<Real> make_arc(Real a, Real b) {
  using std::sin;
  const Real half_width = (b - a) / Real(2);  // exact or 0.5 ulp
  const Real sin_hw = sin(half_width);
  // cos a - cos b = 2 sin((a+b)/2) sin((b-a)/2);  sin b - sin a = 2 sin((chi_a + chi_b)/2) sin((b-a)/2).
  const Real dcos = Real(2) * sin((a + b) / Real(2)) * sin_hw;
  const Real dsin = Real(2) * sin((complement(a) + complement(b)) / Real(2)) * sin_hw;
  return {angle<Real>::from_theta(a), angle<Real>::from_theta(b), dcos, dsin};
}

template <class Real>
void check_interval(const char* where, Real a, Real b) {
  require_closed_interval(where, "a", a, Real(0), half_pi<Real>());
  require_closed_interval(where, "b", b, a, half_pi<Real>());
}

/// Dispatch: [0, b] and [a, pi/2] to the one-sided forms, interior intervals to the Gauss form.
template <class Real, class FromZero, class ToRight, class Over>
Real interval_integral(const char* where, Real a, Real b, FromZero from_zero, ToRight to_right, Over over) {
  check_real<Real>();
  check_interval(where, a, b);
  if (a == b) return Real(0);
  if (a == Real(0)) {
    if (b == half_pi<Real>()) return from_zero(angle<Real>::right());
    return from_zero(angle<Real>::from_theta(b));
  }
  if (b == half_pi<Real>()) return to_right(angle<Real>::from_theta(a));
  return over(make_arc(a, b));
}

}  // namespace detail

/// int_a^b sin^3(theta) cos^2(theta) dtheta, 0 <= a <= b <= pi/2: the elastic tangential term of Eq. (20)
/// (int_0^theta_r: 2/15 - cos^3/3 + cos^5/5, which the seed prints as 2/15 - (cos^3 - cos^5)).
template <class Real>
Real int_sin3cos2(Real a, Real b) {
  return detail::interval_integral("gelmech::theory::int_sin3cos2", a, b, detail::sin3cos2_from_zero<Real>,
                                   detail::sin3cos2_to_right<Real>, detail::sin3cos2_over<Real>);
}

/// int_a^b cos^3(theta) sin^2(theta) dtheta: the friction term of Eq. (20)
/// (int_theta_r^pi/2: 2/15 - sin^3/3 + sin^5/5, which the seed prints as cos^3 - cos^5).
template <class Real>
Real int_cos3sin2(Real a, Real b) {
  return detail::interval_integral("gelmech::theory::int_cos3sin2", a, b, detail::cos3sin2_from_zero<Real>,
                                   detail::cos3sin2_to_right<Real>, detail::cos3sin2_over<Real>);
}

/// int_a^b sin^2(theta) cos(theta) dtheta: the attraction part mu F0 of the Coulomb force (dropped in Eq. 19-20).
template <class Real>
Real int_sin2cos(Real a, Real b) {
  return detail::interval_integral("gelmech::theory::int_sin2cos", a, b, detail::sin2cos_from_zero<Real>,
                                   detail::sin2cos_to_right<Real>, detail::sin2cos_over<Real>);
}

/// int_a^b cos^4(theta) sin(theta) dtheta: the normal term, Eq. (18) (= 1/5 over [0, pi/2]).
template <class Real>
Real int_cos4sin(Real a, Real b) {
  return detail::interval_integral("gelmech::theory::int_cos4sin", a, b, detail::cos4sin_from_zero<Real>,
                                   detail::cos4sin_to_right<Real>, detail::cos4sin_over<Real>);
}

}  // namespace gelmech::theory
