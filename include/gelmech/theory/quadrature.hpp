// Numerical quadrature of the stress integrand of Eq. (17) as defined (no closed form used), with Boost.Math
// backends (adaptive Gauss-Kronrod, tanh-sinh). The integrand has kinks at the band edges (Eq. 14), so the
// integral is split there and every piece is smooth. The GSL backend lives in gsl_quadrature.hpp (gelmech::gsl).
#pragma once

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "gelmech/theory/detail/math.hpp"
#include "gelmech/theory/stress.hpp"

namespace gelmech::theory {

/// What an integration returns.
template <class Real>
struct quadrature_result {
  Real value = 0;                ///< the integral
  Real error = 0;                ///< the backend's error estimate (absolute), summed over the pieces
  Real l1 = 0;                   ///< integral of |f|, the scale the relative tolerance refers to
  std::size_t evaluations = 0;   ///< integrand evaluations
  std::size_t pieces = 0;        ///< sub-intervals integrated separately (split at the kinks)
  bool converged = true;         ///< every piece met its tolerance (error <= tol * l1)
};

namespace detail {
template <class Real>
void check_tolerance(const char* where, Real tol) {
  require_positive(where, "tolerance", tol);
}
}  // namespace detail

/// Globally adaptive Gauss-Kronrod (QUADPACK's QAG strategy) on Boost.Math's (Points)-point Gauss-Kronrod rule
/// (Points = 15, 21, 31, 41, 51 or 61): the sub-interval with the largest error estimate |K - G| is bisected until
/// the summed estimate is <= tolerance * |integral| or max_intervals is reached.
///
/// Boost 1.74's own adaptive driver is not used: it compares each sub-interval's |K - G| on [-1, 1] without the
/// interval's half-width, so on short intervals it over-estimates errors by 2/(b - a), and below a depth of
/// log2(tol / 2 eps) its 2 eps |K| error floor alone forces bisection to max_depth (observed: 2^20 pieces for
/// [0, 1e-6] at tol 1e-17 in long double). Boost's rule is applied here to each interval mapped onto [-1, 1].
template <class Real, unsigned Points = 15>
struct gauss_kronrod_integrator {
  Real tolerance = std::sqrt(std::numeric_limits<Real>::epsilon());  ///< relative to |integral|
  std::size_t max_intervals = 200;                                   ///< bisections allowed per piece

  template <class F>
  quadrature_result<Real> integrate(const F& f, Real a, Real b) const {
    detail::check_tolerance("gelmech::theory::gauss_kronrod_integrator", tolerance);
    using std::abs;
    quadrature_result<Real> r;
    struct interval {
      Real a, b, value, error, l1;
    };
    auto rule = [&](Real lo, Real hi) {
      const Real mid = lo / Real(2) + hi / Real(2), half = hi / Real(2) - lo / Real(2);
      auto mapped = [&](Real x) {
        ++r.evaluations;
        return half * f(mid + half * x);
      };
      Real err = 0, l1 = 0;
      const Real v = boost::math::quadrature::gauss_kronrod<Real, Points>::integrate(mapped, Real(-1), Real(1), 0,
                                                                                     tolerance, &err, &l1);
      return interval{lo, hi, v, err, l1};
    };
    auto by_error = [](const interval& x, const interval& y) { return x.error < y.error; };
    std::vector<interval> heap{rule(a, b)};
    Real value = heap[0].value, error = heap[0].error;
    while (error > tolerance * abs(value) && heap.size() < max_intervals) {
      std::pop_heap(heap.begin(), heap.end(), by_error);
      const interval worst = heap.back();
      heap.pop_back();
      const Real m = worst.a / Real(2) + worst.b / Real(2);
      if (!(m > worst.a && m < worst.b)) {  // cannot bisect further in Real
        heap.push_back(worst);
        std::push_heap(heap.begin(), heap.end(), by_error);
        break;
      }
      for (const interval& child : {rule(worst.a, m), rule(m, worst.b)}) {
        heap.push_back(child);
        std::push_heap(heap.begin(), heap.end(), by_error);
      }
      value = 0;
      error = 0;
      for (const interval& i : heap) {  // re-summed, not updated, so that rounding does not accumulate
        value += i.value;
        error += i.error;
      }
    }
    r.value = value;
    r.error = error;
    r.l1 = 0;
    for (const interval& i : heap) r.l1 += i.l1;
    r.pieces = 1;
    r.converged = error <= tolerance * abs(value) || error <= std::numeric_limits<Real>::min();
    return r;
  }
};

/// Boost.Math tanh-sinh (double-exponential), relative tolerance. Holds Boost's abscissa tables: build once, reuse.
template <class Real>
class tanh_sinh_integrator {
 public:
  explicit tanh_sinh_integrator(Real tolerance = std::sqrt(std::numeric_limits<Real>::epsilon()),
                                std::size_t max_refinements = 15)
      : tolerance_(tolerance), ts_(max_refinements) {
    detail::check_tolerance("gelmech::theory::tanh_sinh_integrator", tolerance);
  }
  Real tolerance() const { return tolerance_; }

  template <class F>
  quadrature_result<Real> integrate(const F& f, Real a, Real b) const {
    quadrature_result<Real> r;
    auto counted = [&](Real x) {
      ++r.evaluations;
      return f(x);
    };
    // Integrate on [-1, 1]: Boost 1.74 maps [a, b] with a guard band of one ulp of (a+b)/(b-a) at each end, which
    // for a short piece far from 0 (e.g. [theta_hi, pi/2] of width 1e-6 in float) exceeds its abscissa spacing and
    // trips its internal assertion (debug builds) or drops nodes (release builds).
    const Real mid = a / Real(2) + b / Real(2), half = b / Real(2) - a / Real(2);
    auto mapped = [&](Real x) { return half * counted(mid + half * x); };
    Real err = 0, l1 = 0;
    std::size_t levels = 0;
    r.value = ts_.integrate(mapped, Real(-1), Real(1), tolerance_, &err, &l1, &levels);
    r.error = err;
    r.l1 = l1;
    r.pieces = 1;
    r.converged = err <= tolerance_ * l1 || err <= std::numeric_limits<Real>::min();
    return r;
  }

 private:
  Real tolerance_;
  mutable boost::math::quadrature::tanh_sinh<Real> ts_;  // mutable: Boost 1.74 defines integrate(f, a, b) non-const
};

/// Integrates f over [x_0, x_n] as the sum over the pieces [x_i, x_{i+1}] of the sorted breakpoints.
template <class Real, class F, class Integrator>
quadrature_result<Real> integrate_piecewise(const F& f, const std::vector<Real>& breakpoints,
                                            const Integrator& integrator) {
  quadrature_result<Real> total;
  total.pieces = 0;
  for (std::size_t i = 0; i + 1 < breakpoints.size(); ++i) {
    const Real a = breakpoints[i], b = breakpoints[i + 1];
    if (!(b > a)) continue;
    const quadrature_result<Real> r = integrator.integrate(f, a, b);
    total.value += r.value;
    total.error += r.error;
    total.l1 += r.l1;
    total.evaluations += r.evaluations;
    total.pieces += 1;
    total.converged = total.converged && r.converged;
  }
  return total;
}

/// sigma_33 (Eq. 17) by quadrature of its defining integrand, split at the band edges.
template <class Real, class Integrator>
quadrature_result<Real> sigma33_quadrature(const stress_params<Real>& p, Real e_o, const Integrator& integrator) {
  const sigma33_integrand<Real> f(p, e_o);
  return integrate_piecewise(f, f.breakpoints(), integrator);
}

}  // namespace gelmech::theory
