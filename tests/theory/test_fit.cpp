// theory: the power-law fit helper and the least-squares fit of Eq. (21). References: mpmath OLS with textbook
// standard errors (reference.txt), an Eigen QR regression in long double, and the fact that with alpha_0 and a free
// the model is linear in (ln alpha_0, a), so Levenberg-Marquardt must land on the closed-form OLS answer.
#include <doctest/doctest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

#include "gelmech/theory/power_law_fit.hpp"
#include "gelmech/theory/yield_fit.hpp"
#include "support.hpp"

using namespace gelmech::theory;
using theory_test::message_of;
using theory_test::parse;
using theory_test::parse_ref;
using theory_test::ulps;

// Bound: the fit is a handful of sums over n <= 6 points; its condition number (spread of ln x against their mean)
// is < 10 for these data, so 200 ulps of the fitted quantities (and of standard errors, which square residuals
// that are themselves ~1e-2 of the data) is comfortable yet catches any formula error (those are O(1) relative).
TEST_CASE_TEMPLATE("theory::fit_power_law: against mpmath OLS with standard errors", T, float, double, long double) {
  for (const auto& r : theory_test::reference_rows<T>("plfit")) {
    const std::size_t n = std::stoul(r.f[0]);
    std::vector<T> x, y;
    for (std::size_t i = 0; i < n; ++i) x.push_back(parse<T>(r.f[1 + i]));
    for (std::size_t i = 0; i < n; ++i) y.push_back(parse<T>(r.f[1 + n + i]));
    const power_law_fit<T> f = fit_power_law(x, y);
    const std::size_t o = 1 + 2 * n;
    // residual-based quantities lose digits to the residuals' cancellation (ly - fit): relative to the data's
    // log scale (~10) over the residual (~0.03), ~300x; so they get 300 x 200 ulps.
    CHECK(ulps(f.prefactor, parse_ref(r.f[o])) <= 200 * (1 + std::fabs(std::log((long double)f.prefactor))));
    CHECK(ulps(f.exponent, parse_ref(r.f[o + 1])) <= 200);
    CHECK(ulps(f.se_log_prefactor, parse_ref(r.f[o + 2])) <= 6e4);
    CHECK(ulps(f.se_exponent, parse_ref(r.f[o + 3])) <= 6e4);
    CHECK(ulps(f.cov_log_prefactor_exponent, parse_ref(r.f[o + 4])) <= 6e4);
    CHECK(ulps(f.r_squared, parse_ref(r.f[o + 5])) <= 6e4);
    CHECK(ulps(f.residual_std, parse_ref(r.f[o + 6])) <= 6e4);
  }
}

TEST_CASE_TEMPLATE("theory::fit_power_law: exact power laws are recovered, covariance equals s^2 (X^T X)^-1", T, float,
                   double, long double) {
  const T eps = std::numeric_limits<T>::epsilon();
  std::vector<T> x, y, yn;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0, 0.05);
  for (int i = 0; i < 12; ++i) {
    x.push_back(T(0.08 + 0.03 * i));
    y.push_back(T(7.5) * std::pow(x.back(), T(3.95)));
    yn.push_back(T(y.back() * std::exp(noise(rng))));
  }
  const power_law_fit<T> f = fit_power_law(x, y);
  // the data carry one rounding each (ln y: ~|ln y| ulps absolute); the slope over a ln x spread of ~1.5 and the
  // intercept at mean ln x ~ -1.4 inherit ~10 ulps of it: 32 ulps for both (observed <= 3)
  CHECK(std::abs(f.exponent - T(3.95)) <= T(32) * eps * T(3.95));
  CHECK(std::abs(f.prefactor / T(7.5) - T(1)) <= T(32) * eps);
  CHECK(f.r_squared == doctest::Approx(1.0).epsilon(1e-6));
  // A x^b at x = 0.2: prefactor error plus |ln 0.2| b times the exponent's, plus pow: 32 + 1.6 x 4 x 32 + 2 < 250
  CHECK(ulps(f(T(0.2)), 7.5L * std::pow((long double)T(0.2), (long double)T(3.95))) <= 250);
  // noisy data: compare with an Eigen QR least squares in long double, covariance s^2 (X^T X)^-1
  const power_law_fit<T> g = fit_power_law(x, yn);
  Eigen::Matrix<long double, Eigen::Dynamic, 2> X(12, 2);
  Eigen::Matrix<long double, Eigen::Dynamic, 1> ly(12);
  for (int i = 0; i < 12; ++i) {
    X(i, 0) = 1;
    X(i, 1) = std::log((long double)x[i]);
    ly(i) = std::log((long double)yn[i]);
  }
  const Eigen::Matrix<long double, 2, 1> beta = X.colPivHouseholderQr().solve(ly);
  const long double s2 = (ly - X * beta).squaredNorm() / 10;
  const Eigen::Matrix<long double, 2, 2> cov = s2 * (X.transpose() * X).inverse();
  const long double tol = std::is_same_v<T, float> ? 1e-4L : 1e-12L;  // float: sums of 12 logs at 6e-8 each
  CHECK(std::fabs(g.log_prefactor - beta(0)) <= tol * 10);
  CHECK(std::fabs(g.exponent - beta(1)) <= tol * 10);
  CHECK(std::fabs(g.se_log_prefactor / std::sqrt(cov(0, 0)) - 1) <= tol * 100);
  CHECK(std::fabs(g.se_exponent / std::sqrt(cov(1, 1)) - 1) <= tol * 100);
  CHECK(std::fabs(g.cov_log_prefactor_exponent / cov(0, 1) - 1) <= tol * 100);
  CHECK(std::abs(g.exponent - T(3.95)) <= T(4) * g.se_exponent);  // the truth within 4 standard errors
}

TEST_CASE("theory::fit_power_law: invalid data names function, parameter and value") {
  CHECK(message_of([] { fit_power_law(std::vector<double>{1, 2}, std::vector<double>{1, 2}); }) ==
        "gelmech::numerics::fit_power_law: x.size() = 2 must be >= 3 (two parameters and a residual)");
  CHECK(message_of([] { fit_power_law(std::vector<double>{1, 2, 3}, std::vector<double>{1, -2, 3}); }) ==
        "gelmech::numerics::fit_power_law: y[1] = -2 must be finite and > 0");
  CHECK(message_of([] { fit_power_law(std::vector<double>{2, 2, 2}, std::vector<double>{1, 2, 3}); }) ==
        "gelmech::numerics::fit_power_law: x[0] = 2 and all other x are equal: no exponent to fit");
  CHECK(message_of([] { fit_power_law(std::vector<double>{1, 2, 3}, std::vector<double>{1, 2}); }) ==
        "gelmech::numerics::fit_power_law: y.size() = 2 must equal x.size() = 3");
}

namespace {
template <class T>
void synthetic(const yield_params<T>& truth, std::vector<T>& phi, std::vector<T>& P, double noise_level, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0, noise_level);
  phi.clear();
  P.clear();
  for (int i = 0; i < 10; ++i) {
    phi.push_back(T(0.1 + 0.025 * i));
    P.push_back(T(yield_stress(truth, phi.back()) * std::exp(noise(rng))));
  }
}
}  // namespace

TEST_CASE_TEMPLATE("theory::fit_yield_stress: recovers the parameters of noise-free data", T, float, double, long double) {
  yield_params<T> truth;
  truth.alpha_prefactor = T(2.1);
  truth.chain.d_1 = T(1.45);
  truth.chain.d_f = T(2.2);
  std::vector<T> phi, P;
  synthetic(truth, phi, P, 0.0, 1);
  yield_params<T> start;  // defaults: alpha_0 = 3.3, d_1 = 1.6, d_f = 2.3
  const yield_fit_result<T> r = fit_yield_stress(phi, P, start, fit_alpha_prefactor | fit_d_1 | fit_d_f);
  REQUIRE(r.converged);
  REQUIRE(r.names == std::vector<std::string>{"alpha_prefactor", "d_1", "d_f"});
  // zero residuals: the optimum is the truth up to the data's rounding (P_Y rounded to T) amplified by the
  // conditioning of the three-parameter problem (~1e4 here: d_1 and d_f both mostly move the slope)
  const T tol = T(1e5) * std::numeric_limits<T>::epsilon();
  CHECK(std::abs(r.values[0] / T(2.1) - T(1)) <= tol);
  CHECK(std::abs(r.values[1] - T(1.45)) <= tol);
  CHECK(std::abs(r.values[2] - T(2.2)) <= tol);
  CHECK(r.params.chain.d_f == r.values[2]);
}

// With alpha_0 and a free and everything else fixed, ln P_Y = ln alpha_0 + a ln phi + g(phi): linear least squares.
// LM with a numerical Jacobian must reproduce the OLS estimate (fit_power_law of P_Y / phi^a0-free part) and its
// covariance s^2 (X^T X)^-1 - an independent closed-form route to the same numbers.
TEST_CASE_TEMPLATE("theory::fit_yield_stress: linear case equals the closed-form OLS and its covariance", T, float, double,
                   long double) {
  yield_params<T> truth;
  std::vector<T> phi, P;
  synthetic(truth, phi, P, 0.08, 7);
  const yield_fit_result<T> r = fit_yield_stress(phi, P, yield_params<T>{}, fit_alpha_prefactor | fit_alpha_exponent);
  REQUIRE(r.converged);
  // g(phi) = ln P_Y(phi; alpha_0 = 1, a = 0): divide it out and fit a power law
  yield_params<T> unit;
  unit.alpha_prefactor = T(1);
  unit.alpha_exponent = T(0);
  std::vector<T> reduced;
  for (std::size_t i = 0; i < phi.size(); ++i) reduced.push_back(P[i] / yield_stress(unit, phi[i]));
  const power_law_fit<T> ols = fit_power_law(phi, reduced);
  // Jacobian by central differences: error ~ eps^(2/3) relative (4e-11 in double): that sets the tolerances
  const T tol = T(100) * std::cbrt(std::numeric_limits<T>::epsilon()) * std::cbrt(std::numeric_limits<T>::epsilon());
  CHECK(std::abs(r.values[0] / ols.prefactor - T(1)) <= tol);
  CHECK(std::abs(r.values[1] - ols.exponent) <= tol);
  CHECK(std::abs(r.std_errors[1] / ols.se_exponent - T(1)) <= tol);
  // delta method: se(alpha_0) = alpha_0 se(ln alpha_0)
  CHECK(std::abs(r.std_errors[0] / (ols.prefactor * ols.se_log_prefactor) - T(1)) <= tol);
  CHECK(std::abs(r.covariance(0, 1) / (ols.prefactor * ols.cov_log_prefactor_exponent) - T(1)) <= tol);
  CHECK(std::abs(r.residual_std / ols.residual_std - T(1)) <= tol);
  CHECK(r.dof == phi.size() - 2);
  // the truth (3.3, 4/3) lies within 4 standard errors
  CHECK(std::abs(r.values[1] - T(4) / T(3)) <= T(4) * r.std_errors[1]);
}

TEST_CASE_TEMPLATE("theory::fit_yield_stress: known sigma gives the unscaled covariance (J^T J)^-1", T, float, double,
                   long double) {
  yield_params<T> truth;
  std::vector<T> phi, P;
  synthetic(truth, phi, P, 0.05, 11);
  yield_fit_options<T> o;
  o.sigma_log.assign(phi.size(), T(0.05));
  const yield_fit_result<T> w = fit_yield_stress(phi, P, yield_params<T>{}, fit_alpha_prefactor | fit_d_1, o);
  const yield_fit_result<T> u = fit_yield_stress(phi, P, yield_params<T>{}, fit_alpha_prefactor | fit_d_1);
  // equal weights: same optimum (to the step tolerance sqrt(eps)); covariances differ by the factor
  // s^2 / sigma^2 = (ssr_u/dof) / 0.05^2 (to the Jacobian's eps^(2/3)); ssr by 1/sigma^2 (to a few eps, as the
  // optimum's difference enters only to second order)
  const T eps = std::numeric_limits<T>::epsilon();
  CHECK(std::abs(w.values[1] - u.values[1]) <= T(10) * std::sqrt(eps));
  const T factor = (u.ssr / T(u.dof)) / (T(0.05) * T(0.05));
  CHECK(std::abs(u.covariance(1, 1) / (w.covariance(1, 1) * factor) - T(1)) <= T(100) * std::cbrt(eps) * std::cbrt(eps));
  CHECK(std::abs(w.ssr - u.ssr / (T(0.05) * T(0.05))) <= T(100) * eps * w.ssr);
}

TEST_CASE("theory::fit_yield_stress: degenerate parameters and bad data are reported") {
  yield_params<double> y;
  std::vector<double> phi, P;
  synthetic(y, phi, P, 0.02, 5);
  // at particle level d_1 and the alpha exponent both only set the power of phi: not separately identifiable
  CHECK_THROWS_WITH_AS(fit_yield_stress(phi, P, y, fit_alpha_exponent | fit_d_1),
                       doctest::Contains("not identifiable"), gelmech::runtime_error);
  std::vector<double> bad = P;
  bad[3] = -1;
  CHECK(message_of([&] { fit_yield_stress(phi, bad, y); }) == "gelmech::theory::fit_yield_stress: P_Y[3] = -1 must be finite and > 0");
  std::vector<double> badphi = phi;
  badphi[0] = 1.2;
  CHECK(message_of([&] { fit_yield_stress(badphi, P, y); }) == "gelmech::theory::fit_yield_stress: phi[0] = 1.2 must lie in (0, 1)");
  CHECK(message_of([&] { fit_yield_stress(phi, P, y, 0u); }) ==
        "gelmech::theory::fit_yield_stress: free_parameters = 0 must be a non-empty OR of yield_fit_parameter");
  CHECK(message_of([&] { fit_yield_stress(std::vector<double>{0.1, 0.2}, std::vector<double>{1e-4, 2e-3}, y); }) ==
        "gelmech::theory::fit_yield_stress: phi.size() = 2 must exceed the number of free parameters, 2");
}
