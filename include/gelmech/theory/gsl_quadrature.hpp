// GSL backend for the quadrature of Eq. (17): QAG (adaptive Gauss-Kronrod) and QAGS (with epsilon-algorithm
// extrapolation). Header-only, usable only through the CMake target gelmech::gsl, which links GSL and defines
// GELMECH_HAVE_GSL. GSL is double-only: integrands are called at double abscissae rounded to Real, and
// sigma33_quadrature with a GSL integrator computes the whole stress in double and rounds the result to Real
// (float gets better than float accuracy; long double gets double accuracy, ~1e-16, not long double's).
#pragma once

#if !defined(GELMECH_HAVE_GSL)
#error "gelmech/theory/gsl_quadrature.hpp needs GSL: link the CMake target gelmech::gsl (it defines GELMECH_HAVE_GSL)"
#endif

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <algorithm>
#include <cfloat>
#include <cstddef>
#include <memory>
#include <string>

#include "gelmech/core/error.hpp"
#include "gelmech/theory/quadrature.hpp"

namespace gelmech::theory {

namespace detail {

template <class Real, class F>
struct gsl_closure {
  const F* f;
  std::size_t evaluations;
  static double call(double x, void* self) {
    auto* c = static_cast<gsl_closure*>(self);
    ++c->evaluations;
    return static_cast<double>((*c->f)(static_cast<Real>(x)));
  }
};

/// Turns GSL's abort-on-error handler off for one call and restores the caller's handler afterwards
/// (GSL's handler is process-global: do not run GSL integrations concurrently with code that changes it).
class gsl_handler_guard {
 public:
  gsl_handler_guard() : old_(gsl_set_error_handler_off()) {}
  ~gsl_handler_guard() { gsl_set_error_handler(old_); }
  gsl_handler_guard(const gsl_handler_guard&) = delete;
  gsl_handler_guard& operator=(const gsl_handler_guard&) = delete;

 private:
  gsl_error_handler_t* old_;
};

struct gsl_workspace_deleter {
  void operator()(gsl_integration_workspace* w) const { gsl_integration_workspace_free(w); }
};

/// GSL refuses epsrel < 50 DBL_EPSILON when epsabs = 0; tighter requests are clamped to it.
inline double gsl_rel_tolerance(double tol) { return std::max(tol, 50 * DBL_EPSILON); }

template <class Real, class F, class Call>
quadrature_result<Real> gsl_integrate(const char* where, const F& f, Real a, Real b, double tol, std::size_t limit,
                                      Call call) {
  require_positive(where, "tolerance", tol);
  if (limit == 0) throw_invalid_argument(where, "limit", limit, "must be > 0");
  std::unique_ptr<gsl_integration_workspace, gsl_workspace_deleter> w(gsl_integration_workspace_alloc(limit));
  if (!w) throw gelmech::runtime_error(std::string(where) + ": gsl_integration_workspace_alloc failed");
  gsl_closure<Real, F> closure{&f, 0};
  gsl_function gf;
  gf.function = &gsl_closure<Real, F>::call;
  gf.params = &closure;
  double value = 0, abserr = 0;
  int status = 0;
  {
    gsl_handler_guard guard;
    status = call(&gf, static_cast<double>(a), static_cast<double>(b), gsl_rel_tolerance(tol), limit, w.get(), &value,
                  &abserr);
  }
  quadrature_result<Real> r;
  r.value = static_cast<Real>(value);
  r.error = static_cast<Real>(abserr);
  r.l1 = static_cast<Real>(std::abs(value));
  r.evaluations = closure.evaluations;
  r.pieces = 1;
  r.converged = (status == GSL_SUCCESS);
  return r;
}

}  // namespace detail

/// GSL QAG: adaptive Gauss-Kronrod with the rule `key` (GSL_INTEG_GAUSS15 ... GSL_INTEG_GAUSS61).
struct gsl_qag_integrator {
  double tolerance = 1e-10;  ///< relative; clamped to >= 50 DBL_EPSILON (GSL's limit)
  std::size_t limit = 1000;  ///< maximum number of subintervals
  int key = GSL_INTEG_GAUSS21;

  template <class Real, class F>
  quadrature_result<Real> integrate(const F& f, Real a, Real b) const {
    const int k = key;
    return detail::gsl_integrate<Real>("gelmech::theory::gsl_qag_integrator", f, a, b, tolerance, limit,
                                       [k](const gsl_function* g, double lo, double hi, double rel, std::size_t lim,
                                           gsl_integration_workspace* ws, double* v, double* e) {
                                         return gsl_integration_qag(g, lo, hi, 0.0, rel, lim, k, ws, v, e);
                                       });
  }
};

/// GSL QAGS: adaptive 21-point Gauss-Kronrod with Wynn's epsilon extrapolation (for endpoint singularities).
struct gsl_qags_integrator {
  double tolerance = 1e-10;  ///< relative; clamped to >= 50 DBL_EPSILON (GSL's limit)
  std::size_t limit = 1000;  ///< maximum number of subintervals

  template <class Real, class F>
  quadrature_result<Real> integrate(const F& f, Real a, Real b) const {
    return detail::gsl_integrate<Real>("gelmech::theory::gsl_qags_integrator", f, a, b, tolerance, limit,
                                       [](const gsl_function* g, double lo, double hi, double rel, std::size_t lim,
                                          gsl_integration_workspace* ws, double* v, double* e) {
                                         return gsl_integration_qags(g, lo, hi, 0.0, rel, lim, ws, v, e);
                                       });
  }
};

namespace detail {
template <class To, class From>
stress_params<To> convert(const stress_params<From>& p) {
  stress_params<To> q;
  q.k_n = static_cast<To>(p.k_n);
  q.k_t = static_cast<To>(p.k_t);
  q.mu = static_cast<To>(p.mu);
  q.F0 = static_cast<To>(p.F0);
  q.q = static_cast<To>(p.q);
  q.n_c = static_cast<To>(p.n_c);
  q.z_c = static_cast<To>(p.z_c);
  q.alpha = static_cast<To>(p.alpha);
  q.m = p.m;
  q.mu_r = static_cast<To>(p.mu_r);
  q.kr_ratio = static_cast<To>(p.kr_ratio);
  q.band = p.band;
  q.slip = p.slip;
  if (p.criterion) {
    const contact_params<From>& c = *p.criterion;
    q.criterion = contact_params<To>{static_cast<To>(c.k_n), static_cast<To>(c.k_t), static_cast<To>(c.mu),
                                     static_cast<To>(c.F0), static_cast<To>(c.lever)};
  }
  return q;
}

template <class Real, class Integrator>
quadrature_result<Real> gsl_sigma33(const stress_params<Real>& p, Real e_o, const Integrator& integrator) {
  validate("gelmech::theory::sigma33_quadrature", p);
  const stress_params<double> pd = convert<double>(p);
  const sigma33_integrand<double> f(pd, static_cast<double>(e_o));
  const quadrature_result<double> rd = integrate_piecewise(f, f.breakpoints(), integrator);
  quadrature_result<Real> r;
  r.value = static_cast<Real>(rd.value);
  r.error = static_cast<Real>(rd.error);
  r.l1 = static_cast<Real>(rd.l1);
  r.evaluations = rd.evaluations;
  r.pieces = rd.pieces;
  r.converged = rd.converged;
  return r;
}
}  // namespace detail

/// sigma_33 (Eq. 17) by GSL QAG, computed in double whatever Real is (see the header comment).
template <class Real>
quadrature_result<Real> sigma33_quadrature(const stress_params<Real>& p, Real e_o, const gsl_qag_integrator& g) {
  return detail::gsl_sigma33(p, e_o, g);
}

/// sigma_33 (Eq. 17) by GSL QAGS, computed in double whatever Real is.
template <class Real>
quadrature_result<Real> sigma33_quadrature(const stress_params<Real>& p, Real e_o, const gsl_qags_integrator& g) {
  return detail::gsl_sigma33(p, e_o, g);
}

}  // namespace gelmech::theory
