// Power-law fit y = A x^b by ordinary least squares on (ln x, ln y), with standard errors: the helper later
// issues reuse for E(phi), q(phi), alpha(phi) and P_Y(phi). Centred two-pass sums (no normal-equation
// cancellation when the ln x are far from 0).
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/theory/detail/math.hpp"

namespace gelmech::theory {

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

  Real operator()(Real x) const {
    using std::pow;
    return prefactor * pow(x, exponent);
  }
};

/// OLS of ln y on ln x. Needs n >= 3 points with x, y > 0 and finite, not all x equal.
/// se_b = s / sqrt(Sxx), se_lnA = s sqrt(1/n + mean^2/Sxx), cov = -mean s^2 / Sxx, s^2 = SSR/(n-2).
template <class Real>
power_law_fit<Real> fit_power_law(const std::vector<Real>& x, const std::vector<Real>& y) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::theory::fit_power_law";
  const std::size_t n = x.size();
  if (y.size() != n) {
    const std::string req = "must equal x.size() = " + std::to_string(n);
    throw_invalid_argument(where, "y.size()", y.size(), req.c_str());
  }
  if (n < 3) throw_invalid_argument(where, "x.size()", n, "must be >= 3 (two parameters and a residual)");
  using std::exp;
  using std::log;
  using std::sqrt;
  std::vector<Real> lx(n), ly(n);
  Real mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    detail::require_positive_at(where, "x", i, x[i]);
    detail::require_positive_at(where, "y", i, y[i]);
    lx[i] = log(x[i]);
    ly[i] = log(y[i]);
    mx += lx[i];
    my += ly[i];
  }
  mx /= Real(n);
  my /= Real(n);
  Real sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Real dx = lx[i] - mx, dy = ly[i] - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (!(sxx > Real(0))) throw_invalid_argument(where, "x[0]", x[0], "and all other x are equal: no exponent to fit");
  power_law_fit<Real> f{};
  f.n = n;
  f.exponent = sxy / sxx;
  f.log_prefactor = my - f.exponent * mx;
  f.prefactor = exp(f.log_prefactor);
  Real ssr = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Real r = ly[i] - my - f.exponent * (lx[i] - mx);
    ssr += r * r;
  }
  const Real s2 = ssr / Real(n - 2);
  f.residual_std = sqrt(s2);
  f.se_exponent = sqrt(s2 / sxx);
  f.se_log_prefactor = sqrt(s2 * (Real(1) / Real(n) + mx * mx / sxx));
  f.cov_log_prefactor_exponent = -mx * s2 / sxx;
  f.r_squared = (syy > Real(0)) ? Real(1) - ssr / syy : Real(1);
  return f;
}

}  // namespace gelmech::theory
