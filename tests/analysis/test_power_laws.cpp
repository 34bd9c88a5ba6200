// analysis: named power-law fits with Student-t intervals - exact laws, the t quantile against tabulated values,
// the coverage of the 95 % interval over noisy data sets, and the mean-response interval.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gelmech/analysis.hpp"
#include "support.hpp"

using namespace gelmech::analysis;
using analysis_test::message_of;

TEST_CASE_TEMPLATE("analysis::student_t_factor: tabulated quantiles", T, float, double) {
  // t_{0.975, dof} from standard tables (10 digits)
  CHECK(student_t_factor<T>(1, T(0.95)) == doctest::Approx(12.70620474).epsilon(1e-6));
  CHECK(student_t_factor<T>(10, T(0.95)) == doctest::Approx(2.228138852).epsilon(1e-6));
  CHECK(student_t_factor<T>(30, T(0.99)) == doctest::Approx(2.749995654).epsilon(1e-6));
  CHECK(message_of([] { student_t_factor<T>(0, T(0.95)); }) == "gelmech::numerics::student_t_factor: dof = 0 must be >= 1");
}

TEST_CASE_TEMPLATE("analysis::power_law: named wrappers recover exact laws", T, float, double) {
  std::vector<T> phi, a, p;
  for (int i = 0; i < 8; ++i) {
    phi.push_back(T(0.1) + T(0.03) * T(i));
    a.push_back(T(3.3) * std::pow(phi.back(), T(4) / T(3)));  // the seed's alpha = 3.3 phi^(4/3)
    p.push_back(T(7.5) * std::pow(phi.back(), T(3.95)));      // the seed's P_Y slope 3.95
  }
  const auto fa = load_bearing_law(phi, a);
  CHECK(fa.quantity == "alpha");
  // exact data: the fit is exact to rounding (theory::fit_power_law's own test bounds it by 32 ulps); 256 here
  CHECK(analysis_test::close_ulps(fa.exponent.value, 4.0L / 3, 256));
  CHECK(analysis_test::close_ulps(fa.prefactor.value, 3.3L, 256));
  CHECK(fa.exponent_ci.contains(fa.exponent.value));
  CHECK(fa.exponent_ci.width() < 1e-3);
  CHECK(fa(T(0.2)) == doctest::Approx(3.3 * std::pow(0.2, 4.0 / 3)).epsilon(1e-4));
  const auto fp = yield_stress_law(phi, p);
  CHECK(fp.quantity == "P_Y");
  CHECK(fp.exponent.value == doctest::Approx(3.95).epsilon(1e-4));
  CHECK(modulus_law(phi, p).quantity == "E");
  CHECK(correlation_length_law(phi, p).quantity == "q");
  CHECK(power_law(phi, p, "sigma").quantity == "sigma");
}

TEST_CASE("analysis::power_law: the 95 % intervals cover the truth 95 % of the time") {
  // 400 data sets y = 2 x^-1.5 e^N(0, 0.05) at 7 points: coverage within 3 binomial sd (0.011) of 0.95
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0, 0.05);
  const int reps = 400;
  int cover_b = 0, cover_a = 0, cover_mean = 0;
  for (int r = 0; r < reps; ++r) {
    std::vector<double> x, y;
    for (int i = 0; i < 7; ++i) {
      x.push_back(0.1 + 0.05 * i);
      y.push_back(2 * std::pow(x.back(), -1.5) * std::exp(noise(rng)));
    }
    const auto f = power_law(x, y);
    cover_b += f.exponent_ci.contains(-1.5) ? 1 : 0;
    cover_a += f.prefactor_ci.contains(2) ? 1 : 0;
    cover_mean += f.predict_ci(0.2).contains(2 * std::pow(0.2, -1.5)) ? 1 : 0;
  }
  MESSAGE("coverage: b " << cover_b << ", A " << cover_a << ", mean response " << cover_mean << " of " << reps);
  CHECK(double(cover_b) / reps == doctest::Approx(0.95).epsilon(0.035));
  CHECK(double(cover_a) / reps == doctest::Approx(0.95).epsilon(0.035));
  CHECK(double(cover_mean) / reps == doctest::Approx(0.95).epsilon(0.035));
}

TEST_CASE("analysis::power_law: bad input is reported under the name of the function called") {
  const std::vector<double> x{0.1, 0.2, 0.3}, y{1, -1, 2};
  CHECK(message_of([&] { power_law(x, y); }) == "gelmech::numerics::power_law: y[1] = -1 must be finite and > 0");
  CHECK(message_of([&] { power_law(x, std::vector<double>{1, 2, 3}, "q", 1.0); }) ==
        "gelmech::numerics::power_law: level = 1 must lie in (0, 1)");
  CHECK(message_of([&] { yield_stress_law(x, y); }) ==
        "gelmech::analysis::yield_stress_law: yield_stress[1] = -1 must be finite and > 0");
  CHECK(message_of([&] { load_bearing_law(std::vector<double>{0.1, 0.2}, std::vector<double>{1, 2}); }) ==
        "gelmech::analysis::load_bearing_law: phi.size() = 2 must be >= 3 (two parameters and a residual)");
  CHECK(message_of([&] { modulus_law(std::vector<double>{0.2, 0.2, 0.2}, std::vector<double>{1, 2, 3}); }) ==
        "gelmech::analysis::modulus_law: phi[0] = 0.2 and all other values are equal: no exponent to fit");
  CHECK(message_of([&] { fractal_dimension(x, std::vector<double>{1, 2}); }) ==
        "gelmech::analysis::fractal_dimension: q.size() = 2 must equal phi.size() = 3");
}
