// The gelation volume fraction (seed, SIMULATION PROCEDURE: "the gelation concentration is inferred from the
// existence of a finite elastic modulus of the network"): (1) the onset of a modulus that is finite beyond its
// noise, bracketed by the data; (2) the threshold of a critical power law E = A (phi - phi_g)^t fitted to the gelled
// points, with errors.
#pragma once

#include <Eigen/Dense>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/analysis/estimate.hpp"
#include "gelmech/core/error.hpp"
#include "gelmech/theory/power_law_fit.hpp"

namespace gelmech::analysis {

template <class Real>
struct gelation_onset_options {
  Real k = 3;      ///< a modulus is finite when E - k se(E) > floor ...
  Real floor = 0;  ///< ... this noise floor [stress] (e.g. the modulus measured on an ungelled suspension)
};

template <class Real>
struct gelation_onset_result {
  bool found = false;          ///< some phi starts a run of finite moduli that lasts to the last point
  bool below_data = false;     ///< already the first point is finite: phi_g <= phi[0]
  std::size_t first_finite = 0;  ///< index of the onset (valid when found)
  interval<Real> bracket;      ///< phi_g in (phi[first_finite - 1], phi[first_finite]] (lo = 0 when below_data)
  estimate<Real> phi_g;        ///< the bracket's midpoint, std_error = half-width / sqrt(3) (uniform in the bracket)
  std::vector<bool> finite;    ///< the criterion, per point
};

/// Onset of a finite modulus over a series (phi strictly increasing, E finite, se(E) >= 0). The onset is the
/// first phi from which every later modulus is finite too ("sustained"), so a single spurious value below
/// gelation does not count.
template <class Real>
gelation_onset_result<Real> gelation_onset(const std::vector<Real>& phi, const std::vector<Real>& modulus,
                                           const std::vector<Real>& modulus_se,
                                           const gelation_onset_options<Real>& opt = {}) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::gelation_onset";
  detail::require_min_size(where, "phi", phi, 1, "at least one point");
  detail::require_same_size(where, "modulus", modulus, "phi", phi);
  detail::require_same_size(where, "modulus_se", modulus_se, "phi", phi);
  detail::require_increasing(where, "phi", phi);
  detail::require_all_finite(where, "modulus", modulus);
  detail::require_all_nonnegative(where, "modulus_se", modulus_se);
  require_nonnegative(where, "k", opt.k);
  require_finite(where, "floor", opt.floor);
  constexpr Real nan = std::numeric_limits<Real>::quiet_NaN();
  const std::size_t n = phi.size();
  gelation_onset_result<Real> r;
  r.finite.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.finite[i] = modulus[i] - opt.k * modulus_se[i] > opt.floor;
  std::size_t k = n;
  while (k > 0 && r.finite[k - 1]) --k;  // k = start of the final run of finite points
  r.phi_g = {nan, nan};
  r.bracket = {nan, nan};
  if (k == n) return r;
  r.found = true;
  r.first_finite = k;
  r.below_data = k == 0;
  r.bracket = {k == 0 ? Real(0) : phi[k - 1], phi[k]};
  using std::sqrt;
  r.phi_g = {(r.bracket.lo + r.bracket.hi) / 2, (r.bracket.hi - r.bracket.lo) / (2 * sqrt(Real(3)))};
  return r;
}

template <class Real>
struct critical_fit_options {
  Real phi_g_min = 0;       ///< lower end of the phi_g search [-]
  int grid = 200;           ///< grid points of the coarse scan in u = ln(phi_min - phi_g)
  Real closest = Real(1e-6);  ///< phi_g stays below phi_min (1 - closest): the log of phi - phi_g stays finite
};

template <class Real>
struct critical_fit_result {
  estimate<Real> phi_g;      ///< threshold [-]
  estimate<Real> exponent;   ///< t
  estimate<Real> prefactor;  ///< A [stress]; std_error = A se(ln A)
  Eigen::Matrix<Real, 3, 3> covariance;  ///< of (ln A, t, phi_g): s^2 (J^T J)^-1 at the optimum
  Real residual_std = 0;     ///< sqrt(SSR/(n - 3)) of ln E
  std::size_t n = 0, dof = 0;
  bool at_boundary = false;  ///< the best phi_g is at an end of the search range (then the errors mean little)
  Real operator()(Real phi) const {
    using std::pow;
    return prefactor.value * pow(phi - phi_g.value, exponent.value);
  }
};

/// Least squares of ln E = ln A + t ln(phi - phi_g) over points with E > 0 (pass the gelled points, e.g. from
/// gelation_onset's first_finite on). For a fixed phi_g the fit is linear (theory::fit_power_law on phi - phi_g),
/// so SSR is profiled over phi_g in [phi_g_min, phi_min): a coarse scan in u = ln(phi_min - phi_g), then Brent's
/// minimisation (Boost.Math) between the neighbours of the best grid point. Needs n >= 4 (three parameters and a
/// residual). Errors: the Gauss-Newton covariance of the three-parameter model at the optimum.
template <class Real>
critical_fit_result<Real> fit_critical_power_law(const std::vector<Real>& phi, const std::vector<Real>& modulus,
                                                 const critical_fit_options<Real>& opt = {}) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::fit_critical_power_law";
  detail::require_min_size(where, "phi", phi, 4, "three parameters and a residual");
  detail::require_same_size(where, "modulus", modulus, "phi", phi);
  detail::require_increasing(where, "phi", phi);
  detail::require_all_positive(where, "phi", phi);
  detail::require_all_positive(where, "modulus", modulus);
  require_nonnegative(where, "phi_g_min", opt.phi_g_min);
  if (!(opt.phi_g_min < phi[0]))
    throw_invalid_argument(where, "phi_g_min", opt.phi_g_min, "must be < phi[0]");
  if (opt.grid < 3) throw_invalid_argument(where, "grid", opt.grid, "must be >= 3");
  require_open_interval(where, "closest", opt.closest, Real(0), Real(1));
  using std::exp;
  using std::log;
  using std::sqrt;
  const std::size_t n = phi.size();
  const Real phi0 = phi[0];
  std::vector<Real> x(n);
  auto ssr_at = [&](Real u) {  // u = ln(phi0 - phi_g)
    const Real pg = phi0 - exp(u);
    for (std::size_t i = 0; i < n; ++i) x[i] = phi[i] - pg;
    const auto f = theory::fit_power_law(x, modulus);
    return f.residual_std * f.residual_std * Real(n - 2);
  };
  const Real u_lo = log(phi0 * opt.closest), u_hi = log(phi0 - opt.phi_g_min);
  int best = 0;
  Real best_ssr = std::numeric_limits<Real>::infinity();
  for (int k = 0; k < opt.grid; ++k) {
    const Real u = u_lo + (u_hi - u_lo) * Real(k) / Real(opt.grid - 1);
    const Real s = ssr_at(u);
    if (s < best_ssr) {
      best_ssr = s;
      best = k;
    }
  }
  auto u_of = [&](int k) { return u_lo + (u_hi - u_lo) * Real(k) / Real(opt.grid - 1); };
  const Real a = u_of(std::max(best - 1, 0)), b = u_of(std::min(best + 1, opt.grid - 1));
  std::uintmax_t iters = 200;
  const auto m = boost::math::tools::brent_find_minima(ssr_at, a, b, std::numeric_limits<Real>::digits / 2, iters);
  const Real u = m.second <= best_ssr ? m.first : u_of(best);
  const Real pg = phi0 - exp(u);
  for (std::size_t i = 0; i < n; ++i) x[i] = phi[i] - pg;
  const auto f = theory::fit_power_law(x, modulus);

  critical_fit_result<Real> r;
  r.n = n;
  r.dof = n - 3;
  r.at_boundary = best == 0 || best == opt.grid - 1;
  Real ssr = 0;
  Eigen::Matrix<Real, Eigen::Dynamic, 3> J(n, 3);
  for (std::size_t i = 0; i < n; ++i) {
    const Real lx = log(x[i]);
    const Real res = log(modulus[i]) - (f.log_prefactor + f.exponent * lx);
    ssr += res * res;
    J(Eigen::Index(i), 0) = 1;
    J(Eigen::Index(i), 1) = lx;
    J(Eigen::Index(i), 2) = -f.exponent / x[i];
  }
  const Real s2 = ssr / Real(r.dof);
  r.residual_std = sqrt(s2);
  const Eigen::Matrix<Real, 3, 3> JtJ = J.transpose() * J;
  Eigen::FullPivLU<Eigen::Matrix<Real, 3, 3>> lu(JtJ);
  constexpr Real nan = std::numeric_limits<Real>::quiet_NaN();
  if (lu.isInvertible()) {
    r.covariance = s2 * lu.inverse();
  } else {
    r.covariance.setConstant(nan);
  }
  auto se = [&](int k) { return sqrt(std::max(r.covariance(k, k), Real(0))); };
  r.phi_g = {pg, se(2)};
  r.exponent = {f.exponent, se(1)};
  r.prefactor = {f.prefactor, f.prefactor * se(0)};
  return r;
}

}  // namespace gelmech::analysis
