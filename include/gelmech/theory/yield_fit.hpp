// Fit of the yield-stress law (Eq. 21) to measured (phi, P_Y): Levenberg-Marquardt least squares on
// r_i = (ln P_Y,model(phi_i) - ln P_Y,i) / sigma_i, with the parameter covariance from the Jacobian at the optimum,
// (J^T J)^-1 (times SSR/dof when no sigma is given). Any subset of {alpha_0, a, d_1, d_f} may be free; the
// amplitudes z, c_*, F0 are not offered because each is degenerate with alpha_0.
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/theory/yield_stress.hpp"

namespace gelmech::theory {

/// Free parameters of fit_yield_stress (bit flags).
enum yield_fit_parameter : unsigned {
  fit_alpha_prefactor = 1u,  ///< alpha_0 (fitted as ln alpha_0, reported linear)
  fit_alpha_exponent = 2u,   ///< a in alpha = alpha_0 phi^a
  fit_d_1 = 4u,              ///< chain dimension d_1
  fit_d_f = 8u,              ///< fractal dimension d_f
};

template <class Real>
struct yield_fit_options {
  std::vector<Real> sigma_log;  ///< standard deviations of ln P_Y,i; empty: unknown, estimated from the residuals
  int max_iterations = 200;
  Real step_tolerance = std::sqrt(std::numeric_limits<Real>::epsilon());  ///< stop when |step_j| <= tol (|p_j| + tol)
};

template <class Real>
struct yield_fit_result {
  using vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
  using matrix = Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>;
  yield_params<Real> params;       ///< the start with the free parameters set to their best fit
  std::vector<std::string> names;  ///< free parameters, in the order of values, std_errors and covariance
  vector values;                   ///< best-fit values (alpha_prefactor linear, not its log)
  vector std_errors;               ///< sqrt(diag(covariance))
  matrix covariance;               ///< covariance of values (delta method for alpha_0 = exp(ln alpha_0))
  Real ssr;                        ///< sum of squared (weighted) log residuals at the optimum
  Real residual_std;               ///< sqrt(ssr / dof)
  std::size_t dof;                 ///< n - number of free parameters
  int iterations;                  ///< Levenberg-Marquardt iterations
  bool converged;                  ///< the step tolerance was met before max_iterations
};

namespace detail {

inline const char* yield_fit_name(unsigned flag) {
  switch (flag) {
    case fit_alpha_prefactor: return "alpha_prefactor";
    case fit_alpha_exponent: return "alpha_exponent";
    case fit_d_1: return "d_1";
    default: return "d_f";
  }
}

template <class Real>
Real get_param(const yield_params<Real>& y, unsigned flag) {
  using std::log;
  switch (flag) {
    case fit_alpha_prefactor: return log(y.alpha_prefactor);
    case fit_alpha_exponent: return y.alpha_exponent;
    case fit_d_1: return y.chain.d_1;
    default: return y.chain.d_f;
  }
}

template <class Real>
void set_param(yield_params<Real>& y, unsigned flag, Real v) {
  using std::exp;
  switch (flag) {
    case fit_alpha_prefactor: y.alpha_prefactor = exp(v); break;
    case fit_alpha_exponent: y.alpha_exponent = v; break;
    case fit_d_1: y.chain.d_1 = v; break;
    default: y.chain.d_f = v; break;
  }
}

}  // namespace detail

/// Least-squares fit in log space of Eq. (21) to (phi_i, P_Y,i); `free_parameters` is an OR of yield_fit_parameter.
/// Throws gelmech::invalid_argument for bad data and gelmech::runtime_error when the free parameters are not
/// identifiable from the data (rank-deficient Jacobian).
template <class Real>
yield_fit_result<Real> fit_yield_stress(const std::vector<Real>& phi, const std::vector<Real>& P_Y,
                                        const yield_params<Real>& start,
                                        unsigned free_parameters = fit_alpha_prefactor | fit_d_1,
                                        const yield_fit_options<Real>& options = {}) {
  constexpr const char* where = "gelmech::theory::fit_yield_stress";
  using vector = typename yield_fit_result<Real>::vector;
  using matrix = typename yield_fit_result<Real>::matrix;
  using std::abs;
  using std::cbrt;
  using std::exp;
  using std::log;
  using std::max;
  using std::sqrt;
  validate(where, start);
  std::vector<unsigned> flags;
  for (unsigned f : {unsigned(fit_alpha_prefactor), unsigned(fit_alpha_exponent), unsigned(fit_d_1), unsigned(fit_d_f)})
    if (free_parameters & f) flags.push_back(f);
  if (flags.empty() || (free_parameters & ~15u) != 0u)
    throw_invalid_argument(where, "free_parameters", free_parameters, "must be a non-empty OR of yield_fit_parameter");
  const std::size_t n = phi.size(), k = flags.size();
  if (P_Y.size() != n) {
    const std::string req = "must equal phi.size() = " + std::to_string(n);
    throw_invalid_argument(where, "P_Y.size()", P_Y.size(), req.c_str());
  }
  if (n <= k) {
    const std::string req = "must exceed the number of free parameters, " + std::to_string(k);
    throw_invalid_argument(where, "phi.size()", n, req.c_str());
  }
  const bool weighted = !options.sigma_log.empty();
  if (weighted && options.sigma_log.size() != n) {
    const std::string req = "must be 0 or phi.size() = " + std::to_string(n);
    throw_invalid_argument(where, "sigma_log.size()", options.sigma_log.size(), req.c_str());
  }
  vector log_data(n), weight(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!(phi[i] > Real(0) && phi[i] < Real(1))) {
      const std::string name = "phi[" + std::to_string(i) + "]";
      throw_invalid_argument(where, name.c_str(), phi[i], "must lie in (0, 1)");
    }
    detail::require_positive_at(where, "P_Y", i, P_Y[i]);
    if (weighted) detail::require_positive_at(where, "sigma_log", i, options.sigma_log[i]);
    log_data[i] = log(P_Y[i]);
    weight[i] = weighted ? Real(1) / options.sigma_log[i] : Real(1);
  }

  // Residuals at parameter vector p; false if p is outside the model's domain (d_f >= d, ...).
  auto residuals = [&](const vector& p, vector& r) -> bool {
    yield_params<Real> y = start;
    for (std::size_t j = 0; j < k; ++j) detail::set_param(y, flags[j], p[j]);
    r.resize(n);
    try {
      for (std::size_t i = 0; i < n; ++i) {
        const Real model = yield_stress(y, phi[i]);
        if (!(model > Real(0)) || !std::isfinite(model)) return false;
        r[i] = (log(model) - log_data[i]) * weight[i];
      }
    } catch (const gelmech::invalid_argument&) {
      return false;
    }
    return true;
  };
  // Central differences, step eps^(1/3) (|p_j| + 1): Jacobian error ~ eps^(2/3), ample for the covariance.
  auto jacobian = [&](const vector& p, matrix& J) -> bool {
    J.resize(n, k);
    vector rp, rm;
    for (std::size_t j = 0; j < k; ++j) {
      const Real h = cbrt(std::numeric_limits<Real>::epsilon()) * (abs(p[j]) + Real(1));
      vector pp = p, pm = p;
      pp[j] += h;
      pm[j] -= h;
      if (!residuals(pp, rp) || !residuals(pm, rm)) return false;
      J.col(j) = (rp - rm) / (pp[j] - pm[j]);
    }
    return true;
  };

  vector p(k);
  for (std::size_t j = 0; j < k; ++j) p[j] = detail::get_param(start, flags[j]);
  vector r;
  if (!residuals(p, r)) throw_invalid_argument(where, "start", Real(0), "gives a non-positive or undefined P_Y");
  Real ssr = r.squaredNorm();
  Real lambda = Real(1e-3);
  matrix J;
  yield_fit_result<Real> out{};
  out.converged = false;
  int it = 0;
  while (it < options.max_iterations) {
    ++it;
    if (!jacobian(p, J)) break;
    const matrix A = J.transpose() * J;
    const vector g = J.transpose() * r;
    bool accepted = false, small = false;
    for (int tries = 0; tries < 40 && !accepted; ++tries) {
      matrix M = A;
      for (std::size_t j = 0; j < k; ++j) M(j, j) += lambda * max(A(j, j), std::numeric_limits<Real>::min());
      const vector step = M.ldlt().solve(-g);
      const vector trial = p + step;
      vector rt;
      if (step.allFinite() && residuals(trial, rt) && rt.squaredNorm() <= ssr) {
        small = true;
        for (std::size_t j = 0; j < k; ++j)
          small = small && abs(step[j]) <= options.step_tolerance * (abs(p[j]) + options.step_tolerance);
        p = trial;
        r = rt;
        ssr = rt.squaredNorm();
        lambda = max(lambda / Real(10), Real(1e-12));
        accepted = true;
      } else {
        lambda *= Real(10);
      }
    }
    // No downhill step even with a huge damping: p is a minimum to working precision.
    if (!accepted || small) {
      out.converged = true;
      break;
    }
  }
  out.iterations = it;
  if (!jacobian(p, J)) throw gelmech::runtime_error(std::string(where) + ": the optimum lies on the model's domain boundary");
  // Rank with a threshold above the Jacobian's finite-difference noise (eps^(2/3)): sqrt(eps) relative pivots.
  Eigen::ColPivHouseholderQR<matrix> qr(J);
  qr.setThreshold(sqrt(std::numeric_limits<Real>::epsilon()));
  if (qr.rank() < static_cast<Eigen::Index>(k)) {
    throw gelmech::runtime_error(std::string(where) + ": the free parameters are not identifiable from the data (Jacobian rank " +
                                 std::to_string(qr.rank()) + " < " + std::to_string(k) + ")");
  }
  out.dof = n - k;
  out.ssr = ssr;
  out.residual_std = sqrt(ssr / Real(out.dof));
  const matrix JtJ = J.transpose() * J;
  matrix cov = JtJ.inverse();
  if (!weighted) cov *= ssr / Real(out.dof);
  // alpha_0 = exp(ln alpha_0): rows/columns scale by alpha_0 (delta method).
  vector scale = vector::Ones(k);
  out.values.resize(k);
  out.params = start;
  for (std::size_t j = 0; j < k; ++j) {
    detail::set_param(out.params, flags[j], p[j]);
    out.names.push_back(detail::yield_fit_name(flags[j]));
    out.values[j] = (flags[j] == fit_alpha_prefactor) ? exp(p[j]) : p[j];
    if (flags[j] == fit_alpha_prefactor) scale[j] = out.values[j];
  }
  out.covariance = scale.asDiagonal() * cov * scale.asDiagonal();
  out.std_errors = out.covariance.diagonal().cwiseSqrt();
  return out;
}

}  // namespace gelmech::theory
