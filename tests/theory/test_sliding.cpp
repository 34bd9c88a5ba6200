// theory: onset of sliding, Eq. (13)-(15). References: mpmath at 150 digits from the printed Eq. (15) and the
// plain quadratic formula (reference.txt), Boost.Multiprecision cpp_bin_float_50 in-test, and Eq. (13) itself.
#include <doctest/doctest.h>

#include <boost/multiprecision/cpp_bin_float.hpp>
#include <cmath>
#include <random>

#include "gelmech/theory/critical_strain.hpp"
#include "gelmech/theory/sliding_band.hpp"
#include "support.hpp"

using namespace gelmech::theory;
using theory_test::message_of;
using theory_test::parse;
using theory_test::parse_ref;
using theory_test::ulps;
using mp50 = boost::multiprecision::cpp_bin_float_50;

namespace {
template <class T>
contact_params<T> contact_from(const theory_test::row& r, std::size_t i0 = 0) {
  return {parse<T>(r.f[i0]), parse<T>(r.f[i0 + 1]), parse<T>(r.f[i0 + 2]), parse<T>(r.f[i0 + 3]), parse<T>(r.f[i0 + 4])};
}
}  // namespace

// Bound: e_c is evaluated in double-word arithmetic (relative error ~30 eps^2) and rounded once, so it is within
// 0.5 ulp (+ O(eps^2)); the reference, read into long double, adds up to 0.5 ulp for long double: 1 ulp.
TEST_CASE_TEMPLATE("theory::critical_strain: Eq. (15) against mpmath at the extremes", T, float, double, long double) {
  long double worst = 0;
  for (const auto& r : theory_test::reference_rows<T>("ec")) {
    const contact_params<T> c = contact_from<T>(r);
    const T ec = critical_strain(c);
    const long double err = ulps(ec, parse_ref(r.f[5]));
    CHECK_MESSAGE(err <= 1, "mubar = " << double(c.mu * c.k_n / c.k_t) << " F0 = " << double(c.F0) << ": " << double(err) << " ulps");
    worst = std::max(worst, err);
  }
  MESSAGE(theory_test::type_name<T>() << ": worst e_c error " << double(worst) << " ulps");
}

// Independent reference: the printed form 4 mu F0 / (k_t D (sqrt(mubar^2+1) - mubar)) in 50 digits, where its
// cancellation costs at most log10(4 mubar^2) of the 50 digits, over mubar = 1e-12 ... 1e12 and random F0, levers.
TEST_CASE_TEMPLATE("theory::critical_strain: matches the printed Eq. (15) evaluated in 50 digits", T, float, double,
                   long double) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-12, 12), v(-6, 0);
  for (int i = 0; i < 500; ++i) {
    const contact_params<T> c{T(1), T(std::pow(10.0, u(rng))), T(0.5), T(std::pow(10.0, v(rng))), T(0.5)};
    const mp50 mb = mp50(c.mu) * mp50(c.k_n) / mp50(c.k_t);
    const mp50 ref = 4 * mp50(c.mu) * mp50(c.F0) / (mp50(c.k_t) * 2 * mp50(c.lever) * (sqrt(mb * mb + 1) - mb));
    CHECK(ulps(critical_strain(c), static_cast<long double>(ref)) <= 1);  // bound as in the test above
  }
}

TEST_CASE_TEMPLATE("theory::critical_strain: vanishes with F0 or mu, and scales with F0 / (k_t L)", T, float, double,
                   long double) {
  CHECK(critical_strain(contact_params<T>{T(1), T(1), T(0.5), T(0), T(0.5)}) == T(0));
  CHECK(critical_strain(contact_params<T>{T(1), T(1), T(0), T(0.005), T(0.5)}) == T(0));
  // e_c is proportional to F0 / (k_t L) at fixed mubar (= mu k_n/k_t): scaling F0 and L by powers of 2 is exact
  const contact_params<T> c{T(1), T(3), T(0.5), T(0.005), T(0.5)};
  const contact_params<T> c2{T(1), T(3), T(0.5), T(0.005) * T(8), T(0.5) * T(2)};
  CHECK(critical_strain(c2) == T(4) * critical_strain(c));
  // mubar -> 0: e_c -> 2 mu F0 / (k_t L) (1 + mubar + ...)
  const T kt = T(1e12);
  const T ec0 = critical_strain(contact_params<T>{T(1), kt, T(0.5), T(0.005), T(0.5)});
  const long double mubar = 0.5L / (long double)kt;
  CHECK(ulps(ec0, 2.0L * 0.5L * (long double)T(0.005) / ((long double)kt * 0.5L) * (1 + mubar)) <= 1);
}

// Eq. (15) at any magnitude of its inputs: each of mu, k_n, k_t, F0 and L drawn log-uniformly over the whole
// exponent range of T, against the stable form 2 mu F0 (mubar + sqrt(mubar^2 + 1)) / (k_t L) in cpp_bin_float_50
// (exponent range ~1e+-646456993: nothing over- or underflows there). Where the true e_c is a normal T: within the
// bound above (1 ulp); beyond the largest T: +inf; below the smallest normal: within one denormal step.
TEST_CASE_TEMPLATE("theory::critical_strain: exact at extreme magnitudes, +inf beyond the range, not NaN", T, float,
                   double, long double) {
  using lim = std::numeric_limits<T>;
  // The case of issue 11: every product of the direct evaluation over- or underflows, e_c = 8.
  const T big = T(std::pow(2.0L, lim::max_exponent * 2 / 3)), small = T(1) / big;
  CHECK(ulps(critical_strain(contact_params<T>{big, big, big, small, T(0.5)}), 8.0L) <= 1);
  // Beyond the range: +inf (the true value overflows), not NaN; below it: 0 or a denormal.
  CHECK(critical_strain(contact_params<T>{big, T(1), big, T(1), T(0.5)}) == lim::infinity());
  CHECK(critical_strain(contact_params<T>{T(1), small, T(1), T(1), small}) == lim::infinity());
  const T tiny = critical_strain(contact_params<T>{T(1), T(1), small, small, T(1)});
  CHECK(tiny >= T(0));
  CHECK(tiny <= lim::denorm_min());
  // Random magnitudes over the whole range.
  std::mt19937_64 rng(1015);
  std::uniform_real_distribution<double> ex(double(lim::min_exponent) * 0.95, double(lim::max_exponent) * 0.95);
  int normal = 0, over = 0, under = 0;
  for (int i = 0; i < 3000; ++i) {
    T v[5];
    for (T& x : v) x = T(std::pow(2.0L, (long double)ex(rng)));
    const contact_params<T> c{v[0], v[1], v[2], v[3], v[4]};
    const mp50 mb = mp50(c.mu) * mp50(c.k_n) / mp50(c.k_t);
    const mp50 ref = 2 * mp50(c.mu) * mp50(c.F0) * (mb + sqrt(mb * mb + 1)) / (mp50(c.k_t) * mp50(c.lever));
    const T ec = critical_strain(c);
    if (ref > mp50(lim::max())) {
      CHECK(ec == lim::infinity());
      ++over;
    } else if (ref < mp50(lim::min())) {
      CHECK(abs(mp50(ec) - ref) <= mp50(lim::denorm_min()));
      ++under;
    } else {
      CHECK_MESSAGE(ulps(ec, static_cast<long double>(ref)) <= 1,
                    "mu " << double(c.mu) << " k_n " << double(c.k_n) << " k_t " << double(c.k_t) << " F0 "
                          << double(c.F0) << " L " << double(c.lever));
      ++normal;
    }
  }
  MESSAGE(theory_test::type_name<T>() << ": " << normal << " normal, " << over << " overflowing, " << under
                                      << " underflowing results");
  CHECK(normal > 500);
  CHECK(over > 100);
  CHECK(under > 100);
}

TEST_CASE("theory::critical_strain: invalid input names function, parameter and value") {
  CHECK(message_of([] { critical_strain(contact_params<double>{1, 1, -0.5, 0.005, 0.5}); }) ==
        "gelmech::theory::critical_strain: mu = -0.5 must be finite and >= 0");
  CHECK(message_of([] { critical_strain(contact_params<double>{0, 1, 0.5, 0.005, 0.5}); }) ==
        "gelmech::theory::critical_strain: k_n = 0 must be finite and > 0");
  CHECK(message_of([] { critical_strain(contact_params<double>{1, -2, 0.5, 0.005, 0.5}); }) ==
        "gelmech::theory::critical_strain: k_t = -2 must be finite and > 0");
  CHECK(message_of([] { critical_strain(contact_params<float>{1, 1, 0.5f, -1e-3f, 0.5f}); }) ==
        "gelmech::theory::critical_strain: F0 = -0.001 must be finite and >= 0");
  CHECK(message_of([] { critical_strain(contact_params<double>{}); }) ==
        "gelmech::theory::critical_strain: k_n = nan must be finite and > 0");
  CHECK(message_of([] { particle_contact(1.0, 1.0, 0.5, 0.005, -1.0); }) ==
        "gelmech::theory::particle_contact: D = -1 must be finite and > 0");
}

// Bounds. kappa = e_c/(e_o - e_c) is the band's condition number, but e_o - e_c is formed from the double-word e_c
// (error ~30 eps^2 e_c), so it is accurate to 1 ulp + 30 eps kappa ulps, negligible up to kappa ~ 1/eps:
//   disc = (excess/e_o)(1 + r/g^2): 1 + 4 roundings (+ 30 eps kappa)               -> 8 ulps
//   width = atan2(sqrt(disc), 2a + mubar): half of disc's error plus 4 roundings and atan2 -> 8 ulps
//   tan_lo, cot_hi, theta_*, chi_*: ~8 roundings, hypot and atan                    -> 12 ulps
// (The naive 1 - 4a(mubar + a) or e_o - e_c with e_c rounded would be off by ~kappa ulps: these rows have kappa up
// to 1e15.)
TEST_CASE_TEMPLATE("theory::sliding_band: roots, edges and width of Eq. (14) against mpmath", T, float, double,
                   long double) {
  long double worst[8] = {0};
  for (const auto& r : theory_test::reference_rows<T>("band")) {
    const contact_params<T> c = contact_from<T>(r);
    const T e_o = parse<T>(r.f[5]);
    const long double kappa = parse_ref(r.f[14]);
    const sliding_band<T> b = sliding_band_at(c, e_o);
    REQUIRE(b.sliding);
    const long double slack = 30 * theory_test::eps_of<T>() * kappa;
    const long double edge_tol = 12 + slack, width_tol = 8 + slack, disc_tol = 8 + slack;
    const long double errs[8] = {ulps(b.roots.tan_lo, parse_ref(r.f[6])), ulps(b.roots.cot_hi, parse_ref(r.f[7])),
                                 ulps(b.theta_lo, parse_ref(r.f[8])),     ulps(b.theta_hi, parse_ref(r.f[9])),
                                 ulps(b.chi_lo, parse_ref(r.f[10])),      ulps(b.chi_hi, parse_ref(r.f[11])),
                                 ulps(b.width, parse_ref(r.f[12])),       ulps(b.roots.discriminant, parse_ref(r.f[13]))};
    const long double tols[8] = {edge_tol, edge_tol, edge_tol, edge_tol, edge_tol, edge_tol, width_tol, disc_tol};
    const char* names[8] = {"tan_lo", "cot_hi", "theta_lo", "theta_hi", "chi_lo", "chi_hi", "width", "disc"};
    for (int k = 0; k < 8; ++k) {
      CHECK_MESSAGE(errs[k] <= tols[k], names[k] << ": " << double(errs[k]) << " ulps > " << double(tols[k])
                                                 << " (mubar " << double(b.roots.mubar) << ", e_o/e_c - 1 = "
                                                 << double(1 / kappa) << ")");
      worst[k] = std::max(worst[k], errs[k] / tols[k]);
    }
  }
  MESSAGE(theory_test::type_name<T>() << ": worst error/bound tan_lo " << double(worst[0]) << " cot_hi " << double(worst[1])
          << " theta_lo " << double(worst[2]) << " theta_hi " << double(worst[3]) << " chi_lo " << double(worst[4])
          << " chi_hi " << double(worst[5]) << " width " << double(worst[6]) << " disc " << double(worst[7]));
}

// Eq. (13) itself decides: on a grid of angles the contact slides exactly inside the computed band (angles closer
// to an edge than the edges' own error bound are skipped).
TEST_CASE_TEMPLATE("theory::sliding_band: the band is where k_t s > mu (k_n delta + F0)", T, float, double,
                   long double) {
  const T eps = std::numeric_limits<T>::epsilon();
  for (T mubar_t : {T(1e-3), T(0.5), T(1), T(30)}) {
    for (T factor : {T(0.5), T(0.999), T(1.01), T(1.5), T(4), T(1e3)}) {
      const contact_params<T> c{T(1), T(0.5) / mubar_t, T(0.5), T(0.005), T(0.5)};
      const T e_o = factor * critical_strain(c);
      const sliding_band<T> b = sliding_band_at(c, e_o);
      CHECK(b.sliding == (factor > T(1)));
      const T margin = b.sliding ? T(1e-3) * b.width + T(1e3) * eps : T(0);
      for (int i = 0; i <= 400; ++i) {
        const T theta = T(i) * detail::half_pi<T>() / T(400);
        if (b.sliding && (std::abs(theta - b.theta_lo) < margin || std::abs(theta - b.theta_hi) < margin)) continue;
        CHECK_MESSAGE(contact_slides(c, e_o, theta) == b.contains(theta),
                      "mubar " << double(mubar_t) << " e_o/e_c " << double(factor) << " theta " << double(theta));
      }
    }
  }
}

TEST_CASE_TEMPLATE("theory::sliding_band: roots satisfy Eq. (14) in 50-digit arithmetic", T, float, double, long double) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-8, 8), f(0.0, 6.0);
  for (int i = 0; i < 300; ++i) {
    const contact_params<T> c{T(1), T(std::pow(10.0, u(rng))), T(0.5), T(0.005), T(0.5)};
    const T e_o = critical_strain(c) * T(1 + std::pow(10.0, f(rng) - 2));
    const onset_roots<T> r = sliding_onset_roots(c, e_o);
    REQUIRE(r.real);
    const mp50 a = mp50(c.mu) * mp50(c.F0) / (mp50(c.k_t) * mp50(c.lever) * mp50(e_o));
    const mp50 mb = mp50(c.mu) * mp50(c.k_n) / mp50(c.k_t);
    // a t^2 - t + mubar + a at t = tan_lo, and a - k + (mubar + a) k^2 at k = cot_hi (Eq. 14 divided by t^2),
    // relative to the size of its terms; the root's own relative error e shows up as about e * t / (size).
    const mp50 t = mp50(r.tan_lo), k = mp50(r.cot_hi);
    const mp50 q_lo = (a * t * t - t + mb + a) / (a * t * t + t + mb + a);
    const mp50 q_hi = (a - k + (mb + a) * k * k) / (a + k + (mb + a) * k * k);
    const long double tol = 16 * theory_test::eps_of<T>();  // the 12-ulp root bound above, as a residual, rounded up
    CHECK(std::fabs(static_cast<long double>(q_lo)) <= tol);
    CHECK(std::fabs(static_cast<long double>(q_hi)) <= tol);
  }
}

// Identities of the exact roots (derived in docs/theory.md): theta_lo + theta_hi = pi/2 + atan(mubar) and
// theta_hi - theta_lo = atan2(sqrt(disc), 2a + mubar); the library computes theta_lo, theta_hi and the width by
// three separate formulas, so these are checks, not restatements. Bound: 3 edge errors, ~36 ulps of pi/2.
TEST_CASE_TEMPLATE("theory::sliding_band: theta_lo + theta_hi = pi/2 + atan(mubar)", T, float, double, long double) {
  const T eps = std::numeric_limits<T>::epsilon();
  for (T mubar_t : {T(1e-9), T(0.1), T(0.5), T(2), T(1e6)}) {
    for (T factor : {T(1.1), T(2), T(10), T(1e6)}) {
      const contact_params<T> c{T(1), T(0.5) / mubar_t, T(0.5), T(0.005), T(0.5)};
      const sliding_band<T> b = sliding_band_at(c, factor * critical_strain(c));
      const long double mubar = (long double)b.roots.mubar;
      CHECK(std::fabs(((long double)b.theta_lo + b.theta_hi) - (1.5707963267948966192313216916397514L + std::atan(mubar))) <=
            36 * eps);
      CHECK(std::fabs(((long double)b.theta_hi - b.theta_lo) - b.width) <= 36 * eps);
    }
  }
}

TEST_CASE_TEMPLATE("theory::sliding_band: F0 -> 0 gives (atan mubar, pi/2) for any e_o > 0", T, float, double,
                   long double) {
  for (T mubar_t : {T(1e-12), T(0.5), T(1e12)}) {
    const contact_params<T> c{T(1), T(0.5) / mubar_t, T(0.5), T(0), T(0.5)};
    CHECK(critical_strain(c) == T(0));
    const sliding_band<T> b = sliding_band_at(c, T(1e-3));
    REQUIRE(b.sliding);
    const long double mubar = (long double)b.roots.mubar;
    CHECK(ulps(b.theta_lo, std::atan(mubar)) <= 4);  // atan of the rounded mubar: 2 roundings + atan
    CHECK(b.theta_hi == detail::half_pi<T>());
    CHECK(b.chi_hi == T(0));
    CHECK(ulps(b.chi_lo, std::atan2(1.0L, mubar)) <= 4);
  }
  // mu = 0: everything slides (and the friction force is zero)
  const sliding_band<T> b0 = sliding_band_at(contact_params<T>{T(1), T(1), T(0), T(0.005), T(0.5)}, T(1e-3));
  CHECK(b0.sliding);
  CHECK(b0.theta_lo == T(0));
  CHECK(b0.theta_hi == detail::half_pi<T>());
}

TEST_CASE_TEMPLATE("theory::sliding_band: the paper's single angle keeps theta_lo and slides up to pi/2", T, float,
                   double, long double) {
  const contact_params<T> c{T(1), T(1), T(0.5), T(0.005), T(0.5)};
  const T e_o = T(2) * critical_strain(c);
  const sliding_band<T> exact = sliding_band_at(c, e_o, band_model::exact);
  const sliding_band<T> paper = sliding_band_at(c, e_o, band_model::paper_single_angle);
  CHECK(paper.theta_lo == exact.theta_lo);
  CHECK(paper.theta_hi == detail::half_pi<T>());
  CHECK(paper.width == paper.chi_lo);
  const T between = (exact.theta_hi + detail::half_pi<T>()) / T(2);
  CHECK(paper.contains(between));
  CHECK_FALSE(exact.contains(between));
  CHECK_FALSE(contact_slides(c, e_o, between));  // the definition agrees with the exact band, not the paper's
}

TEST_CASE_TEMPLATE("theory::sliding_band: below e_c and at e_o = 0 nothing slides", T, float, double, long double) {
  const contact_params<T> c{T(1), T(1), T(0.5), T(0.005), T(0.5)};
  const sliding_band<T> b = sliding_band_at(c, T(0.9) * critical_strain(c));
  CHECK_FALSE(b.sliding);
  CHECK_FALSE(b.roots.real);
  CHECK(b.roots.discriminant < T(0));
  CHECK_FALSE(b.contains(T(1)));
  CHECK_FALSE(sliding_band_at(c, T(0)).sliding);
  CHECK_FALSE(sliding_band_at(contact_params<T>{T(1), T(1), T(0.5), T(0), T(0.5)}, T(0)).sliding);
}

// mu F0 = 0 (no attraction or no friction): every contact beyond atan(mubar) slides at any e_o > 0, however small
// (k_t L e_o underflowing to 0 made a = 0/0 and the edges NaN).
TEST_CASE_TEMPLATE("theory::sliding_band: mu F0 = 0 at the smallest strains gives (atan mubar, pi/2)", T, float, double,
                   long double) {
  using lim = std::numeric_limits<T>;
  for (const T e : {lim::denorm_min(), lim::min(), T(1e-30), T(1)}) {
    const sliding_band<T> b = sliding_band_at(contact_params<T>{T(1), T(2), T(0.5), T(0), T(0.5)}, e);
    CHECK(b.sliding);
    CHECK(b.roots.a == T(0));
    CHECK(ulps(b.theta_lo, std::atan(0.25L)) <= 2);
    CHECK(b.theta_hi == detail::half_pi<T>());
  }
  // Huge stiffness ratios: mubar is formed without overflowing mu k_n.
  const T big = T(std::pow(2.0L, lim::max_exponent * 2 / 3));
  const sliding_band<T> b = sliding_band_at(contact_params<T>{big, big, big, T(0), T(0.5)}, T(0.01));
  CHECK(ulps(b.roots.mubar, (long double)big) <= 1);
  CHECK(b.sliding);
}

TEST_CASE("theory::sliding_band: invalid input names function, parameter and value") {
  const contact_params<double> c{1, 1, 0.5, 0.005, 0.5};
  CHECK(message_of([&] { sliding_band_at(c, -1e-3); }) ==
        "gelmech::theory::sliding_onset_roots: e_o = -0.001 must be finite and >= 0");
  CHECK(message_of([&] { sliding_band_at(c, std::nan("")); }) ==
        "gelmech::theory::sliding_onset_roots: e_o = nan must be finite and >= 0");
  CHECK(message_of([&] { contact_slides(contact_params<double>{1, 1, 0.5, 0.005, 0}, 0.1, 0.2); }) ==
        "gelmech::theory::contact_slides: lever = 0 must be finite and > 0");
  CHECK(message_of([&] { contact_slides(c, 0.1, 2.0); }) ==
        "gelmech::theory::affine_kinematics: theta = 2 must lie in [0, 1.5707963267948968]");
  CHECK(message_of([&] { contact_slides(c, 0.1, -0.1); }) ==
        "gelmech::theory::affine_kinematics: theta = -0.1 must lie in [0, 1.5707963267948968]");
  CHECK_NOTHROW(contact_slides(c, 0.1, std::atan2(1.0, 0.0)));  // pi/2 as computed
}
