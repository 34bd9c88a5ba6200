// Internals of gelmech::theory: an angle in [0, pi/2] carried with its sine, cosine, 1 - cos and 1 - sin,
// each to a few ulps, so that the angular integrals of Eq. (18)-(20) can be written without cancellation
// both near theta = 0 and near theta = pi/2 (see docs/theory.md, "Cancellation-free forms").
#pragma once

#include <cmath>
#include <limits>

#include "gelmech/theory/detail/math.hpp"

namespace gelmech::theory::detail {

template <class Real>
struct angle {
  Real sin;            ///< sin(theta)
  Real cos;            ///< cos(theta)
  Real one_minus_cos;  ///< 1 - cos(theta) = sin^2/(1 + cos): accurate as theta -> 0
  Real one_minus_sin;  ///< 1 - sin(theta) = cos^2/(1 + sin): accurate as theta -> pi/2

  static angle zero() { return {Real(0), Real(1), Real(0), Real(1)}; }
  static angle right() { return {Real(1), Real(0), Real(1), Real(0)}; }

  /// From theta itself (0 <= theta <= half_pi<Real>() rounded up): libm's sin and cos of the exact argument.
  static angle from_theta(Real theta) {
    using std::cos;
    using std::sin;
    Real s = sin(theta);
    Real c = cos(theta);
    if (c < Real(0)) {  // float's pi/2 rounds above the true pi/2: treat it as pi/2
      c = Real(0);
      s = Real(1);
    }
    return from_sin_cos(s, c);
  }

  /// From t = tan(theta) >= 0 (t = +inf gives pi/2); hypot keeps t^2 from overflowing.
  static angle from_tan(Real t) {
    using std::hypot;
    using std::isinf;
    if (isinf(t)) return right();
    const Real h = hypot(Real(1), t);
    return from_sin_cos(t / h, Real(1) / h);
  }

  /// From k = cot(theta) >= 0, i.e. tan of the complement: accurate cos(theta) when theta is near pi/2.
  static angle from_cot(Real k) {
    using std::hypot;
    using std::isinf;
    if (isinf(k)) return zero();
    const Real h = hypot(Real(1), k);
    return from_sin_cos(Real(1) / h, k / h);
  }

  static angle from_sin_cos(Real s, Real c) {
    // 1 - cos = sin^2/(1 + cos) and 1 - sin = cos^2/(1 + sin): ratios of positive terms, no cancellation.
    return {s, c, s * s / (Real(1) + c), c * c / (Real(1) + s)};
  }
};

}  // namespace gelmech::theory::detail
