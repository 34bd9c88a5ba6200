// Elastic modulus from the initial linear part of a stress-strain curve (seed, RESULTS AND DISCUSSION, Mechanical
// Properties, Figs. 6-7: "the initial profile is linear and the slope gives the elastic modulus of the network under
// compression"). The linear region is the longest initial run of points whose least-squares line leaves no residual
// above a tolerance, scanned until the criterion fails for `confirm` runs in a row (docs/analysis.md).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/analysis/estimate.hpp"
#include "gelmech/analysis/linear_fit.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::analysis {

template <class Real>
struct modulus_options {
  /// false (default): fit sigma = E eps + b. The intercept absorbs a residual stress of the relaxed state and an
  /// offset of the strain origin, which would otherwise bias E; it is reported with its error, so a user can check
  /// it against 0. true: sigma = E eps (smaller error when the origin is known to be exact).
  bool through_origin = false;
  /// A run [0, n) is linear when max_i |residual_i| <= max(rel_tol |E| (eps_{n-1} - eps_0), noise_k noise):
  /// rel_tol is the allowed deviation as a fraction of the stress the fitted line spans over the run [-].
  Real rel_tol = Real(0.005);
  Real noise = 0;        ///< known stress noise (one sigma) [stress]; 0: noise-free data
  Real noise_k = 4;      ///< residuals up to noise_k * noise are noise (P(|N(0,1)| > 4) = 6e-5 per point)
  std::size_t min_points = 4;  ///< shortest run considered (>= 3 with intercept, >= 2 through the origin)
  std::size_t max_points = 0;  ///< longest run considered (0: all points)
  /// The scan stops once this many consecutive runs fail (>= 1): a single noisy point does not end the region, and
  /// a long post-yield branch that is itself straight cannot swallow it (see elastic_modulus).
  std::size_t confirm = 3;
};

template <class Real>
struct modulus_result {
  estimate<Real> modulus;    ///< E, the slope [stress/strain], with its standard error
  estimate<Real> intercept;  ///< b [stress] (0 through the origin)
  linear_fit<Real> fit;      ///< the whole fit over the linear region (R^2, covariance, residuals)
  std::size_t n_points = 0;  ///< the linear region is points [0, n_points)
  Real strain_end = 0;       ///< strain of the last point of the linear region
  Real tolerance = 0;        ///< the residual threshold of the chosen run [stress]
  bool criterion_met = false;  ///< some run of >= min_points points is linear; false: the min_points fit is returned
};

/// Elastic modulus over the longest initial linear run of (strain, stress). Strains must increase strictly; every
/// value must be finite. Throws gelmech::invalid_argument naming the offending parameter otherwise.
/// Runs n = min_points, min_points + 1, ... are fitted in turn; the region is the longest passing run seen before
/// `confirm` consecutive runs fail after a pass (failures before the first pass, short runs whose stress span is
/// comparable to the noise, do not stop the scan). Not the run before the first failure: one noisy point can fail
/// a run spuriously. Not the longest passing run overall: the tolerance grows with the run's span, so a long
/// straight post-yield branch eventually passes with the kink buried at its start (a 10 % slope drop after 21 of
/// 400 points would report the post-yield slope; tests/analysis/test_stress_strain.cpp).
template <class Real>
modulus_result<Real> elastic_modulus(const std::vector<Real>& strain, const std::vector<Real>& stress,
                                     const modulus_options<Real>& opt = {}) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::elastic_modulus";
  detail::require_same_size(where, "stress", stress, "strain", strain);
  detail::require_increasing(where, "strain", strain);
  detail::require_all_finite(where, "stress", stress);
  require_nonnegative(where, "rel_tol", opt.rel_tol);
  require_nonnegative(where, "noise", opt.noise);
  require_nonnegative(where, "noise_k", opt.noise_k);
  const std::size_t need = opt.through_origin ? 2 : 3;
  if (opt.min_points < need)
    throw_invalid_argument(where, "min_points", opt.min_points,
                           opt.through_origin ? "must be >= 2 through the origin" : "must be >= 3 with an intercept");
  detail::require_min_size(where, "strain", strain, opt.min_points, "at least min_points points");
  const std::size_t nmax = opt.max_points == 0 ? strain.size() : std::min(opt.max_points, strain.size());
  if (nmax < opt.min_points) throw_invalid_argument(where, "max_points", opt.max_points, "must be >= min_points");
  if (opt.confirm < 1) throw_invalid_argument(where, "confirm", opt.confirm, "must be >= 1");

  modulus_result<Real> best;
  auto threshold = [&](const linear_fit<Real>& f, std::size_t n) {
    using std::abs;
    return std::max(opt.rel_tol * abs(f.slope) * (strain[n - 1] - strain[0]), opt.noise_k * opt.noise);
  };
  std::size_t failures = 0;  // consecutive failing runs
  for (std::size_t n = opt.min_points; n <= nmax && failures < opt.confirm; ++n) {
    const linear_fit<Real> f = fit_line(strain, stress, 0, n, opt.through_origin);
    const Real thr = threshold(f, n);
    if (f.max_abs_residual <= thr) {
      best.fit = f;
      best.n_points = n;
      best.tolerance = thr;
      best.criterion_met = true;
      failures = 0;
    } else if (best.criterion_met) {
      ++failures;  // failures before the first pass (short noisy runs) do not end the scan
    }
  }
  if (!best.criterion_met) {
    best.fit = fit_line(strain, stress, 0, opt.min_points, opt.through_origin);
    best.n_points = opt.min_points;
    best.tolerance = threshold(best.fit, opt.min_points);
  }
  best.modulus = {best.fit.slope, best.fit.se_slope};
  best.intercept = {best.fit.intercept, best.fit.se_intercept};
  best.strain_end = strain[best.n_points - 1];
  return best;
}

}  // namespace gelmech::analysis
