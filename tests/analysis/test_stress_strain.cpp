// analysis: stress-strain measurements - the straight-line fit, the elastic modulus and its linear region, the
// 0.1 % offset yield, the decompression yield - on curves with known answers: a bilinear curve (closed forms), a
// Ramberg-Osgood curve (the offset intersection from a Boost.Math root of the analytic curve), noisy lines
// (the slope's standard error checked statistically), and bad input.
#include <doctest/doctest.h>

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <limits>
#include <random>
#include <vector>

#include "gelmech/analysis.hpp"
#include "support.hpp"

using namespace gelmech::analysis;
using analysis_test::close_ulps;
using analysis_test::message_of;

TEST_CASE_TEMPLATE("analysis::fit_line: hand-computed slope, intercept, standard errors and R^2", T, float, double) {
  const std::vector<T> x{0, 1, 2, 3}, y{1, 3, 2, 5};
  // xbar = 1.5, Sxx = 5, Sxy = 5.5, SSR = 2.7, s^2 = 1.35, Syy = 8.75 (by hand)
  const auto f = fit_line(x, y);
  // a handful of sums of small integers: a few roundings each, 16 ulps is ample
  CHECK(close_ulps(f.slope, 1.1L, 16));
  CHECK(close_ulps(f.intercept, 1.1L, 16));
  CHECK(close_ulps(f.se_slope, std::sqrt(0.27L), 16));
  CHECK(close_ulps(f.se_intercept, std::sqrt(1.35L * 0.7L), 16));
  CHECK(close_ulps(f.cov_slope_intercept, -1.5L * 1.35L / 5, 16));
  CHECK(close_ulps(f.r_squared, 1 - 2.7L / 8.75L, 16));
  CHECK(close_ulps(f.max_abs_residual, 1.3L, 16));
  CHECK(f.dof == 2);
  // through the origin: slope = sum xy / sum x^2 = 22/14, SSR = sum y^2 - 22^2/14, R^2 uncentred
  const auto g = fit_line(x, y, true);
  const long double ssr = 39 - 484.0L / 14;
  CHECK(close_ulps(g.slope, 22.0L / 14, 16));
  CHECK(g.intercept == 0);
  CHECK(close_ulps(g.se_slope, std::sqrt(ssr / 3 / 14), 64));  // SSR loses ~3 digits to 39 - 34.6
  CHECK(close_ulps(g.r_squared, 1 - ssr / 39, 64));
  CHECK(g.dof == 3);
}

namespace {

template <class T>
struct curve {
  std::vector<T> strain, stress;
};

/// sigma = E eps up to eps_k, then E eps_k + E2 (eps - eps_k); points every h, the kink is point k.
template <class T>
curve<T> bilinear(T E, T E2, int k, int n, T h) {
  curve<T> c;
  const T ek = T(k) * h;
  for (int i = 0; i < n; ++i) {
    const T e = T(i) * h;
    c.strain.push_back(e);
    c.stress.push_back(i <= k ? E * e : E * ek + E2 * (e - ek));
  }
  return c;
}

}  // namespace

TEST_CASE_TEMPLATE("analysis::elastic_modulus and offset_yield: bilinear curve, closed forms", T, float, double) {
  const T E = T(2.5), E2 = T(0.5), h = T(0.001);
  const auto c = bilinear(E, E2, 20, 41, h);
  for (const bool origin : {false, true}) {
    modulus_options<T> opt;
    opt.through_origin = origin;
    const auto m = elastic_modulus(c.strain, c.stress, opt);
    // one point past the kink leaves a residual ~(E - E2) h (1 - 4/21) = 1.6e-3, far above rel_tol x span = 2.6e-4:
    // the linear region is exactly the 21 points up to the kink
    CHECK(m.criterion_met);
    CHECK(m.n_points == 21);
    CHECK(m.strain_end == doctest::Approx(0.02));
    // the points carry one rounding each; the centred sums over 21 points add a few more: 64 ulps
    CHECK(close_ulps(m.modulus.value, 2.5L, 64));
    CHECK(std::abs(m.intercept.value) <= 64 * std::numeric_limits<T>::epsilon() * T(0.05));
    CHECK(m.modulus.std_error <= 64 * std::numeric_limits<T>::epsilon() * E);
    CHECK(m.fit.r_squared == doctest::Approx(1.0).epsilon(1e-5));
    // offset line E (eps - 0.001) meets the second branch at eps_k + E eps_off / (E - E2) = 0.02125, inside the
    // segment [0.021, 0.022] where the data are exact
    for (const T off : {T(0.001), T(0.002)}) {
      const auto y = offset_yield(c.strain, c.stress, m, off);
      const long double ey = 0.02L + 2.5L * (long double)off / 2.0L;
      REQUIRE(y.yielded());
      CHECK(close_ulps(y.strain.value, ey, 256));
      CHECK(close_ulps(y.stress.value, 0.05L + 0.5L * (ey - 0.02L), 256));
      CHECK(y.segment == static_cast<std::size_t>(std::floor(ey / 0.001L)));
      CHECK(y.strain.std_error <= 1e-3 * ey);  // (E, b) exact up to rounding: tiny propagated error
    }
  }
}

namespace {

// Ramberg-Osgood: eps(sigma) = sigma/E + K (sigma/E)^n. Plastic strain K (sigma/E)^n = 0.001 at sigma/E = 0.02.
struct ramberg_osgood {
  long double E = 1, K = 312500, n = 5;
  long double eps(long double s) const { return s / E + K * std::pow(s / E, n); }
  long double d1(long double s) const { return 1 / E + K * n * std::pow(s / E, n - 1) / E; }
  long double d2(long double s) const { return K * n * (n - 1) * std::pow(s / E, n - 2) / (E * E); }
};

}  // namespace

TEST_CASE_TEMPLATE("analysis::offset_yield: Ramberg-Osgood curve, against the root of the analytic curve", T, float,
                   double) {
  const ramberg_osgood ro;
  curve<T> c;
  const long double ds = 0.0005L;
  for (int i = 0; i <= 60; ++i) {
    c.stress.push_back(T(i * ds));
    c.strain.push_back(T(ro.eps(i * ds)));
  }
  const auto m = elastic_modulus(c.strain, c.stress);
  REQUIRE(m.criterion_met);
  // the curve bends from the start: the fitted modulus lies below E by about the tolerated deviation (<= 1 %)
  CHECK(m.modulus.value < T(1));
  CHECK(m.modulus.value > T(0.99));
  const auto y = offset_yield(c.strain, c.stress, m);
  REQUIRE(y.yielded());

  // reference: the analytic curve meets the same line sigma = E_f (eps - 0.001) + b_f where
  // h(s) = eps(s) - (s - b_f)/E_f - 0.001 = 0; h < 0 at s = 0.01 (elastic part), > 0 at s = 0.03
  const long double Ef = m.modulus.value, bf = m.intercept.value;
  auto h = [&](long double s) { return ro.eps(s) - (s - bf) / Ef - 0.001L; };
  REQUIRE(h(0.01L) < 0);
  REQUIRE(h(0.03L) > 0);
  std::uintmax_t it = 100;
  const auto br = boost::math::tools::toms748_solve(h, 0.01L, 0.03L, boost::math::tools::eps_tolerance<long double>(60), it);
  const long double s_ref = (br.first + br.second) / 2, e_ref = ro.eps(s_ref);

  // the data are the chords of the curve: on the crossing segment they differ from it by at most
  // d = de^2/8 max|sigma''| with sigma'' = -eps''/eps'^3, which moves the crossing by <= d / (E_f - m), m the chord slope
  const std::size_t k = y.segment;
  const long double s0 = c.stress[k], s1 = c.stress[k + 1];
  const long double de = ro.eps(s1) - ro.eps(s0);
  const long double d = de * de / 8 * ro.d2(s1) / std::pow(ro.d1(s0), 3.0L);
  const long double slope = (s1 - s0) / de;
  const long double bound = d / (Ef - slope);
  MESSAGE("eps_y = " << y.strain.value << ", analytic " << (double)e_ref << ", chord bound " << (double)bound);
  const long double round = 256 * std::numeric_limits<T>::epsilon() * e_ref;
  CHECK(std::fabs(y.strain.value - e_ref) <= 1.5L * bound + round);
  CHECK(std::fabs(y.stress.value - s_ref) <= 1.5L * bound * slope + round);
  // and with the true E and no intercept the closed form is sigma_y = 0.02, eps_y = 0.021: the fitted line's
  // slope is < 1 % low, which moves the yield strain by < 5 % (d eps_y/dE = (eps_off - eps_y)/(E - m) ~ 0.1)
  CHECK(y.strain.value == doctest::Approx(0.021).epsilon(0.05));
}

TEST_CASE("analysis::elastic_modulus: noisy lines, the slope scatters by its standard error") {
  // 400 noisy lines sigma = 3 eps + N(0, 1e-4), 60 points to eps = 0.0295. With the noise declared, every point of
  // each line is linear (max residual <= 4 sigma); z = (E - 3)/se is then t-distributed with 58 dof (sd 1.018)
  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> noise(0, 1e-4);
  const int reps = 400;
  double sum = 0, sum2 = 0;
  int within1 = 0, all_points = 0;
  for (int r = 0; r < reps; ++r) {
    std::vector<double> e, s;
    for (int i = 0; i < 60; ++i) {
      e.push_back(0.0005 * i);
      s.push_back(3 * e.back() + noise(rng));
    }
    modulus_options<double> opt;
    opt.noise = 1e-4;
    const auto m = elastic_modulus(e, s, opt);
    const double z = (m.modulus.value - 3) / m.modulus.std_error;
    sum += z;
    sum2 += z * z;
    within1 += std::abs(z) < 1 ? 1 : 0;
    all_points += m.n_points == 60 ? 1 : 0;
  }
  const double mean = sum / reps, sd = std::sqrt(sum2 / reps - mean * mean);
  MESSAGE("z: mean " << mean << ", sd " << sd << ", |z| < 1: " << within1 << "/" << reps);
  // 4-sigma bands of the ensemble statistics: mean +- 4/sqrt(400); sd's own sd ~ 1/sqrt(800) = 0.035;
  // P(|t_58| < 1) = 0.679 with binomial sd 0.023
  CHECK(std::abs(mean) < 0.2);
  CHECK(sd == doctest::Approx(1.018).epsilon(0.14));
  CHECK(double(within1) / reps == doctest::Approx(0.679).epsilon(0.14));
  CHECK(all_points >= reps - 10);  // P(some of 60 residuals > 4 sigma) ~ 0.4 %
}

TEST_CASE("analysis::elastic_modulus: a noisy line that yields, the region stops near the kink") {
  // sigma = 2 eps up to 0.015, then flat, noise 2e-5 (0.07 % of the yield stress): with the noise declared the
  // region may run a point or two past the kink (residuals there stay below 4 sigma) but the slope is unbiased
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0, 2e-5);
  int ok = 0;
  for (int r = 0; r < 50; ++r) {
    std::vector<double> e, s;
    for (int i = 0; i <= 40; ++i) {
      e.push_back(0.0005 * i);
      s.push_back(2 * std::min(e.back(), 0.015) + noise(rng));
    }
    modulus_options<double> opt;
    opt.noise = 2e-5;
    const auto m = elastic_modulus(e, s, opt);
    CHECK(m.n_points >= 29);
    CHECK(m.n_points <= 33);  // the kink is point 30 (0-based), i.e. 31 points
    ok += std::abs(m.modulus.value - 2) < 4 * m.modulus.std_error + 0.01 ? 1 : 0;
  }
  CHECK(ok >= 48);
}

TEST_CASE_TEMPLATE("analysis::offset_yield: no yield within the data, and data below the offset line", T, float, double) {
  std::vector<T> e, s, stiff;
  for (int i = 0; i <= 20; ++i) {
    e.push_back(T(0.001) * T(i));
    s.push_back(T(5) * e.back());
    stiff.push_back(T(5) * e.back() + T(100) * e.back() * e.back());  // stiffening: stays above the line
  }
  const auto m = elastic_modulus(e, s);
  const auto y = offset_yield(e, s, m);
  CHECK(y.status == offset_yield_status::not_reached);
  CHECK(!y.yielded());
  CHECK(std::isnan(y.strain.value));
  CHECK(offset_yield(e, stiff, m).status == offset_yield_status::not_reached);
  // every point below the offset line (a curve already far in its plastic range)
  std::vector<T> low(s.size(), T(-1));
  CHECK(offset_yield(e, low, m).status == offset_yield_status::below_line);
}

TEST_CASE("analysis::elastic_modulus: bad input throws gelmech::invalid_argument naming the parameter") {
  const std::vector<double> e{0, 0.001, 0.002, 0.003, 0.004}, s{0, 1, 2, 3, 4};
  CHECK(message_of([&] { elastic_modulus(std::vector<double>{0, 0.002, 0.001, 0.003, 0.004}, s); }) ==
        "gelmech::analysis::elastic_modulus: strain[2] = 0.001 must be > strain[1] = 0.002 (strain must increase "
        "strictly)");
  CHECK(message_of([&] { elastic_modulus(e, std::vector<double>{0, std::nan(""), 2, 3, 4}); }) ==
        "gelmech::analysis::elastic_modulus: stress[1] = nan must be finite");
  CHECK(message_of([&] { elastic_modulus(e, std::vector<double>{0, 1, 2, 3}); }) ==
        "gelmech::analysis::elastic_modulus: stress.size() = 4 must equal strain.size() = 5");
  CHECK(message_of([&] { elastic_modulus(std::vector<double>{0, 1, 2}, std::vector<double>{0, 1, 2}); })
            .find("strain.size() = 3 must be >= 4") != std::string::npos);
  modulus_options<double> bad;
  bad.rel_tol = -1;
  CHECK(message_of([&] { elastic_modulus(e, s, bad); }).find("rel_tol = -1") != std::string::npos);
  bad = {};
  bad.min_points = 2;
  CHECK(message_of([&] { elastic_modulus(e, s, bad); }).find("min_points = 2") != std::string::npos);
  const auto m = elastic_modulus(e, s);
  CHECK(message_of([&] { offset_yield(e, s, m, 0.0); }) ==
        "gelmech::analysis::offset_yield: offset = 0 must be finite and > 0");
  elastic_line<double> l{-1, 0};
  CHECK(message_of([&] { offset_yield(e, s, l); }) == "gelmech::analysis::offset_yield: modulus = -1 must be finite and > 0");
  CHECK(message_of([&] { offset_yield(std::vector<double>{0, 0.001, 0.001, 0.003, 0.004}, s, m); })
            .find("strain[2] = 0.001 must be > strain[1]") != std::string::npos);
  CHECK(message_of([&] { fit_line(e, s, 3, 3); }).find("count = 3") != std::string::npos);
}

TEST_CASE_TEMPLATE("analysis::decompression_yield: the last of the initial run of recovered amplitudes", T, float, double) {
  const std::vector<T> amp{T(0.005), T(0.01), T(0.015), T(0.02), T(0.025), T(0.03)};
  const std::vector<T> stress{T(1), T(2), T(3), T(3.8), T(4.2), T(4.4)};
  // tolerance 1 % of the amplitude: 5e-5, 1e-4, 1.5e-4, 2e-4, 2.5e-4, 3e-4
  const std::vector<T> residual{T(0), T(1e-6), T(-2e-5), T(4e-4), T(2e-3), T(1e-4)};
  const auto r = decompression_yield(amp, residual, stress);
  CHECK(r.yielded);
  CHECK(r.any_recovered);
  CHECK(r.last_recovered == 2);
  CHECK(r.first_unrecovered == 3);
  CHECK(r.yield_strain == T(0.015));
  CHECK(r.yield_stress == T(3));
  CHECK(r.strain_bracket.lo == T(0.015));
  CHECK(r.strain_bracket.hi == T(0.02));
  CHECK(r.stress_bracket.hi == T(3.8));
  CHECK(r.recovered == std::vector<bool>{true, true, true, false, false, true});  // the last is not counted
  CHECK(r.recovered_fraction[3] == doctest::Approx(0.98));
  // an absolute tolerance of 5e-4 recovers amplitude 4 too
  recovery_options<T> opt;
  opt.abs_tol = T(5e-4);
  CHECK(decompression_yield(amp, residual, stress, opt).last_recovered == 3);
  // all recovered: no yield within the data, yield strain >= the largest amplitude
  const std::vector<T> none(6, T(0));
  const auto a = decompression_yield(amp, none);
  CHECK(!a.yielded);
  CHECK(a.yield_strain == T(0.03));
  CHECK(std::isinf(a.strain_bracket.hi));
  CHECK(std::isnan(a.yield_stress));  // no stresses given
  // none recovered: the yield strain is below the first amplitude
  const std::vector<T> all(6, T(0.01));
  const auto b = decompression_yield(amp, all, stress);
  CHECK(b.yielded);
  CHECK(!b.any_recovered);
  CHECK(std::isnan(b.yield_strain));
  CHECK(b.strain_bracket.lo == 0);
  CHECK(b.strain_bracket.hi == T(0.005));
  // recovered fractions: f = 1 - residual/amplitude
  std::vector<T> f;
  for (std::size_t i = 0; i < amp.size(); ++i) f.push_back(T(1) - residual[i] / amp[i]);
  CHECK(decompression_yield_from_fractions(amp, f, stress).last_recovered == 2);
  CHECK(message_of([&] { decompression_yield(std::vector<T>{T(0.01), T(0.005)}, std::vector<T>{0, 0}); })
            .find("amplitudes[1] = 0.005") != std::string::npos);
  CHECK(message_of([&] { decompression_yield(amp, std::vector<T>{0, 0}); })
            .find("residual_strains.size() = 2 must equal amplitudes.size() = 6") != std::string::npos);
}

TEST_CASE("analysis::elastic_modulus: a long straight post-yield branch does not swallow the linear region") {
  // sigma = 2.5 eps to the kink at point 20, then slope 2.25 (a 10 % drop) for 380 more points. The tolerance grows
  // with the run's span, so the run of all 400 points passes (max residual 0.3 % of its span < 0.5 %): taking the
  // longest passing run reported E = 2.252 (measured). The scan stops after `confirm` = 3 failures in a row: one
  // point past the kink still passes (its residual ~0.1 E h (1 - 4/22) = 0.08 E h < 0.005 E 21 h = 0.105 E h), so
  // the region is 21 or 22 points (measured 22, E = 2.4970: 0.12 % low, as on the 41-point curve). 0.5 % separates
  // that from the 10 % error of the post-yield slope by a factor 20.
  std::vector<double> e, s;
  for (int i = 0; i < 400; ++i) {
    e.push_back(0.001 * i);
    s.push_back(i <= 20 ? 2.5 * e.back() : 2.5 * 0.02 + 2.25 * (e.back() - 0.02));
  }
  const auto m = elastic_modulus(e, s);
  REQUIRE(m.criterion_met);
  CHECK(m.n_points >= 21);
  CHECK(m.n_points <= 22);
  CHECK(m.modulus.value == doctest::Approx(2.5).epsilon(0.005));
  // the whole curve, forced: the post-yield slope it would have reported
  modulus_options<double> all;
  all.confirm = 1000;
  CHECK(elastic_modulus(e, s, all).modulus.value == doctest::Approx(2.25).epsilon(0.005));
  all.confirm = 0;
  CHECK(message_of([&] { elastic_modulus(e, s, all); }) == "gelmech::analysis::elastic_modulus: confirm = 0 must be >= 1");
}

namespace {

// Elastic-plastic with linear hardening and elastic unloading, the textbook picture of the seed's Fig. 6: loading
// sigma = E eps to eps_y, then sigma_y + H (eps - eps_y); unloading from eps_a along slope E, so the stress is zero
// again at eps_r = eps_a - sigma_a/E = (eps_a - eps_y)(1 - H/E) for eps_a > eps_y and at 0 below. Past eps_r the
// bonded network goes into tension along the same line. eps_y = 0.0183, the seed's offset yield strain at phi = 0.145.
struct elastoplastic {
  double E = 0.8, H = 0.2, eps_y = 0.0183;
  double load(double e) const { return e <= eps_y ? E * e : E * eps_y + H * (e - eps_y); }
  double residual(double amp) const { return amp <= eps_y ? 0 : (amp - eps_y) * (1 - H / E); }
  /// Unloading branch from amp in n equal steps down to strain `to`.
  template <class T>
  stress_strain_curve<T> unload(double amp, int n, double to = 0) const {
    stress_strain_curve<T> c;
    const double sa = load(amp);
    for (int k = 0; k <= n; ++k) {
      const double e = amp + (to - amp) * k / n;
      c.strain.push_back(T(e));
      c.stress.push_back(T(sa - E * (amp - e)));
    }
    return c;
  }
};

}  // namespace

TEST_CASE_TEMPLATE("analysis::residual_strain: zero-stress strain of an unloading branch", T, float, double) {
  const elastoplastic m;
  // the branch is linear, so the crossing (and the extrapolation) is exact up to the rounding of the data: a few
  // roundings of values ~amp, relative to the residual (>= 1.3e-3 here, amp <= 0.03): 64 eps amp absolute
  const T tol = 64 * std::numeric_limits<T>::epsilon() * T(0.03);
  for (const double amp : {0.02, 0.025, 0.03}) {
    const auto r = residual_strain(m.unload<T>(amp, 10));
    CHECK(!r.extrapolated);
    CHECK(r.amplitude == T(amp));
    CHECK(r.peak_stress == T(m.load(amp)));
    CHECK(std::abs(r.residual - T(m.residual(amp))) <= tol);
    CHECK(r.segment < 10);
    // stopped before the stress reaches 0 (at half the amplitude): the last segment is extended
    const auto x = residual_strain(m.unload<T>(amp, 4, amp / 2));
    CHECK(x.extrapolated);
    CHECK(x.segment == 3);
    CHECK(std::abs(x.residual - T(m.residual(amp))) <= tol);
  }
  // below the yield strain the branch returns to zero stress at zero strain
  const auto r = residual_strain(m.unload<T>(0.015, 3));
  CHECK(!r.extrapolated);
  CHECK(std::abs(r.residual) <= tol);
  // a detached wall reads 0 past the residual strain: the crossing is the first zero reading
  stress_strain_curve<T> d{{T(0.03), T(0.02), T(0.01), T(0)}, {T(2), T(1), T(0), T(0)}};
  CHECK(residual_strain(d).residual == T(0.01));
  // a baseline: the residual stress of the relaxed state the cycle started from
  stress_strain_curve<T> b{{T(0.03), T(0.02), T(0.01)}, {T(2.5), T(1.5), T(0.5)}};
  CHECK(std::abs(residual_strain(b, T(0.5)).residual - T(0.01)) <= tol);
  CHECK(message_of([&] { residual_strain(std::vector<T>{T(0.01), T(0.02)}, std::vector<T>{1, 0}); })
            .find("strain[1] = 0.02 must be < strain[0] = 0.01 (an unloading branch decreases strictly)") !=
        std::string::npos);
  CHECK(message_of([&] { residual_strain(std::vector<T>{T(0.02), T(0.01)}, std::vector<T>{0, 1}); }) ==
        "gelmech::analysis::residual_strain: stress[0] = 0 must be > baseline = 0 (the network must be loaded when "
        "unloading starts)");
  CHECK(message_of([&] { residual_strain(std::vector<T>{T(0.02), T(0.01)}, std::vector<T>{1, 1}); })
            .find("stress[1] = 1 must be < stress[0] = 1 to extrapolate") != std::string::npos);
}

TEST_CASE_TEMPLATE("analysis::decompression_yield and loading_curve: elastic-plastic cycles, eps_y = 0.0183", T, float,
                   double) {
  // cycles of amplitude 0.005 ... 0.03, each unloaded in 10 steps to eps = 0: residual 0 up to 0.015, then
  // (eps_a - 0.0183) 0.75 = 1.3e-3, 5.0e-3, 8.8e-3, far above 1 % of the amplitude. The decompression test brackets
  // the yield strain as [0.015, 0.02] and reports sigma(0.015) = 0.012 as the yield stress.
  const elastoplastic m;
  std::vector<stress_strain_curve<T>> branches;
  for (int k = 1; k <= 6; ++k) branches.push_back(m.unload<T>(0.005 * k, 10));
  const auto r = decompression_yield(branches);
  REQUIRE(r.yielded);
  CHECK(r.last_recovered == 2);
  CHECK(r.yield_strain == T(0.015));
  CHECK(r.yield_stress == T(m.load(0.015)));
  CHECK(r.strain_bracket.hi == T(0.02));
  CHECK(r.stress_bracket.hi == T(m.load(0.02)));
  CHECK(r.recovered == std::vector<bool>{true, true, true, false, false, false});
  CHECK(r.extrapolated == std::vector<bool>(6, false));
  CHECK(r.residual_strains[3] == doctest::Approx(m.residual(0.02)).epsilon(1e-4));
  CHECK(r.amplitudes[5] == T(0.03));
  // the same from the residuals directly
  CHECK(decompression_yield(r.amplitudes, r.residual_strains).last_recovered == 2);
  // amplitudes out of order
  std::swap(branches[1], branches[2]);
  CHECK(message_of([&] { decompression_yield(branches); })
            .find("unloading_branches[2].strain[0] = 0.01 must be > the previous amplitude 0.015") != std::string::npos);

  // the loading curve of the same material in steps of 0.001: the linear region ends at 0.018, the last point
  // below eps_y (0.019 is off the line by (E - H) 0.0007 = 4.2e-4, 4x the tolerance 0.005 E 0.019), so E is exact;
  // the offset line E (eps - 0.001) meets the hardening branch at eps_y + E 0.001/(E - H) = 0.0196333, inside the
  // segment [0.019, 0.020] where the data are exact
  std::vector<T> e, s;
  for (int i = 0; i <= 30; ++i) {
    e.push_back(T(0.001) * T(i));
    s.push_back(T(m.load(0.001 * i)));
  }
  const auto lc = loading_curve(e, s);
  CHECK(lc.modulus.n_points == 19);
  CHECK(close_ulps(lc.modulus.modulus.value, 0.8L, 64));
  REQUIRE(lc.yield.yielded());
  const long double ey = 0.0183L + 0.8L * 0.001L / 0.6L;
  CHECK(close_ulps(lc.yield.strain.value, ey, 512));
  CHECK(close_ulps(lc.yield.stress.value, 0.8L * 0.0183L + 0.2L * (ey - 0.0183L), 512));
  // identical to the two calls it stands for
  const auto y2 = offset_yield(e, s, elastic_modulus(e, s), T(0.002));
  CHECK(loading_curve(e, s, T(0.002)).yield.strain.value == y2.strain.value);
}
