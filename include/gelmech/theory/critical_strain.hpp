// The critical strain of Eq. (15): below e_c the quadratic (14) has no real root and no contact slides.
// Written as e_c = 2 mu F0 (mubar + hypot(mubar, 1)) / (k_t L), i.e. 4 mu F0 (mubar + hypot(mubar,1)) / (k_t D)
// at particle level, instead of the printed 4 mu F0 / (k_t D (sqrt(mubar^2+1) - mubar)), which cancels as
// mubar -> infinity (the two are equal: (h - mubar)(h + mubar) = 1 with h = hypot(mubar, 1)). Evaluated in
// double-word arithmetic so that e_o - e_c can be formed exactly near the double root (sliding_band.hpp).
#pragma once

#include <cmath>
#include <limits>

#include "gelmech/theory/contact.hpp"
#include "gelmech/theory/detail/double_word.hpp"

namespace gelmech::theory {

namespace detail {
/// Eq. (15) on validated parameters, in double-word arithmetic: e_c to ~eps^2 as hi + lo, so that callers can form
/// e_o - e_c without the rounding error of e_c (which near the double root of Eq. 14 would be amplified by
/// kappa = e_c/(e_o - e_c)). hypot(mubar, 1) = sqrt(mubar^2 + 1), or mubar + 1/(2 mubar) once mubar > 1/eps (the
/// next term is below eps^2 mubar), which also keeps mubar^2 from overflowing.
template <class Real>
dword<Real> critical_strain_dw(const contact_params<Real>& p) {
  const dword<Real> mubar = dw_div(two_prod(p.mu, p.k_n), dw(p.k_t));
  const dword<Real> h = (mubar.hi > Real(1) / std::numeric_limits<Real>::epsilon())
                            ? dw_add(mubar, dw(Real(0.5) / mubar.hi))
                            : dw_sqrt(dw_add(dw_mul(mubar, mubar), dw(Real(1))));
  const dword<Real> g = dw_add(mubar, h);
  const dword<Real> pre = dw_div(two_prod(Real(2) * p.mu, p.F0), two_prod(p.k_t, p.lever));
  return dw_mul(pre, g);
}
}  // namespace detail

/// Eq. (15): e_c = 2 mu F0 (mubar + hypot(mubar, 1)) / (k_t L) [-]. e_c = 0 when F0 = 0 or mu = 0.
/// Error: <= 0.5 ulp + O(eps^2) (double-word evaluation, rounded once); see docs/theory.md.
template <class Real>
Real critical_strain(const contact_params<Real>& p) {
  validate("gelmech::theory::critical_strain", p);
  return detail::critical_strain_dw(p).hi;
}

}  // namespace gelmech::theory
