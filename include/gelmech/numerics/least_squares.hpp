// Ordinary least-squares straight line y = slope x + intercept (or through the origin, y = slope x) over a range
// of points, with textbook standard errors: gelmech's one least-squares routine (the elastic modulus, and every
// power-law fit through fit_power_law on logarithms, use it).
// Centred two-pass sums: strains of O(1e-3) with stresses of O(1e-4) lose nothing to normal-equation cancellation.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "gelmech/numerics/detail/checks.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::numerics {

template <class Real>
struct linear_fit {
  Real slope = 0;                ///< [y/x]
  Real intercept = 0;            ///< [y]; exactly 0 through the origin
  Real se_slope = 0;             ///< standard error of slope
  Real se_intercept = 0;         ///< standard error of intercept (0 through the origin)
  Real cov_slope_intercept = 0;  ///< covariance of (slope, intercept) (0 through the origin)
  Real r_squared = 0;            ///< 1 - SSR/SST; SST centred with an intercept, uncentred (sum y^2) without
  Real residual_std = 0;         ///< s = sqrt(SSR / dof)
  Real max_abs_residual = 0;     ///< max |y_i - fit(x_i)| [y]
  std::size_t n = 0;             ///< points used
  std::size_t dof = 0;           ///< n - 2 with an intercept, n - 1 through the origin
  bool through_origin = false;

  Real operator()(Real x) const noexcept { return slope * x + intercept; }
};

/// Least-squares line through points [first, first + count) of (x, y). With an intercept needs count >= 3 and
/// not all x equal; through the origin count >= 2 and not all x zero (a residual degree of freedom is needed for
/// the standard errors). Standard errors: s^2 = SSR/dof; with intercept se_b = s/sqrt(Sxx),
/// se_a = s sqrt(1/n + xbar^2/Sxx), cov = -xbar s^2/Sxx; through the origin se_b = s/sqrt(sum x^2).
template <class Real>
linear_fit<Real> fit_line(const std::vector<Real>& x, const std::vector<Real>& y, std::size_t first, std::size_t count,
                          bool through_origin = false) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::numerics::fit_line";
  detail::require_same_size(where, "y", y, "x", x);
  if (first > x.size() || count > x.size() - first) {
    const std::string req = "must be <= x.size() - first = " + std::to_string(first > x.size() ? 0 : x.size() - first);
    throw_invalid_argument(where, "count", count, req.c_str());
  }
  const std::size_t need = through_origin ? 2 : 3;
  if (count < need)
    throw_invalid_argument(where, "count", count,
                           through_origin ? "must be >= 2 (one parameter and a residual)"
                                          : "must be >= 3 (two parameters and a residual)");
  using std::sqrt;
  const std::size_t end = first + count;
  for (std::size_t i = first; i < end; ++i) {
    if (!std::isfinite(x[i])) throw_invalid_argument(where, detail::indexed("x", i).c_str(), x[i], "must be finite");
    if (!std::isfinite(y[i])) throw_invalid_argument(where, detail::indexed("y", i).c_str(), y[i], "must be finite");
  }
  linear_fit<Real> f;
  f.n = count;
  f.through_origin = through_origin;
  f.dof = count - (through_origin ? 1 : 2);
  Real sst = 0;
  if (through_origin) {
    Real sxx = 0, sxy = 0;
    for (std::size_t i = first; i < end; ++i) {
      sxx += x[i] * x[i];
      sxy += x[i] * y[i];
      sst += y[i] * y[i];
    }
    if (!(sxx > Real(0))) throw_invalid_argument(where, "x", x[first], "and all other x of the range are 0: no slope");
    f.slope = sxy / sxx;
    f.intercept = 0;
    Real ssr = 0;
    for (std::size_t i = first; i < end; ++i) {
      const Real r = y[i] - f.slope * x[i];
      ssr += r * r;
      f.max_abs_residual = std::max(f.max_abs_residual, std::abs(r));
    }
    const Real s2 = ssr / Real(f.dof);
    f.residual_std = sqrt(s2);
    f.se_slope = sqrt(s2 / sxx);
    f.r_squared = sst > Real(0) ? Real(1) - ssr / sst : Real(1);
    return f;
  }
  Real mx = 0, my = 0;
  for (std::size_t i = first; i < end; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= Real(count);
  my /= Real(count);
  Real sxx = 0, sxy = 0;
  for (std::size_t i = first; i < end; ++i) {
    const Real dx = x[i] - mx, dy = y[i] - my;
    sxx += dx * dx;
    sxy += dx * dy;
    sst += dy * dy;
  }
  if (!(sxx > Real(0))) throw_invalid_argument(where, "x", x[first], "and all other x of the range are equal: no slope");
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  Real ssr = 0;
  for (std::size_t i = first; i < end; ++i) {
    const Real r = (y[i] - my) - f.slope * (x[i] - mx);  // centred: no cancellation of slope*x + intercept
    ssr += r * r;
    f.max_abs_residual = std::max(f.max_abs_residual, std::abs(r));
  }
  const Real s2 = ssr / Real(f.dof);
  f.residual_std = sqrt(s2);
  f.se_slope = sqrt(s2 / sxx);
  f.se_intercept = sqrt(s2 * (Real(1) / Real(count) + mx * mx / sxx));
  f.cov_slope_intercept = -mx * s2 / sxx;
  f.r_squared = sst > Real(0) ? Real(1) - ssr / sst : Real(1);
  return f;
}

/// The whole arrays.
template <class Real>
linear_fit<Real> fit_line(const std::vector<Real>& x, const std::vector<Real>& y, bool through_origin = false) {
  return fit_line(x, y, 0, x.size(), through_origin);
}

}  // namespace gelmech::numerics
