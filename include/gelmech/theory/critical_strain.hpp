// The critical strain of Eq. (15): below e_c the quadratic (14) has no real root and no contact slides.
// Written as e_c = 2 mu F0 (mubar + hypot(mubar, 1)) / (k_t L), i.e. 4 mu F0 (mubar + hypot(mubar,1)) / (k_t D)
// at particle level, instead of the printed 4 mu F0 / (k_t D (sqrt(mubar^2+1) - mubar)), which cancels as
// mubar -> infinity (the two are equal: (h - mubar)(h + mubar) = 1 with h = hypot(mubar, 1)).
#pragma once

#include <cmath>

#include "gelmech/theory/contact.hpp"

namespace gelmech::theory {

namespace detail {
// Eq. (15) on validated parameters; mubar passed in so callers that have it do not recompute it.
template <class Real>
Real critical_strain_unchecked(const contact_params<Real>& p, Real mubar) {
  using std::hypot;
  return (Real(2) * p.mu * p.F0 / (p.k_t * p.lever)) * (mubar + hypot(mubar, Real(1)));
}
}  // namespace detail

/// Eq. (15): e_c = 2 mu F0 (mubar + hypot(mubar, 1)) / (k_t L) [-]. e_c = 0 when F0 = 0 or mu = 0.
/// Error: <= 5 ulps (6 roundings, hypot within 1 ulp); see docs/theory.md.
template <class Real>
Real critical_strain(const contact_params<Real>& p) {
  validate("gelmech::theory::critical_strain", p);
  return detail::critical_strain_unchecked(p, p.mu * p.k_n / p.k_t);
}

}  // namespace gelmech::theory
