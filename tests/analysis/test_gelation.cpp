// analysis: the gelation volume fraction - onset of a finite modulus (bracketed by the data) and the critical power
// law E = A (phi - phi_g)^t (exact data recovered to the minimiser's tolerance; noisy data: errors checked
// statistically).
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gelmech/analysis.hpp"
#include "support.hpp"

using namespace gelmech::analysis;
using analysis_test::message_of;

TEST_CASE_TEMPLATE("analysis::gelation_onset: first phi of the final run of finite moduli", T, float, double) {
  // phi = 0.04 ... 0.12; below phi_g = 0.075 the modulus is noise around 0, one spurious value at 0.05
  const std::vector<T> phi{T(0.04), T(0.05), T(0.06), T(0.07), T(0.08), T(0.09), T(0.10), T(0.11), T(0.12)};
  const std::vector<T> E{T(1e-6), T(9e-5), T(-2e-6), T(3e-6), T(4e-4), T(2e-3), T(5e-3), T(9e-3), T(1.5e-2)};
  const std::vector<T> se{T(2e-6), T(2e-5), T(2e-6), T(2e-6), T(1e-5), T(2e-5), T(4e-5), T(8e-5), T(1e-4)};
  const auto r = gelation_onset(phi, E, se);
  REQUIRE(r.found);
  CHECK(r.first_finite == 4);
  CHECK(r.bracket.lo == T(0.07));
  CHECK(r.bracket.hi == T(0.08));
  CHECK(r.phi_g.value == doctest::Approx(0.075));
  CHECK(r.phi_g.std_error == doctest::Approx(0.005 / std::sqrt(3.0)));
  CHECK(r.finite == std::vector<bool>{false, true, false, false, true, true, true, true, true});
  // a noise floor above the 0.08 point moves the onset up
  gelation_onset_options<T> o;
  o.floor = T(5e-4);
  CHECK(gelation_onset(phi, E, se, o).first_finite == 5);
  // finite from the first point on: phi_g <= phi[0]
  const std::vector<T> big(phi.size(), T(1));
  const std::vector<T> tiny(phi.size(), T(1e-3));
  const auto b = gelation_onset(phi, big, tiny);
  CHECK(b.below_data);
  CHECK(b.bracket.lo == 0);
  // never finite
  CHECK(!gelation_onset(phi, std::vector<T>(phi.size(), T(0)), tiny).found);
  CHECK(message_of([&] { gelation_onset(phi, E, std::vector<T>(phi.size(), T(-1))); })
            .find("modulus_se[0] = -1 must be finite and >= 0") != std::string::npos);
}

TEST_CASE("analysis::fit_critical_power_law: exact data give phi_g, t and A to the minimiser's tolerance") {
  std::vector<double> phi, E;
  for (int i = 0; i < 12; ++i) {
    phi.push_back(0.08 + 0.02 * i);
    E.push_back(5 * std::pow(phi.back() - 0.075, 2.5));
  }
  const auto f = fit_critical_power_law(phi, E);
  // Brent stops at ~sqrt(eps) relative in u = ln(phi_0 - phi_g); phi_g then carries ~1e-8 x 0.005 and the
  // exponent ~1e-8 / ln-spread: 1e-7 relative is a safe bound that still catches any formula slip
  CHECK(!f.at_boundary);
  CHECK(f.phi_g.value == doctest::Approx(0.075).epsilon(1e-7));
  CHECK(f.exponent.value == doctest::Approx(2.5).epsilon(1e-6));
  CHECK(f.prefactor.value == doctest::Approx(5).epsilon(1e-6));
  CHECK(f.residual_std < 1e-7);
  CHECK(f(0.2) == doctest::Approx(5 * std::pow(0.125, 2.5)).epsilon(1e-6));
}

TEST_CASE("analysis::fit_critical_power_law: noisy data, estimates scatter by their standard errors") {
  // 3 % log-normal noise on 12 points; 200 fits. With s estimated from 9 residual dof, z is ~t_9 distributed
  // (sd sqrt(9/7) = 1.134). The Gauss-Newton errors are first order in a nonlinear model, so the bands are wider
  // than the ensemble's own scatter: |mean z| < 0.4 (4/sqrt(200) = 0.28 plus the O(se^2) bias), sd(z) within 20 %
  // of 1.134 (the sd's own scatter is ~1/sqrt(400) = 5 %)
  std::mt19937_64 rng(99);
  std::normal_distribution<double> noise(0, 0.03);
  const int reps = 200;
  double zg = 0, zg2 = 0, zt = 0, zt2 = 0;
  for (int r = 0; r < reps; ++r) {
    std::vector<double> phi, E;
    for (int i = 0; i < 12; ++i) {
      phi.push_back(0.08 + 0.02 * i);
      E.push_back(5 * std::pow(phi.back() - 0.075, 2.5) * std::exp(noise(rng)));
    }
    const auto f = fit_critical_power_law(phi, E);
    const double a = (f.phi_g.value - 0.075) / f.phi_g.std_error, b = (f.exponent.value - 2.5) / f.exponent.std_error;
    zg += a;
    zg2 += a * a;
    zt += b;
    zt2 += b * b;
  }
  const double mg = zg / reps, sg = std::sqrt(zg2 / reps - mg * mg), mt = zt / reps, st = std::sqrt(zt2 / reps - mt * mt);
  MESSAGE("z(phi_g): mean " << mg << " sd " << sg << "; z(t): mean " << mt << " sd " << st);
  CHECK(std::abs(mg) < 0.4);
  CHECK(std::abs(mt) < 0.4);
  CHECK(sg == doctest::Approx(1.134).epsilon(0.2));
  CHECK(st == doctest::Approx(1.134).epsilon(0.2));
}

TEST_CASE("analysis::fit_critical_power_law: bad input") {
  const std::vector<double> phi{0.1, 0.2, 0.3, 0.4}, E{1, 2, 3, 4};
  CHECK(message_of([&] { fit_critical_power_law(std::vector<double>{0.1, 0.2, 0.3}, std::vector<double>{1, 2, 3}); })
            .find("phi.size() = 3 must be >= 4") != std::string::npos);
  CHECK(message_of([&] { fit_critical_power_law(phi, std::vector<double>{1, 0, 3, 4}); })
            .find("modulus[1] = 0 must be finite and > 0") != std::string::npos);
  critical_fit_options<double> o;
  o.phi_g_min = 0.1;
  CHECK(message_of([&] { fit_critical_power_law(phi, E, o); }).find("phi_g_min = 0.1 must be < phi[0]") != std::string::npos);
}
