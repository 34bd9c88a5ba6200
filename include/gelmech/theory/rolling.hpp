// Rolling resistance, Eq. (16), with the epsd2 stiffness of Eq. (3) (k_r = k_t D^2/4 = k_t L^2) and the cap of
// Eq. (4). A contact rolls once k_r delta_theta > mu_r (k_n delta + F0) L with s = L delta_theta, i.e. once
// (k_r/L^2) s > mu_r (k_n delta + F0): the sliding criterion of Eq. (13) with k_t -> k_r/L^2 and mu -> mu_r.
// So rolling has its own band and its own critical strain; with m = 2 the network yields at whichever of the
// two critical strains is smaller (with mu_r = mu and k_r = k_t L^2 they coincide, as the seed notes).
#pragma once

#include <algorithm>
#include <cmath>

#include "gelmech/theory/contact.hpp"
#include "gelmech/theory/critical_strain.hpp"

namespace gelmech::theory {

template <class Real>
struct rolling_params {
  Real mu_r = Real(0.5);    ///< rolling friction coefficient mu_r (Eq. 4) [-], >= 0 (Table I: 0.5)
  Real kr_ratio = Real(1);  ///< k_r / (k_t L^2) [-], > 0; Eq. (3) (k_r = k_t D^2/4 at L = D/2) gives 1
};

template <class Real>
void validate(const char* where, const rolling_params<Real>& r) {
  require_nonnegative(where, "mu_r", r.mu_r);
  require_positive(where, "kr_ratio", r.kr_ratio);
}

/// k_r = kr_ratio k_t L^2 [force length] (Eq. 3 at kr_ratio = 1).
template <class Real>
Real rolling_stiffness(const contact_params<Real>& p, const rolling_params<Real>& r) {
  constexpr const char* where = "gelmech::theory::rolling_stiffness";
  validate(where, p);
  validate(where, r);
  return r.kr_ratio * p.k_t * p.lever * p.lever;
}

/// Eq. (16): theta^E = mu_r (k_n delta + F0) L / k_r [rad], the critical relative rotation at normal
/// displacement delta >= 0 (the seed writes T_r D / (2 k_r) with T_r = mu_r (k_n delta + F0), L = D/2).
template <class Real>
Real rolling_critical_angle(const contact_params<Real>& p, const rolling_params<Real>& r, Real delta) {
  constexpr const char* where = "gelmech::theory::rolling_critical_angle";
  validate(where, p);
  validate(where, r);
  require_nonnegative(where, "delta", delta);
  return r.mu_r * (p.k_n * delta + p.F0) / (r.kr_ratio * p.k_t * p.lever);
}

/// The rolling spring seen as a tangential spring: stiffness k_r/L^2 = kr_ratio k_t, friction mu_r.
/// Feeding it to sliding_band_at / critical_strain gives the rolling band and the rolling critical strain.
template <class Real>
contact_params<Real> rolling_as_sliding(const contact_params<Real>& p, const rolling_params<Real>& r) {
  constexpr const char* where = "gelmech::theory::rolling_as_sliding";
  validate(where, p);
  validate(where, r);
  return {p.k_n, r.kr_ratio * p.k_t, r.mu_r, p.F0, p.lever};
}

/// Rolling critical strain: Eq. (15) with mubar_r = mu_r k_n / (kr_ratio k_t), i.e.
/// e_c,r = 2 mu_r F0 (mubar_r + hypot(mubar_r, 1)) / (kr_ratio k_t L).
template <class Real>
Real rolling_critical_strain(const contact_params<Real>& p, const rolling_params<Real>& r) {
  return critical_strain(rolling_as_sliding(p, r));
}

/// Which criterion makes the network yield first.
template <class Real>
struct yield_onset {
  Real strain;          ///< min(e_c, e_c,r) for m = 2, e_c for m = 1 [-]
  Real sliding_strain;  ///< e_c (Eq. 15)
  Real rolling_strain;  ///< e_c,r (Eq. 16 through Eq. 15); +inf for m = 1 (no rolling spring)
  bool by_rolling;      ///< rolling is met first (strictly)
};

/// The network's yield strain: m = 1 sliding only, m = 2 rolling and sliding (Eq. 19).
template <class Real>
yield_onset<Real> network_yield_strain(const contact_params<Real>& p, const rolling_params<Real>& r, int m) {
  constexpr const char* where = "gelmech::theory::network_yield_strain";
  validate(where, p);
  validate(where, r);
  detail::require_m(where, m);
  yield_onset<Real> y{};
  y.sliding_strain = critical_strain(p);
  y.rolling_strain = (m == 2) ? rolling_critical_strain(p, r) : std::numeric_limits<Real>::infinity();
  y.by_rolling = y.rolling_strain < y.sliding_strain;
  y.strain = std::min(y.sliding_strain, y.rolling_strain);
  return y;
}

}  // namespace gelmech::theory
