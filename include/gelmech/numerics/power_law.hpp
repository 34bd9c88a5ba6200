// Power laws y = A x^b: the ordinary least-squares fit of ln y on ln x (fit_power_law, through fit_line: centred
// two-pass sums, no normal-equation cancellation when the ln x are far from 0) with standard errors, and the same
// fit named and with Student-t confidence intervals (power_law). Used by the theory's checks and by every
// power law of the analysis module (P_Y, E, q, alpha against phi; the gelation fit).
#pragma once

#include <boost/math/distributions/students_t.hpp>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/numerics/detail/checks.hpp"
#include "gelmech/numerics/estimate.hpp"
#include "gelmech/numerics/least_squares.hpp"

namespace gelmech::numerics {

template <class Real>
struct power_law_fit {
  Real prefactor;                   ///< A
  Real exponent;                    ///< b
  Real log_prefactor;               ///< ln A
  Real se_log_prefactor;            ///< standard error of ln A
  Real se_exponent;                 ///< standard error of b
  Real cov_log_prefactor_exponent;  ///< covariance of (ln A, b)
  Real r_squared;                   ///< coefficient of determination in log space
  Real residual_std;                ///< sqrt(SSR / (n - 2)) in log space
  std::size_t n;                    ///< number of points

  /// A x^b.
  Real operator()(Real x) const {
    using std::pow;
    return prefactor * pow(x, exponent);
  }
};

/// OLS of ln y on ln x (fit_line on the logarithms). Needs n >= 3 points with x, y > 0 and finite, not all ln x
/// equal. se_b = s / sqrt(Sxx), se_lnA = s sqrt(1/n + mean^2/Sxx), cov = -mean s^2 / Sxx, s^2 = SSR/(n-2).
template <class Real>
power_law_fit<Real> fit_power_law(const std::vector<Real>& x, const std::vector<Real>& y) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::numerics::fit_power_law";
  const std::size_t n = x.size();
  detail::require_same_size(where, "y", y, "x", x);
  if (n < 3) throw_invalid_argument(where, "x.size()", n, "must be >= 3 (two parameters and a residual)");
  detail::require_all_positive(where, "x", x);
  detail::require_all_positive(where, "y", y);
  using std::exp;
  using std::log;
  std::vector<Real> lx(n), ly(n);
  for (std::size_t i = 0; i < n; ++i) {
    lx[i] = log(x[i]);
    ly[i] = log(y[i]);
  }
  if (std::all_of(lx.begin(), lx.end(), [&](Real v) { return v == lx[0]; }))
    throw_invalid_argument(where, "x[0]", x[0], "and all other x are equal: no exponent to fit");
  const linear_fit<Real> line = fit_line(lx, ly);
  power_law_fit<Real> f{};
  f.n = n;
  f.exponent = line.slope;
  f.log_prefactor = line.intercept;
  f.prefactor = exp(f.log_prefactor);
  f.residual_std = line.residual_std;
  f.se_exponent = line.se_slope;
  f.se_log_prefactor = line.se_intercept;
  f.cov_log_prefactor_exponent = line.cov_slope_intercept;
  f.r_squared = line.r_squared;
  return f;
}

/// Two-sided Student-t quantile t_{(1+level)/2, dof}: the half-width of a confidence interval in standard errors.
template <class Real>
Real student_t_factor(std::size_t dof, Real level) {
  constexpr const char* where = "gelmech::numerics::student_t_factor";
  if (dof == 0) throw_invalid_argument(where, "dof", dof, "must be >= 1");
  require_open_interval(where, "level", level, Real(0), Real(1));
  const boost::math::students_t_distribution<Real> t(static_cast<Real>(dof));
  return boost::math::quantile(boost::math::complement(t, (1 - level) / 2));
}

/// A power-law fit with its quantity's name, its estimates and their confidence intervals.
template <class Real>
struct power_law_result {
  std::string quantity;              ///< what y is ("P_Y", "E", "q", "alpha" or the caller's name)
  power_law_fit<Real> fit;           ///< the OLS fit in log space (standard errors, covariance, R^2)
  estimate<Real> exponent;           ///< b
  estimate<Real> prefactor;          ///< A; std_error = A se(ln A) (delta method)
  interval<Real> exponent_ci;        ///< b -+ t se(b)
  interval<Real> prefactor_ci;       ///< exp(ln A -+ t se(ln A)) (asymmetric, always > 0)
  Real level = 0;                    ///< confidence level of the intervals
  Real t_factor = 0;                 ///< t_{(1+level)/2, n-2}

  /// A x^b.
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

namespace detail {

/// The input fit_power_law needs, checked under the caller's names: sizes, n >= 3, all > 0, x not constant.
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

/// y = A x^b through fit_power_law (n >= 3, x and y > 0, not all x equal), named and with intervals at `level`.
/// Exponent and prefactor with their standard errors: .exponent, .prefactor (estimate{value, std_error}).
template <class Real>
power_law_result<Real> power_law(const std::vector<Real>& x, const std::vector<Real>& y, std::string quantity = "y",
                                 detail::nondeduced<Real> level = Real(0.95)) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::numerics::power_law";
  // checked here too, so that the message names the function the caller called
  detail::check_power_law_input(where, "x", x, "y", y);
  require_open_interval(where, "level", level, Real(0), Real(1));
  using std::exp;
  power_law_result<Real> r;
  r.quantity = std::move(quantity);
  r.fit = fit_power_law(x, y);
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

}  // namespace gelmech::numerics
