// The compressive yield stress, Eq. (21): the elastic stress of Eq. (17) (theta_r = pi/2) at the yield strain,
// with the Kantor-Webman chain scaling (chain_scaling.hpp), a constant coordination number z and the load-bearing
// fraction alpha(phi) = alpha_0 phi^a (seed: 3.3 phi^(4/3)). Substituting the scalings,
//   P_Y = (6/pi) z alpha_0 e_y c_q^(2-d_1) / (c_N D) phi^E [ c_kn k_n/5 + (2 m_eff c_kt k_t/15) phi^(2 nu) ],
//   E = a + (d - d_f + 2(d_1 - 1))/(d - d_f),  nu = 1/(d - d_f),  m_eff = 1 + (m - 1) kr_ratio,
// which is the seed's Eq. (21) (c_* = 1, m = 1: its bracket k_n,c/5 + 2 k_t,c/15 phi^(2/(d-d_f)) holds the
// prefactors of the chain stiffnesses) with the factor m of Eq. (19) restored in the tangential term.
#pragma once

#include <cmath>

#include "gelmech/theory/chain_scaling.hpp"
#include "gelmech/theory/contact.hpp"
#include "gelmech/theory/critical_strain.hpp"
#include "gelmech/theory/rolling.hpp"
#include "gelmech/theory/stress.hpp"

namespace gelmech::theory {

/// Which contacts' Eq. (15) sets the yield strain e_y in Eq. (21).
enum class yield_strain_level {
  particle,         ///< particle k_n, k_t and lever D/2: e_y independent of phi (the seed's ~0.02 of Fig. 7a)
  chain_stiffness,  ///< Eq. (15) as printed (lever D/2) with the chain stiffnesses k_n,c, k_t,c
  chain,            ///< fully chain level: k_n,c, k_t,c and lever q (D/2 -> q, as in Eq. 17)
};

/// Parameters of the yield-stress law. Defaults: the seed's Table I in reduced units (D = k_n = 1),
/// d = 3, d_f = 2.3, d_1 = 1.6, c_* = 1, z = 4 (Fig. 4: 3.76 ... 4.11), alpha = 3.3 phi^(4/3), m = 2.
template <class Real>
struct yield_params {
  Real D = Real(1);                   ///< particle diameter [length]
  Real k_n = Real(1);                 ///< particle normal stiffness [force/length]
  Real k_t = Real(1);                 ///< particle tangential stiffness [force/length] (Table I: k_t/k_n = 1)
  Real mu = Real(0.5);                ///< sliding friction [-] (Table I)
  Real F0 = Real(0.005);              ///< attraction [force] (Table I: F0/(k_n D) = 0.005 or 0.025)
  rolling_params<Real> rolling{};     ///< mu_r = 0.5 (Table I), kr_ratio = 1 (Eq. 3)
  int m = 2;                          ///< 1 sliding only, 2 rolling and sliding (Eq. 19)
  chain_scaling<Real> chain{};        ///< d, d_f, d_1 and prefactors
  Real alpha_prefactor = Real(3.3);   ///< alpha_0 in alpha = alpha_0 phi^a [-]
  Real alpha_exponent = Real(4) / Real(3);  ///< a [-]
  Real z = Real(4);                   ///< chain coordination number, constant in phi [-]
  yield_strain_level level = yield_strain_level::particle;
};

template <class Real>
void validate(const char* where, const yield_params<Real>& y) {
  detail::check_real<Real>();
  require_positive(where, "D", y.D);
  require_positive(where, "k_n", y.k_n);
  require_positive(where, "k_t", y.k_t);
  require_nonnegative(where, "mu", y.mu);
  require_nonnegative(where, "F0", y.F0);
  validate(where, y.rolling);
  detail::require_m(where, y.m);
  validate(where, y.chain);
  require_positive(where, "alpha_prefactor", y.alpha_prefactor);
  require_finite(where, "alpha_exponent", y.alpha_exponent);
  require_positive(where, "z", y.z);
  if (y.level != yield_strain_level::particle && y.level != yield_strain_level::chain_stiffness &&
      y.level != yield_strain_level::chain)
    throw_invalid_argument(where, "level", static_cast<int>(y.level),
                           "is not a yield_strain_level (particle, chain_stiffness or chain)");
}

/// alpha(phi) = alpha_0 phi^a (seed: 3.3 phi^(4/3); note alpha > 1 for phi > 0.41 with the defaults).
template <class Real>
Real load_bearing_fraction(const yield_params<Real>& y, Real phi) {
  constexpr const char* where = "gelmech::theory::load_bearing_fraction";
  validate(where, y);
  detail::check_phi(where, phi);
  using std::pow;
  return y.alpha_prefactor * pow(phi, y.alpha_exponent);
}

template <class Real>
contact_params<Real> yield_contact(const yield_params<Real>& y, Real phi);

/// The chain-level inputs of Eq. (17) at volume fraction phi, self-consistent: the chains' own contact (k_n,c,
/// k_t,c, lever q) decides where they slide (seed_stress_params below gives the seed's mixed reading).
template <class Real>
stress_params<Real> chain_stress_params(const yield_params<Real>& y, Real phi) {
  constexpr const char* where = "gelmech::theory::chain_stress_params";
  validate(where, y);
  detail::check_phi(where, phi);
  const chain_properties<Real> c = chain_properties_at(y.chain, phi, y.D, y.k_n, y.k_t);
  stress_params<Real> p;
  p.k_n = c.k_n;
  p.k_t = c.k_t;
  p.mu = y.mu;
  p.F0 = y.F0;
  p.q = c.q;
  p.n_c = c.n_c;
  p.z_c = y.z;
  p.alpha = load_bearing_fraction(y, phi);
  p.m = y.m;
  p.mu_r = y.rolling.mu_r;
  p.kr_ratio = y.rolling.kr_ratio;
  return p;
}

/// The contact whose critical strain (Eq. 15, and Eq. 16 for rolling) is the yield strain, per y.level.
template <class Real>
contact_params<Real> yield_contact(const yield_params<Real>& y, Real phi) {
  constexpr const char* where = "gelmech::theory::yield_contact";
  validate(where, y);
  detail::check_phi(where, phi);
  if (y.level == yield_strain_level::particle) return {y.k_n, y.k_t, y.mu, y.F0, y.D / Real(2)};
  const Real kn = chain_normal_stiffness(y.chain, phi, y.k_n);
  const Real kt = chain_tangential_stiffness(y.chain, phi, y.k_t);
  const Real lever = (y.level == yield_strain_level::chain) ? chain_length(y.chain, phi, y.D) : y.D / Real(2);
  return {kn, kt, y.mu, y.F0, lever};
}

/// The seed's reading of Eq. (19)-(20): chain forces, but theta_r from Eq. (14) of yield_contact (the particle
/// contact by default), so sigma33 leaves the elastic line exactly at the yield strain of Eq. (21). Mixing the
/// levels is not consistent beyond e_y (docs/theory.md, "Levels"): the particle cap mu (P + F0) can exceed the
/// chain's elastic force k_t,c s, so the stress jumps up instead of softening.
template <class Real>
stress_params<Real> seed_stress_params(const yield_params<Real>& y, Real phi) {
  stress_params<Real> p = chain_stress_params(y, phi);
  p.criterion = yield_contact(y, phi);
  return p;
}

/// e_y: min(e_c, e_c,r) (m = 2) or e_c (m = 1) of yield_contact.
template <class Real>
yield_onset<Real> yield_strain(const yield_params<Real>& y, Real phi) {
  return network_yield_strain(yield_contact(y, phi), y.rolling, y.m);
}

/// Eq. (21), generalised as in the header comment [stress].
/// Error: a few ulps plus |E ln phi| + |2 nu ln phi| ulps from the powers (see docs/theory.md).
template <class Real>
Real yield_stress(const yield_params<Real>& y, Real phi) {
  constexpr const char* where = "gelmech::theory::yield_stress";
  validate(where, y);
  detail::check_phi(where, phi);
  using std::pow;
  const chain_scaling<Real>& s = y.chain;
  const Real nu = Real(1) / (s.d - s.d_f);
  const Real E = y.alpha_exponent + Real(1) + Real(2) * nu * (s.d_1 - Real(1));
  const Real m_eff = (y.m == 2) ? Real(1) + y.rolling.kr_ratio : Real(1);
  const Real e_y = yield_strain(y, phi).strain;
  const Real pref = (Real(6) / detail::pi<Real>()) * y.z * y.alpha_prefactor * e_y * pow(s.c_q, Real(2) - s.d_1) /
                    (s.c_N * y.D);
  const Real bracket = s.c_kn * y.k_n / Real(5) + (Real(2) * m_eff * s.c_kt * y.k_t / Real(15)) * pow(phi, Real(2) * nu);
  return pref * pow(phi, E) * bracket;
}

/// d ln P_Y / d ln phi, analytic: E + 2 nu w_t + d ln e_y / d ln phi, with w_t the tangential share of the bracket
/// and, for the chain levels, d ln e_y/d ln phi = -2 nu mubar/hypot(mubar, 1) - nu (2 + d_1) (chain_stiffness) or
/// - nu (1 + d_1) (chain), mubar = the active criterion's mu k_n,c/k_t,c (~ phi^(-2 nu)). 0 for particle level.
template <class Real>
Real yield_stress_exponent(const yield_params<Real>& y, Real phi) {
  constexpr const char* where = "gelmech::theory::yield_stress_exponent";
  validate(where, y);
  detail::check_phi(where, phi);
  using std::hypot;
  using std::pow;
  const chain_scaling<Real>& s = y.chain;
  const Real nu = Real(1) / (s.d - s.d_f);
  const Real E = y.alpha_exponent + Real(1) + Real(2) * nu * (s.d_1 - Real(1));
  const Real m_eff = (y.m == 2) ? Real(1) + y.rolling.kr_ratio : Real(1);
  const Real Tn = s.c_kn * y.k_n / Real(5);
  const Real Tt = (Real(2) * m_eff * s.c_kt * y.k_t / Real(15)) * pow(phi, Real(2) * nu);
  Real slope = E + Real(2) * nu * Tt / (Tn + Tt);
  if (y.level != yield_strain_level::particle) {
    const contact_params<Real> c = yield_contact(y, phi);
    const yield_onset<Real> on = network_yield_strain(c, y.rolling, y.m);
    const Real mubar = on.by_rolling ? y.rolling.mu_r * c.k_n / (y.rolling.kr_ratio * c.k_t) : c.mu * c.k_n / c.k_t;
    const Real lever_exponent = (y.level == yield_strain_level::chain) ? -nu : Real(0);  // q ~ phi^(-nu)
    slope += Real(-2) * nu * mubar / hypot(mubar, Real(1)) - nu * (Real(2) + s.d_1) - lever_exponent;
  }
  return slope;
}

/// Everything Eq. (21) says at one volume fraction.
template <class Real>
struct yield_point {
  Real phi;         ///< volume fraction [-]
  Real strain;      ///< e_y [-]
  Real stress;      ///< P_Y [stress]
  Real exponent;    ///< d ln P_Y / d ln phi [-]
  bool by_rolling;  ///< rolling (Eq. 16) is met before sliding (Eq. 15)
};

template <class Real>
yield_point<Real> yield_at(const yield_params<Real>& y, Real phi) {
  const yield_onset<Real> on = yield_strain(y, phi);
  return {phi, on.strain, yield_stress(y, phi), yield_stress_exponent(y, phi), on.by_rolling};
}

}  // namespace gelmech::theory
