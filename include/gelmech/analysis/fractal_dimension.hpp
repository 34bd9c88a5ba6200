// Fractal dimension from the correlation length over several phi (seed, RESULTS AND DISCUSSION, Particle
// arrangement, Fig. 5, and THEORY: q/D ~ phi^(-1/(d - d_f)); "if a fractal network was assumed, the data can be fit
// to a power-law relation where the exponent is given by -1/(d - d_f)"; q ~ phi^(-1.55), d_f = 2.3): q = A phi^(-s),
// d_f = d - 1/s.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "gelmech/analysis/estimate.hpp"
#include "gelmech/analysis/power_laws.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::analysis {

template <class Real>
struct fractal_dimension_result {
  bool valid = false;           ///< q decreases with phi (s > 0); otherwise d_f is NaN
  estimate<Real> d_f;           ///< d - 1/s; std_error = se(s)/s^2 (delta method)
  estimate<Real> s;             ///< q ~ phi^(-s)
  interval<Real> d_f_ci;        ///< the exponent's interval mapped through d_f = d + 1/b (monotone); an end is
                                ///< -inf when the interval of b reaches 0
  Real d = 3;                   ///< Euclidean dimension used
  power_law_result<Real> law;   ///< the q(phi) fit
};

/// d_f from (phi, q) pairs (n >= 3, all > 0). The exponent's interval maps exactly; the standard error is the
/// first-order one.
template <class Real>
fractal_dimension_result<Real> fractal_dimension(const std::vector<Real>& phi, const std::vector<Real>& q,
                                                 detail::nondeduced<Real> d = Real(3),
                                                 detail::nondeduced<Real> level = Real(0.95)) {
  constexpr const char* where = "gelmech::analysis::fractal_dimension";
  detail::check_power_law_input(where, "phi", phi, "q", q);
  require_positive(where, "d", d);
  require_open_interval(where, "level", level, Real(0), Real(1));
  fractal_dimension_result<Real> r;
  r.d = d;
  r.law = correlation_length_law(phi, q, level);
  const Real b = r.law.fit.exponent, se_b = r.law.fit.se_exponent;
  r.s = {-b, se_b};
  constexpr Real nan = std::numeric_limits<Real>::quiet_NaN();
  constexpr Real inf = std::numeric_limits<Real>::infinity();
  if (!(b < Real(0))) {
    r.d_f = {nan, nan};
    r.d_f_ci = {nan, nan};
    return r;
  }
  r.valid = true;
  r.d_f = {d + 1 / b, se_b / (b * b)};
  const Real b_lo = r.law.exponent_ci.lo, b_hi = r.law.exponent_ci.hi;
  // d + 1/b decreases in b on b < 0: the low end of d_f comes from b_hi
  r.d_f_ci = {b_hi < Real(0) ? d + 1 / b_hi : -inf, d + 1 / b_lo};
  return r;
}

}  // namespace gelmech::analysis
