// theory: the GSL quadrature backend (QAG, QAGS) against the closed form of Eq. (17)-(20), its double-only
// behaviour for float and long double, and its error reporting (no abort through GSL's default handler).
#include <doctest/doctest.h>

#include <cmath>

#include "gelmech/theory.hpp"
#include "support.hpp"

using namespace gelmech::theory;

namespace {
template <class T>
stress_params<T> table_one() {
  stress_params<T> p;
  p.k_n = T(1);
  p.k_t = T(1);
  p.mu = T(0.5);
  p.F0 = T(0.005);
  p.q = T(0.5);
  p.n_c = T(1);
  p.z_c = T(4);
  p.alpha = T(0.5);
  p.mu_r = T(0.3);
  p.m = 2;
  return p;
}
}  // namespace

TEST_CASE_TEMPLATE("theory::gsl: QAG and QAGS agree with the closed form", T, float, double, long double) {
  const stress_params<T> p = table_one<T>();
  const T ec = critical_strain(rolling_contact(p));
  for (double tol : {1e-6, 1e-10, 1e-14}) {
    for (T factor : {T(0.5), T(1.01), T(3), T(1e4)}) {
      const T e_o = factor * ec;
      // the GSL route computes in double: its error is tol plus double rounding (64 DBL_EPSILON), then one
      // rounding to T; the closed form in T adds its 32 ulps of T
      const long double closed = sigma33(p, e_o);
      const long double allowed = 4 * tol + 64 * 2.2e-16 + 40 * theory_test::eps_of<T>();
      const quadrature_result<T> a = sigma33_quadrature(p, e_o, gsl_qag_integrator{tol});
      const quadrature_result<T> b = sigma33_quadrature(p, e_o, gsl_qags_integrator{tol});
      CHECK(a.converged);
      CHECK(b.converged);
      CHECK(std::fabs(a.value - closed) / closed <= allowed);
      CHECK(std::fabs(b.value - closed) / closed <= allowed);
      CHECK(a.pieces == b.pieces);
      CHECK(a.evaluations > 0);
    }
  }
}

TEST_CASE("theory::gsl: long double gets double accuracy, not long double's") {
  const stress_params<long double> p = table_one<long double>();
  const long double e_o = 3 * critical_strain(sliding_contact(p));
  const long double closed = sigma33(p, e_o);
  const quadrature_result<long double> g = sigma33_quadrature(p, e_o, gsl_qag_integrator{1e-30});  // clamped
  CHECK(g.converged);
  const long double rel = std::fabs(g.value - closed) / closed;
  CHECK(rel <= 1e-13L);                            // ~ double precision
  CHECK(detail::gsl_rel_tolerance(1e-30) == 50 * DBL_EPSILON);
}

TEST_CASE("theory::gsl: failure is reported in the result, not by aborting") {
  const stress_params<double> p = table_one<double>();
  gsl_qag_integrator g{1e-14};
  g.limit = 1;  // one subinterval cannot reach 1e-14 on a piece of length ~1
  g.key = GSL_INTEG_GAUSS15;
  const quadrature_result<double> r = sigma33_quadrature(p, 0.1, g);
  CHECK_FALSE(r.converged);
  CHECK(std::isfinite(r.value));
  // and GSL's own handler is restored afterwards
  gsl_error_handler_t* mine = +[](const char*, const char*, int, int) {};
  gsl_set_error_handler(mine);
  (void)sigma33_quadrature(p, 0.1, g);
  const bool restored = gsl_set_error_handler_off() == mine;
  CHECK(restored);
  gsl_set_error_handler(nullptr);
  CHECK(theory_test::message_of([&] { sigma33_quadrature(p, 0.1, gsl_qag_integrator{-1}); }) ==
        "gelmech::theory::gsl_qag_integrator: tolerance = -1 must be finite and > 0");
}
