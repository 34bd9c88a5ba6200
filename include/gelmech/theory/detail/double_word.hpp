// Internals of gelmech::theory: double-word ("double-double") arithmetic in Real, via fma. Used to carry e_c of
// Eq. (15) to ~eps^2, so that e_o - e_c near the double root of Eq. (14) is formed without cancellation of the
// rounding error in e_c (the factor (e_o - e_c) of the discriminant is then accurate to a few ulps for any kappa).
// Algorithms: Dekker/Knuth two-sum and fma two-product; Joldes, Muller, Popescu, "Tight and rigorous error bounds for
// basic building blocks of double-word arithmetic" (ACM TOMS 2017) for the products, quotients and square root.
// Needs IEEE evaluation of +, -, *: do not compile with -ffast-math (it lets the compiler cancel two_sum's terms).
#pragma once

#include <cmath>

namespace gelmech::theory::detail {

template <class Real>
struct dword {
  Real hi;  ///< the value rounded to Real
  Real lo;  ///< the rest, |lo| <= ulp(hi)/2
  Real value() const { return hi + lo; }
};

template <class Real>
dword<Real> two_sum(Real a, Real b) {
  const Real s = a + b;
  const Real bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

template <class Real>
dword<Real> fast_two_sum(Real a, Real b) {  // |a| >= |b|
  const Real s = a + b;
  return {s, b - (s - a)};
}

template <class Real>
dword<Real> two_prod(Real a, Real b) {
  using std::fma;
  const Real p = a * b;
  return {p, fma(a, b, -p)};
}

template <class Real>
dword<Real> dw_add(const dword<Real>& x, const dword<Real>& y) {  // relative error <= 3 eps^2 (x, y same sign)
  const dword<Real> s = two_sum(x.hi, y.hi);
  return fast_two_sum(s.hi, s.lo + (x.lo + y.lo));
}

template <class Real>
dword<Real> dw_mul(const dword<Real>& x, const dword<Real>& y) {  // relative error <= 5 eps^2
  using std::fma;
  const dword<Real> p = two_prod(x.hi, y.hi);
  const Real t = fma(x.hi, y.lo, x.lo * y.hi);
  return fast_two_sum(p.hi, p.lo + t);
}

template <class Real>
dword<Real> dw_div(const dword<Real>& x, const dword<Real>& y) {  // relative error <= 10 eps^2
  const Real q1 = x.hi / y.hi;
  const dword<Real> yq = dw_mul(y, dword<Real>{q1, Real(0)});
  const dword<Real> r = dw_add(x, dword<Real>{-yq.hi, -yq.lo});  // x - y q1: the cancellation is the point
  return fast_two_sum(q1, r.hi / y.hi);
}

template <class Real>
dword<Real> dw_sqrt(const dword<Real>& x) {  // one Newton step from the Real root: relative error ~ 4 eps^2
  using std::sqrt;
  const Real s = sqrt(x.hi);
  const dword<Real> s2 = two_prod(s, s);
  const Real r = ((x.hi - s2.hi) - s2.lo + x.lo) / (Real(2) * s);
  return fast_two_sum(s, r);
}

template <class Real>
dword<Real> dw(Real x) {
  return {x, Real(0)};
}

}  // namespace gelmech::theory::detail
