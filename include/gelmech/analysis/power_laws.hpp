// Power laws y = A x^b of the consolidation measurements against phi (seed, RESULTS AND DISCUSSION):
// P_Y(phi) (Fig. 9, slope 3.95), E(phi) (Fig. 7b), q(phi) (Fig. 5, exponent -1.55) and alpha(phi) (THEORY, after
// Eq. 21: alpha = 3.3 phi^(4/3)). Thin wrappers over theory::fit_power_law that name the quantity and add
// Student-t confidence intervals.
#pragma once

#include <boost/math/distributions/students_t.hpp>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/analysis/estimate.hpp"
#include "gelmech/core/error.hpp"
#include "gelmech/theory/power_law_fit.hpp"

namespace gelmech::analysis {

namespace detail {

/// The input theory::fit_power_law needs, checked under the caller's names: sizes, n >= 3, all > 0, x not constant.
template <class Real>
void check_power_law_input(const char* where, const char* xname, const std::vector<Real>& x, const char* yname,
                           const std::vector<Real>& y) {
  require_same_size(where, yname, y, xname, x);
  require_min_size(where, xname, x, 3, "two parameters and a residual");
  require_all_positive(where, xname, x);
  require_all_positive(where, yname, y);
  if (std::all_of(x.begin(), x.end(), [&](Real v) { return v == x[0]; }))
    throw_invalid_argument(where, indexed(xname, 0).c_str(), x[0], "and all other values are equal: no exponent to fit");
}

}  // namespace detail

/// Two-sided Student-t quantile t_{(1+level)/2, dof}: the half-width of a confidence interval in standard errors.
template <class Real>
Real student_t_factor(std::size_t dof, Real level) {
  constexpr const char* where = "gelmech::analysis::student_t_factor";
  if (dof == 0) throw_invalid_argument(where, "dof", dof, "must be >= 1");
  require_open_interval(where, "level", level, Real(0), Real(1));
  const boost::math::students_t_distribution<Real> t(static_cast<Real>(dof));
  return boost::math::quantile(boost::math::complement(t, (1 - level) / 2));
}

template <class Real>
struct power_law_result {
  std::string quantity;              ///< what y is ("P_Y", "E", "q", "alpha" or the caller's name)
  theory::power_law_fit<Real> fit;   ///< the OLS fit in log space (standard errors, covariance, R^2)
  estimate<Real> exponent;           ///< b
  estimate<Real> prefactor;          ///< A; std_error = A se(ln A) (delta method)
  interval<Real> exponent_ci;        ///< b -+ t se(b)
  interval<Real> prefactor_ci;       ///< exp(ln A -+ t se(ln A)) (asymmetric, always > 0)
  Real level = 0;                    ///< confidence level of the intervals
  Real t_factor = 0;                 ///< t_{(1+level)/2, n-2}

  Real operator()(Real x) const { return fit(x); }
  /// Confidence interval of the fitted mean response at x (in log space: ln A + b ln x -+ t se).
  interval<Real> predict_ci(Real x) const {
    using std::exp;
    using std::log;
    using std::sqrt;
    const Real lx = log(x);
    const Real var = fit.se_log_prefactor * fit.se_log_prefactor + lx * lx * fit.se_exponent * fit.se_exponent +
                     2 * lx * fit.cov_log_prefactor_exponent;
    const Real c = fit.log_prefactor + fit.exponent * lx, h = t_factor * sqrt(std::max(var, Real(0)));
    return {exp(c - h), exp(c + h)};
  }
};

/// y = A x^b through theory::fit_power_law (n >= 3, x and y > 0, not all x equal), named and with intervals at
/// `level`. Exponent and prefactor with their standard errors: .exponent, .prefactor (estimate{value, std_error}).
template <class Real>
power_law_result<Real> power_law(const std::vector<Real>& x, const std::vector<Real>& y, std::string quantity = "y",
                                 detail::nondeduced<Real> level = Real(0.95)) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::power_law";
  // checked here too, so that the message names the function the caller called
  detail::check_power_law_input(where, "x", x, "y", y);
  require_open_interval(where, "level", level, Real(0), Real(1));
  using std::exp;
  power_law_result<Real> r;
  r.quantity = std::move(quantity);
  r.fit = theory::fit_power_law(x, y);
  r.level = level;
  r.t_factor = student_t_factor(r.fit.n - 2, level);
  const Real t = r.t_factor;
  r.exponent = {r.fit.exponent, r.fit.se_exponent};
  r.prefactor = {r.fit.prefactor, r.fit.prefactor * r.fit.se_log_prefactor};
  r.exponent_ci = {r.fit.exponent - t * r.fit.se_exponent, r.fit.exponent + t * r.fit.se_exponent};
  r.prefactor_ci = {exp(r.fit.log_prefactor - t * r.fit.se_log_prefactor),
                    exp(r.fit.log_prefactor + t * r.fit.se_log_prefactor)};
  return r;
}

/// P_Y(phi): compressive yield stress against volume fraction.
template <class Real>
power_law_result<Real> yield_stress_law(const std::vector<Real>& phi, const std::vector<Real>& yield_stress,
                                        detail::nondeduced<Real> level = Real(0.95)) {
  detail::check_power_law_input("gelmech::analysis::yield_stress_law", "phi", phi, "yield_stress", yield_stress);
  return power_law(phi, yield_stress, "P_Y", level);
}

/// E(phi): elastic modulus in uniaxial compression against volume fraction.
template <class Real>
power_law_result<Real> modulus_law(const std::vector<Real>& phi, const std::vector<Real>& modulus,
                                   detail::nondeduced<Real> level = Real(0.95)) {
  detail::check_power_law_input("gelmech::analysis::modulus_law", "phi", phi, "modulus", modulus);
  return power_law(phi, modulus, "E", level);
}

/// q(phi): correlation length against volume fraction (for d_f see fractal_dimension).
template <class Real>
power_law_result<Real> correlation_length_law(const std::vector<Real>& phi, const std::vector<Real>& q,
                                              detail::nondeduced<Real> level = Real(0.95)) {
  detail::check_power_law_input("gelmech::analysis::correlation_length_law", "phi", phi, "q", q);
  return power_law(phi, q, "q", level);
}

/// alpha(phi): load-bearing fraction against volume fraction.
template <class Real>
power_law_result<Real> load_bearing_law(const std::vector<Real>& phi, const std::vector<Real>& alpha,
                                        detail::nondeduced<Real> level = Real(0.95)) {
  detail::check_power_law_input("gelmech::analysis::load_bearing_law", "phi", phi, "alpha", alpha);
  return power_law(phi, alpha, "alpha", level);
}

}  // namespace gelmech::analysis
