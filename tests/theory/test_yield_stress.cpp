// theory: the yield-stress law, Eq. (21). References: mpmath composition of the chain quantities with the elastic
// stress (not Eq. 21's merged power) and mpmath.diff for the exponent (reference.txt); the library's sigma33 at the
// yield strain; the printed Eq. (21) transcribed literally in the test.
#include <doctest/doctest.h>

#include <cmath>

#include "gelmech/theory/yield_stress.hpp"
#include "support.hpp"

using namespace gelmech::theory;
using theory_test::message_of;
using theory_test::parse;
using theory_test::parse_ref;
using theory_test::ulps;

namespace {
template <class T>
yield_params<T> yield_from(const theory_test::row& r) {
  // fields: phi D k_n k_t mu F0 mu_r kr_ratio m d d_f d_1 c_q c_N c_kn c_kt alpha_0 alpha_exp z level
  yield_params<T> y;
  y.D = parse<T>(r.f[1]);
  y.k_n = parse<T>(r.f[2]);
  y.k_t = parse<T>(r.f[3]);
  y.mu = parse<T>(r.f[4]);
  y.F0 = parse<T>(r.f[5]);
  y.rolling.mu_r = parse<T>(r.f[6]);
  y.rolling.kr_ratio = parse<T>(r.f[7]);
  y.m = std::stoi(r.f[8]);
  y.chain.d = parse<T>(r.f[9]);
  y.chain.d_f = parse<T>(r.f[10]);
  y.chain.d_1 = parse<T>(r.f[11]);
  y.chain.c_q = parse<T>(r.f[12]);
  y.chain.c_N = parse<T>(r.f[13]);
  y.chain.c_kn = parse<T>(r.f[14]);
  y.chain.c_kt = parse<T>(r.f[15]);
  y.alpha_prefactor = parse<T>(r.f[16]);
  y.alpha_exponent = parse<T>(r.f[17]);
  y.z = parse<T>(r.f[18]);
  y.level = r.f[19] == "particle" ? yield_strain_level::particle
            : r.f[19] == "chain" ? yield_strain_level::chain : yield_strain_level::chain_stiffness;
  return y;
}
}  // namespace

// Bound: P_Y = pref * phi^E * bracket: pow(phi, E) with E rounded from ~6 operations has relative error
// ~ (3 + |E ln phi|) ulps (the exponent's rounding times ln phi), phi^(2 nu) likewise (damped by its share of the
// bracket), ~12 more roundings, and for the chain levels e_y's own pow terms: 16 + 2 (|E| + 3 nu (3 + d_1)) |ln phi|.
TEST_CASE_TEMPLATE("theory::yield_stress: Eq. (21) against mpmath at phi from 1e-9 to 0.999", T, float, double,
                   long double) {
  long double worst = 0, worst_slope = 0;
  for (const auto& r : theory_test::reference_rows<T>("yield")) {
    const T phi = parse<T>(r.f[0]);
    const yield_params<T> y = yield_from<T>(r);
    const long double nu = 1.0L / ((long double)y.chain.d - y.chain.d_f);
    const long double E = (long double)y.alpha_exponent + 1 + 2 * nu * ((long double)y.chain.d_1 - 1);
    const long double lnphi = std::fabs(std::log((long double)phi));
    const long double tol = 16 + 2 * (std::fabs(E) + 3 * nu * (3 + y.chain.d_1)) * lnphi;
    const long double err = ulps(yield_stress(y, phi), parse_ref(r.f[20]));
    CHECK_MESSAGE(err <= tol, "phi " << double(phi) << " level " << r.f[19] << ": " << double(err) << " ulps > " << double(tol));
    worst = std::max(worst, err / tol);
    // the exponent: a sum of O(1) terms each with a few roundings; mpmath.diff is exact to ~1e-40.
    // 64 ulps of the largest term (|E| + 2 nu + 2 nu + nu (2 + d_1)) covers it.
    const long double scale = std::fabs(E) + nu * (6 + y.chain.d_1);
    const long double serr = std::fabs((long double)yield_stress_exponent(y, phi) - parse_ref(r.f[21])) /
                             (scale * theory_test::eps_of<T>());
    CHECK_MESSAGE(serr <= 64, "exponent at phi " << double(phi) << " level " << r.f[19] << ": " << double(serr));
    worst_slope = std::max(worst_slope, serr);
    CHECK(ulps(yield_strain(y, phi).strain, parse_ref(r.f[22])) <= 8 + 6 * nu * (3 + y.chain.d_1) * lnphi);
  }
  MESSAGE(theory_test::type_name<T>() << ": worst P_Y error/bound " << double(worst) << ", exponent " << double(worst_slope)
                                       << " ulps of its scale");
}

// The printed Eq. (21), transcribed: (6/pi) (e_c z alpha / D) phi^((d - d_f + 2(d_1 - 1))/(d - d_f))
// [k_n/5 + (2 k_t/15) phi^(2/(d - d_f))], with m = 1 and unit prefactors; and the composition
// sigma33_elastic(chain_stress_params(phi), e_y) of Eq. (17) with the chain scaling - three routes, one value.
TEST_CASE_TEMPLATE("theory::yield_stress: reduces to the printed Eq. (21) and to sigma33 at e_y", T, float, double,
                   long double) {
  yield_params<T> y;
  y.m = 1;
  for (T phi : {T(0.01), T(0.145), T(0.34), T(0.8)}) {
    const long double nu = 1.0L / ((long double)y.chain.d - y.chain.d_f);
    const long double ec = critical_strain(contact_params<T>{y.k_n, y.k_t, y.mu, y.F0, y.D / 2});
    const long double alpha = (long double)y.alpha_prefactor * std::pow((long double)phi, (long double)y.alpha_exponent);
    const long double printed = (6 / 3.14159265358979323846264338327950288L) * (ec * y.z * alpha / y.D) *
                                std::pow((long double)phi, ((long double)y.chain.d - y.chain.d_f + 2 * ((long double)y.chain.d_1 - 1)) * nu) *
                                ((long double)y.k_n / 5 + (2 * (long double)y.k_t / 15) * std::pow((long double)phi, 2 * nu));
    const long double lnphi = std::fabs(std::log((long double)phi));
    CHECK(ulps(yield_stress(y, phi), printed) <= 16 + 12 * lnphi);  // bound of the previous test at these exponents
    const stress_params<T> p = chain_stress_params(y, phi);
    const T e_y = yield_strain(y, phi).strain;
    const T via_sigma = sigma33_elastic(p, e_y);
    CHECK(ulps(via_sigma, (long double)yield_stress(y, phi)) <= 32 + 24 * lnphi);  // two routes, each bounded as above
    // the seed's reading (chain forces, particle criterion): the full closed form is elastic up to e_y and leaves
    // the elastic line just above it (checked just below e_y: e_y rounded to T may lie above the true e_c, and in
    // this reading sigma jumps there, see docs/theory.md "Levels")
    const stress_params<T> seed = seed_stress_params(y, phi);
    CHECK(onset_strain(seed) == e_y);
    const T below = e_y * (T(1) - T(8) * std::numeric_limits<T>::epsilon());
    CHECK_FALSE(sigma33_terms(seed, below).sliding);
    CHECK(ulps(sigma33(seed, below), (long double)sigma33_elastic(p, below)) <= 8);  // the same elastic sum twice
    CHECK(sigma33_terms(seed, T(1.01) * e_y).sliding);
    CHECK(sigma33(seed, T(1.01) * e_y) > sigma33_elastic(p, T(1.01) * e_y));  // the jump up of the mixed reading
  }
}

TEST_CASE_TEMPLATE("theory::yield_stress: default slope is about 4, near the seed's measured 3.95", T, float, double,
                   long double) {
  const yield_params<T> y;  // Table I, d_f = 2.3, d_1 = 1.6, alpha = 3.3 phi^(4/3), m = 2
  // E = 4/3 + 1 + 2 (0.6)/0.7 = 4.0476 as phi -> 0, plus 2 nu times the tangential share of the bracket,
  // (4/15) phi^(2/0.7) / (1/5 + (4/15) phi^(2/0.7)): 4.0529 at 0.1, 4.0855 at 0.2, 4.2122 at 0.34
  const long double nu = 1 / 0.7L;
  for (T phi : {T(0.1), T(0.2), T(0.34)}) {
    const long double share = (4.0L / 15) * std::pow((long double)phi, 2 * nu);
    const long double expect = 4.0L / 3 + 1 + 2 * nu * 0.6L + 2 * nu * share / (0.2L + share);
    CHECK(std::fabs((long double)yield_stress_exponent(y, phi) - expect) <= 1e-5L);  // inputs rounded to T (float: 1e-7 x 20)
  }
  // yield strain at particle level: 4 mu F0 (mubar + hypot(mubar, 1)) / (k_t D) = 0.01618 (Fig. 7a: ~0.02)
  CHECK(ulps(yield_strain(y, T(0.2)).strain, 2.0L * (long double)T(0.005) * (0.5L + std::sqrt(1.25L))) <= 8);
}

TEST_CASE("theory::yield_stress: invalid input names function, parameter and value") {
  yield_params<double> y;
  CHECK(message_of([&] { yield_stress(y, 1.5); }) == "gelmech::theory::yield_stress: phi = 1.5 must lie in (0, 1)");
  y.chain.d_f = 3.5;
  CHECK(message_of([&] { yield_stress(y, 0.2); }) == "gelmech::theory::yield_stress: d_f = 3.5 must be finite and < d = 3");
  y = {};
  y.z = -4;
  CHECK(message_of([&] { yield_stress_exponent(y, 0.2); }) ==
        "gelmech::theory::yield_stress_exponent: z = -4 must be finite and > 0");
  y = {};
  y.alpha_prefactor = 0;
  CHECK(message_of([&] { load_bearing_fraction(y, 0.2); }) ==
        "gelmech::theory::load_bearing_fraction: alpha_prefactor = 0 must be finite and > 0");
  y = {};
  y.m = 5;
  CHECK(message_of([&] { yield_at(y, 0.2); }).find("m = 5 must be 1") != std::string::npos);
  y = {};
  y.level = static_cast<yield_strain_level>(7);  // e.g. an int read from a file
  CHECK(message_of([&] { yield_at(y, 0.2); }).find("level = 7 is not a yield_strain_level") != std::string::npos);
}
