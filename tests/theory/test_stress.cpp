// theory: the orientation-averaged stress, Eq. (17)-(20). Closed form against mpmath quadrature of the literal
// vector integrand (reference.txt) and against Boost quadrature (Gauss-Kronrod, tanh-sinh) of the library's own
// transcription of the integrand, over strain sweeps that move the band edges across the whole range of angles.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "gelmech/theory/quadrature.hpp"
#include "gelmech/theory/stress.hpp"
#include "support.hpp"

using namespace gelmech::theory;
using theory_test::message_of;
using theory_test::parse;
using theory_test::parse_ref;
using theory_test::ulps;

namespace {
template <class T>
stress_params<T> table_one() {  // Table I at particle level, with K = q n_c z_c alpha = 1
  stress_params<T> p;
  p.k_n = T(1);
  p.k_t = T(1);
  p.mu = T(0.5);
  p.F0 = T(0.005);
  p.q = T(0.5);
  p.n_c = T(1);
  p.z_c = T(4);
  p.alpha = T(0.5);
  p.mu_r = T(0.5);
  return p;
}

template <class T>
stress_params<T> params_from(const theory_test::row& r) {
  stress_params<T> p;
  p.k_n = parse<T>(r.f[0]);
  p.k_t = parse<T>(r.f[1]);
  p.mu = parse<T>(r.f[2]);
  p.F0 = parse<T>(r.f[3]);
  p.q = parse<T>(r.f[4]);
  p.n_c = parse<T>(r.f[5]);
  p.z_c = parse<T>(r.f[6]);
  p.alpha = parse<T>(r.f[7]);
  p.m = std::stoi(r.f[8]);
  p.mu_r = parse<T>(r.f[9]);
  p.kr_ratio = parse<T>(r.f[10]);
  p.band = r.f[11] == "exact" ? band_model::exact : band_model::paper_single_angle;
  p.slip = r.f[12] == "coulomb" ? slip_law::coulomb : slip_law::seed_eq19;
  if (r.f[13] != "-") p.criterion = contact_params<T>{parse<T>(r.f[13]), parse<T>(r.f[14]), p.mu, p.F0, parse<T>(r.f[15])};
  return p;
}
}  // namespace

// Bound (docs/theory.md): the terms are sums of positive parts, each a product of a one-sided or Gauss form
// (<= 24 ulps) with 3-5 roundings of the prefactors -> 32 ulps. The band edges carry <= 12 ulps (test_sliding.cpp),
// which where the force is continuous at the edges (Coulomb with the chains' own criterion) enter only to second
// order. Where it jumps (slip_law::seed_eq19, an external criterion) an edge error dtheta moves sigma by
// jump x dtheta: with jump/sigma <= ~2 for these rows, 64 ulps.
TEST_CASE_TEMPLATE("theory::sigma33: closed form against mpmath quadrature of Eq. (17)", T, float, double, long double) {
  long double worst = 0, worst_coulomb = 0;
  for (const auto& r : theory_test::reference_rows<T>("sigma")) {
    const stress_params<T> p = params_from<T>(r);
    const T e_o = parse<T>(r.f[16]);
    const T ec = onset_strain(p);
    const long double kappa = (e_o > ec && ec > 0) ? (long double)ec / ((long double)e_o - ec) : 0;
    const bool jumps = p.slip == slip_law::seed_eq19 || p.criterion.has_value();
    const long double tol = jumps ? 64 : 32;
    (void)kappa;
    const long double err = ulps(sigma33(p, e_o), parse_ref(r.f[17]));
    if (!jumps) worst_coulomb = std::max(worst_coulomb, err);
    CHECK_MESSAGE(err <= tol, "row e_o/e_c = " << double(e_o / ec) << " m " << p.m << " " << r.f[11] << " " << r.f[12]
                                              << " mubar " << double(p.mu * p.k_n / p.k_t) << ": " << double(err) << " ulps");
    CHECK(ulps(sigma33_elastic(p, e_o), parse_ref(r.f[18])) <= 8);  // 6 roundings of positive terms
    worst = std::max(worst, err);
  }
  MESSAGE(theory_test::type_name<T>() << ": worst sigma33 error " << double(worst)
                                       << " ulps (continuous force: coulomb, own criterion: " << double(worst_coulomb) << ")");
}

// Closed form vs adaptive quadrature of the defining integrand (split at the band edges) for a grid of models and
// strains from 0.3 e_c to 1e6 e_c (band edges from the double root near pi/4 + atan(mubar)/2 out to atan(mubar)
// and pi/2). The quadrature is asked for tol; Boost's estimate is conservative for these smooth pieces, so
// 4 tol + the closed form's own 64 eps bounds the difference.
TEST_CASE_TEMPLATE("theory::sigma33: closed form against Boost quadrature (Gauss-Kronrod and tanh-sinh)", T, float,
                   double, long double) {
  const T eps = std::numeric_limits<T>::epsilon();
  const T tol = std::is_same_v<T, float> ? T(1e-6) : std::is_same_v<T, double> ? T(1e-13) : T(1e-16);
  const gauss_kronrod_integrator<T, 31> gk{tol, 200};
  const tanh_sinh_integrator<T> ts(tol);
  long double worst = 0;
  for (T mubar_t : {T(1e-6), T(0.05), T(0.5), T(2), T(1e3)}) {
    for (int variant = 0; variant < 8; ++variant) {
      stress_params<T> p = table_one<T>();
      p.k_t = T(0.5) / mubar_t;
      if (variant == 1) p.m = 2;
      if (variant == 2) { p.m = 2; p.mu_r = T(0.3); p.kr_ratio = T(0.5); }
      if (variant == 3) p.band = band_model::paper_single_angle;
      if (variant == 4) p.slip = slip_law::seed_eq19;
      if (variant == 5) { p.slip = slip_law::seed_eq19; p.m = 2; p.band = band_model::paper_single_angle; }
      if (variant == 6) p.criterion = contact_params<T>{T(1), T(0.3), p.mu, p.F0, T(0.25)};  // external criterion
      if (variant == 7) { p.criterion = contact_params<T>{T(2), T(1), p.mu, p.F0, T(0.5)}; p.m = 2; p.mu_r = T(0.2); }
      const T ec = onset_strain(p);
      for (T factor : {T(0.3), T(0.999), T(1.001), T(1.1), T(2), T(5), T(30), T(1e3), T(1e6)}) {
        const T e_o = factor * ec;
        const T closed = sigma33(p, e_o);
        const quadrature_result<T> q1 = sigma33_quadrature(p, e_o, gk);
        const quadrature_result<T> q2 = sigma33_quadrature(p, e_o, ts);
        // Eq. (19)'s force (and an external criterion's) jumps at the band edges, and the quadrature's breakpoints are the edges rounded to T
        // as angles (half an ulp of ~1, not of the distance to pi/2): that moves sigma by jump x ulp(edge)/2.
        T jump_term = 0;
        if (p.slip == slip_law::seed_eq19 || p.criterion) {
          const sigma33_integrand<T> f(p, e_o);
          for (T edge : f.breakpoints()) {
            if (edge == T(0) || edge == detail::half_pi<T>()) continue;
            const T d = T(4) * eps * edge;
            jump_term += std::abs(f(edge - d) - f(edge + d)) * eps * edge / closed;
          }
        }
        const T allowed = T(4) * tol + T(64) * eps + T(2) * jump_term;
        const T r1 = std::abs(q1.value - closed) / closed, r2 = std::abs(q2.value - closed) / closed;
        CHECK_MESSAGE(r1 <= allowed, "GK mubar " << double(mubar_t) << " variant " << variant << " e_o/e_c " << double(factor) << ": " << double(r1));
        CHECK_MESSAGE(r2 <= allowed, "TS mubar " << double(mubar_t) << " variant " << variant << " e_o/e_c " << double(factor) << ": " << double(r2));
        worst = std::max({worst, (long double)r1, (long double)r2});
      }
    }
  }
  MESSAGE(theory_test::type_name<T>() << ": worst |quadrature - closed|/closed " << double(worst) << " (tol " << double(tol) << ")");
}

TEST_CASE_TEMPLATE("theory::sigma33: quadrature is split at the kinks and reports its work", T, float, double,
                   long double) {
  stress_params<T> p = table_one<T>();
  p.m = 2;
  p.mu_r = T(0.3);
  const T e_o = T(3) * critical_strain(sliding_contact(p));
  const sigma33_integrand<T> f(p, e_o);
  CHECK(f.breakpoints().size() == 6);  // 0, two edges per spring, pi/2
  const gauss_kronrod_integrator<T> gk{T(100) * std::numeric_limits<T>::epsilon()};
  const quadrature_result<T> q = sigma33_quadrature(p, e_o, gk);
  CHECK(q.pieces == 5);
  CHECK(q.evaluations >= 5 * 15);  // at least one 15-point Kronrod rule per piece
  CHECK(q.converged);
  CHECK(q.error >= T(0));
  // Without the split, the kinks cost Gauss-Kronrod accuracy or work: same tolerance, more evaluations.
  const std::vector<T> whole{T(0), detail::half_pi<T>()};
  const quadrature_result<T> unsplit = integrate_piecewise(f, whole, gk);
  CHECK(unsplit.evaluations > 2 * q.evaluations);
}

TEST_CASE_TEMPLATE("theory::sigma33: below e_c the response is elastic, K q e_o (k_n/5 + 2 m k_t/15)", T, float, double,
                   long double) {
  for (int m : {1, 2}) {
    stress_params<T> p = table_one<T>();
    p.m = m;
    const T ec = critical_strain(sliding_contact(p));
    for (T factor : {T(0), T(0.2), T(0.99), T(1)}) {
      // at factor 1, e_o = e_c rounded to T may lie just above the true e_c: a band of width ~sqrt(eps) may open,
      // whose effect on sigma (~width^3) is below rounding, so only the value is checked there
      const stress_terms<T> t = sigma33_terms(p, factor * ec);
      if (factor < T(1)) {
        CHECK_FALSE(t.sliding);
        CHECK(t.tangential_slip == T(0));
      }
      const long double K = (long double)p.q * p.n_c * p.z_c * p.alpha;  // = 1 exactly
      const long double e_o = T(factor * ec);
      CHECK(ulps(t.total, K * p.q * e_o * (0.2L + 2.0L * m / 15)) <= 8);  // ~6 roundings of positive terms
    }
  }
}

// Near the double root the band has width w ~ sqrt(e_o - e_c) and the force deficit inside it is ~ w^2, so the
// stress deficit sigma_el - sigma ~ w^3 ~ (e_o - e_c)^(3/2): a physics check of the closed form near e_c^+.
TEST_CASE_TEMPLATE("theory::sigma33: the deficit below the elastic line grows as (e_o - e_c)^(3/2)", T, double,
                   long double) {
  const stress_params<T> p = table_one<T>();
  const T ec = critical_strain(sliding_contact(p));
  auto deficit = [&](T d) {
    const T e_o = ec * (T(1) + d);
    return (sigma33_elastic(p, e_o) - sigma33(p, e_o)) / sigma33_elastic(p, e_o);
  };
  for (T d : {T(1e-3), T(1e-4), T(1e-5)}) {
    const T ratio = deficit(d) / deficit(d / T(100));
    // ratio -> 100^(3/2) = 1000; the next term of the expansion is O(d) relative: 1 % at d = 1e-3
    CHECK(ratio == doctest::Approx(1000.0).epsilon(0.02));
  }
  CHECK(deficit(T(1e-9)) > T(0));
}

TEST_CASE_TEMPLATE("theory::sigma33: models relate as their definitions say", T, float, double, long double) {
  const T eps = std::numeric_limits<T>::epsilon();
  const stress_params<T> base = table_one<T>();
  const T ec = critical_strain(sliding_contact(base));
  for (T factor : {T(1.05), T(2), T(10), T(1e4)}) {
    const T e_o = factor * ec;
    const stress_terms<T> one = sigma33_terms(base, e_o);
    // m = 2 with mu_r = mu and k_r = k_t q^2: two identical springs, tangential terms double exactly
    stress_params<T> two = base;
    two.m = 2;
    const stress_terms<T> t2 = sigma33_terms(two, e_o);
    CHECK(t2.normal == one.normal);
    CHECK(ulps(t2.tangential_elastic, 2.0L * one.tangential_elastic) <= 2);
    CHECK(ulps(t2.tangential_slip, 2.0L * one.tangential_slip) <= 2);
    // Eq. (19) as printed drops mu F0 int_band sin^2 cos: the difference is exactly that term
    stress_params<T> seed = base;
    seed.slip = slip_law::seed_eq19;
    const sliding_band<T> b = sliding_band_at(sliding_contact(base), e_o);
    const long double dropped = (long double)base.q * base.n_c * base.z_c * base.alpha * base.mu * base.F0 *
                                int_sin2cos(b.theta_lo, b.theta_hi);
    const long double diff = (long double)one.total - sigma33(seed, e_o);
    CHECK(std::fabs(diff - dropped) <= 200 * eps * one.total);  // two totals of ~32 ulps each, plus the band edges
    // the paper's single angle treats theta > theta_hi as sliding although those contacts stick; there
    // mu (P + F0) > k_t s, so it over-estimates the stress
    stress_params<T> paper = base;
    paper.band = band_model::paper_single_angle;
    CHECK(sigma33(paper, e_o) >= one.total);
    if (factor <= T(10)) CHECK(sigma33(paper, e_o) > one.total);  // at 1e4 e_c the region theta > theta_hi is ~1e-4 wide
  }
}

TEST_CASE_TEMPLATE("theory::sigma33: increases with strain and tends to the F0 = 0 law as e_o -> infinity", T, float,
                   double, long double) {
  const stress_params<T> p = table_one<T>();
  const T ec = critical_strain(sliding_contact(p));
  T last = 0;
  for (int i = 0; i <= 60; ++i) {
    const T e_o = ec * T(std::pow(10.0, -1.0 + i / 10.0));
    const T s = sigma33(p, e_o);
    CHECK(s > last);
    last = s;
  }
  // a = mu F0/(k_t q e_o) -> 0: sigma/e_o approaches the attraction-free value with a relative gap O(a)
  stress_params<T> free = p;
  free.F0 = T(0);
  const T e_o = T(1e4) * ec;
  const T a = p.mu * p.F0 / (p.k_t * p.q * e_o);
  CHECK(std::abs(sigma33(p, e_o) / sigma33(free, e_o) - T(1)) <= T(10) * a);
}

TEST_CASE("theory::sigma33: invalid input names function, parameter and value") {
  stress_params<double> p = table_one<double>();
  CHECK(message_of([&] { sigma33(p, -0.01); }) == "gelmech::theory::sigma33: e_o = -0.01 must be finite and >= 0");
  p.alpha = 0;
  CHECK(message_of([&] { sigma33(p, 0.01); }) == "gelmech::theory::sigma33: alpha = 0 must be finite and > 0");
  p = table_one<double>();
  p.m = 0;
  CHECK(message_of([&] { sigma33(p, 0.01); }) ==
        "gelmech::theory::sigma33: m = 0 must be 1 (sliding only) or 2 (rolling and sliding)");
  p = table_one<double>();
  p.m = 2;
  p.mu_r = std::nan("");
  CHECK(message_of([&] { sigma33(p, 0.01); }) == "gelmech::theory::sigma33: mu_r = nan must be finite and >= 0");
  stress_params<float> unset;
  CHECK(message_of([&] { sigma33(unset, 0.01f); }) == "gelmech::theory::sigma33: k_n = nan must be finite and > 0");
  p = table_one<double>();
  CHECK(message_of([&] { sigma33_quadrature(p, 0.02, gauss_kronrod_integrator<double>{-1.0}); }) ==
        "gelmech::theory::gauss_kronrod_integrator: tolerance = -1 must be finite and > 0");
  CHECK(message_of([&] { tanh_sinh_integrator<double>(0.0); }) ==
        "gelmech::theory::tanh_sinh_integrator: tolerance = 0 must be finite and > 0");
}
