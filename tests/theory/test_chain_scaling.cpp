// theory: Kantor-Webman chain scaling. References: mpmath (reference.txt); the exponents are recovered from
// log-log slopes of the functions themselves and compared with 1/(d - d_f), d_1/(d - d_f), (2 + d_1)/(d - d_f).
#include <doctest/doctest.h>

#include <cmath>

#include "gelmech/theory/chain_scaling.hpp"
#include "support.hpp"

using namespace gelmech::theory;
using theory_test::message_of;
using theory_test::parse;
using theory_test::parse_ref;
using theory_test::ulps;

// Bound: pow(phi, x) with x = p/(d - d_f) rounded (2 roundings) has relative error ~ |x ln phi| (2 eps) + 1 ulp;
// the largest |x ln phi| in the table is (2 + 1.6)/0.5 * ln(1e12) ~ 200, so 8 + 3 |x ln phi| ulps.
TEST_CASE_TEMPLATE("theory::chain_scaling: q, N_c, n_c, k_n,c, k_t,c against mpmath", T, float, double, long double) {
  for (const auto& r : theory_test::reference_rows<T>("chain")) {
    const T phi = parse<T>(r.f[0]), D = parse<T>(r.f[1]), kn = parse<T>(r.f[2]), kt = parse<T>(r.f[3]);
    chain_scaling<T> s;
    s.d = parse<T>(r.f[4]);
    s.d_f = parse<T>(r.f[5]);
    s.d_1 = parse<T>(r.f[6]);
    s.c_q = parse<T>(r.f[7]);
    s.c_N = parse<T>(r.f[8]);
    s.c_kn = parse<T>(r.f[9]);
    s.c_kt = parse<T>(r.f[10]);
    const chain_properties<T> c = chain_properties_at(s, phi, D, kn, kt);
    const long double L = std::fabs(std::log((long double)phi)) / ((long double)s.d - s.d_f);
    const long double tq = 8 + 3 * L, tN = 8 + 3 * s.d_1 * L + 3 * s.d_1 * std::fabs(std::log((long double)s.c_q)),
                      tk = 8 + 3 * (2 + s.d_1) * L;
    CHECK(ulps(c.q, parse_ref(r.f[11])) <= tq);
    CHECK(ulps(c.N_c, parse_ref(r.f[12])) <= tN);
    CHECK(ulps(c.n_c, parse_ref(r.f[13])) <= tN + 6);
    CHECK(ulps(c.k_n, parse_ref(r.f[14])) <= tN);
    CHECK(ulps(c.k_t, parse_ref(r.f[15])) <= tk);
  }
}

TEST_CASE_TEMPLATE("theory::chain_scaling: n_c N_c = phi / (pi D^3 / 6) and the stated exponents", T, double,
                   long double) {
  chain_scaling<T> s;
  s.d_1 = T(1.3);
  s.c_q = T(1.4);
  s.c_N = T(0.7);
  const T D = T(2);
  for (T phi : {T(1e-6), T(0.05), T(0.3), T(0.9)}) {
    const long double volume = 3.14159265358979323846264338327950288L * D * D * D / 6;
    CHECK(ulps(T(chain_number_density(s, phi, D) * chain_particle_number(s, phi)), (long double)phi / volume) <= 8);
    // log-log slopes by central differences in long double (h = 1e-4: truncation ~1e-9 relative)
    const long double nu = 1.0L / ((long double)s.d - s.d_f), h = 1e-4L;
    auto slope = [&](auto f) {
      return (std::log((long double)f(T(phi * std::exp(h)))) - std::log((long double)f(T(phi * std::exp(-h))))) /
             (std::log((long double)T(phi * std::exp(h))) - std::log((long double)T(phi * std::exp(-h))));
    };
    const long double tol = std::is_same_v<T, double> ? 1e-9L : 1e-9L;  // truncation and the rounding of phi e^h
    CHECK(std::fabs(slope([&](T x) { return chain_length(s, x, D); }) + nu) <= tol * 10);
    CHECK(std::fabs(slope([&](T x) { return chain_particle_number(s, x); }) + nu * s.d_1) <= tol * 10);
    CHECK(std::fabs(slope([&](T x) { return chain_normal_stiffness(s, x, T(1)); }) - nu * s.d_1) <= tol * 10);
    CHECK(std::fabs(slope([&](T x) { return chain_tangential_stiffness(s, x, T(1)); }) - nu * (2 + s.d_1)) <= tol * 10);
  }
}

TEST_CASE("theory::chain_scaling: invalid input names function, parameter and value") {
  chain_scaling<double> s;
  s.d_f = 3;
  CHECK(message_of([&] { chain_length(s, 0.2, 1.0); }) == "gelmech::theory::chain_length: d_f = 3 must be finite and < d = 3");
  s = {};
  CHECK(message_of([&] { chain_length(s, 1.0, 1.0); }) == "gelmech::theory::chain_length: phi = 1 must lie in (0, 1)");
  CHECK(message_of([&] { chain_number_density(s, 0.0, 1.0); }) ==
        "gelmech::theory::chain_number_density: phi = 0 must lie in (0, 1)");
  CHECK(message_of([&] { chain_normal_stiffness(s, std::nan(""), 1.0); }) ==
        "gelmech::theory::chain_normal_stiffness: phi = nan must lie in (0, 1)");
  CHECK(message_of([&] { chain_tangential_stiffness(s, 0.2, -1.0); }) ==
        "gelmech::theory::chain_tangential_stiffness: k_t = -1 must be finite and > 0");
  s.d_1 = -1;
  CHECK(message_of([&] { chain_particle_number(s, 0.2); }) ==
        "gelmech::theory::chain_particle_number: d_1 = -1 must be finite and > 0");
}
