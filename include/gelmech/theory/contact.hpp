// The parameters of one frictional, attractive contact as the theory sees it (Eq. 11-13): Hookean normal and
// tangential springs, Coulomb friction on the normal force plus the attraction F0, and the lever L that turns
// the macroscopic strain into contact displacement (D/2 for particles, q for chains).
#pragma once

#include <cmath>
#include <limits>

#include "gelmech/theory/detail/math.hpp"

namespace gelmech::theory {

template <class Real>
struct contact_params {
  static constexpr Real unset = std::numeric_limits<Real>::quiet_NaN();  // unset fields fail validation
  Real k_n = unset;    ///< normal stiffness k_n (Eq. 11) [force/length], > 0
  Real k_t = unset;    ///< tangential stiffness k_t (Eq. 12) [force/length], > 0
  Real mu = unset;     ///< sliding friction coefficient mu (Eq. 13) [-], >= 0
  Real F0 = unset;     ///< attraction while in contact F0 (Eq. 13) [force], >= 0
  Real lever = unset;  ///< L in u_i = L e_ij n_j [length], > 0: D/2 (Eq. 5) or q (chain level, Eq. 17)
};

/// A particle-level contact: lever D/2, as in Eq. (5)-(15).
template <class Real>
contact_params<Real> particle_contact(Real k_n, Real k_t, Real mu, Real F0, Real D) {
  require_positive("gelmech::theory::particle_contact", "D", D);
  return {k_n, k_t, mu, F0, D / Real(2)};
}

/// Throws gelmech::invalid_argument "<where>: <field> = <value> must be ..." for the first bad field.
template <class Real>
void validate(const char* where, const contact_params<Real>& p) {
  detail::check_real<Real>();
  require_positive(where, "k_n", p.k_n);
  require_positive(where, "k_t", p.k_t);
  require_nonnegative(where, "mu", p.mu);
  require_nonnegative(where, "F0", p.F0);
  require_positive(where, "lever", p.lever);
}

/// mubar = mu k_n / k_t (Eq. 13).
template <class Real>
Real mu_bar(const contact_params<Real>& p) {
  validate("gelmech::theory::mu_bar", p);
  return p.mu * p.k_n / p.k_t;
}

}  // namespace gelmech::theory
