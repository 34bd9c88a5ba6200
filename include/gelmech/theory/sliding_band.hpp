// Onset of sliding, Eq. (13)-(14). A contact at polar angle theta slides where k_t s > mu (k_n delta + F0);
// with a = mu F0 / (k_t L e_o) (= 2 mu F0 / (k_t D e_o) at particle level) this is a t^2 - t + mubar + a < 0
// for t = tan(theta): a band theta_lo < theta < theta_hi between the two real roots of Eq. (14), non-empty
// for e_o > e_c (Eq. 15). The paper's simplification "sliding for theta > theta_r" is band_model::paper_single_angle.
// Stable forms (docs/theory.md): the discriminant is factored through (e_o - e_c), the small root is taken in
// Vieta's form, the large one as its cotangent, and the band width from tan(theta_hi - theta_lo) = sqrt(disc)/(2a + mubar).
#pragma once

#include <cmath>
#include <limits>

#include "gelmech/theory/contact.hpp"
#include "gelmech/theory/critical_strain.hpp"
#include "gelmech/theory/detail/angle.hpp"
#include "gelmech/theory/kinematics.hpp"

namespace gelmech::theory {

/// Which contacts slide once e_o > e_c.
enum class band_model {
  exact,               ///< theta_lo < theta < theta_hi: both roots of Eq. (14), the definition of Eq. (13)
  paper_single_angle,  ///< theta > theta_r = theta_lo: the seed's simplification in Eq. (19)-(20)
};

/// The two roots of Eq. (14) in t = tan(theta) at strain e_o.
template <class Real>
struct onset_roots {
  Real mubar;            ///< mu k_n / k_t (Eq. 13) [-]
  Real a;                ///< mu F0 / (k_t L e_o): coefficient of tan^2 in Eq. (14) [-] (+inf at e_o = 0)
  Real critical_strain;  ///< e_c of Eq. (15) [-]
  Real excess;           ///< e_o - e_c, formed from the double-word e_c: accurate to an ulp even as e_o -> e_c
  Real discriminant;     ///< 1 - 4 a (mubar + a) = (1 - e_c/e_o)(1 + (e_c/e_o)/(mubar + hypot(mubar,1))^2)
  bool real;             ///< the roots are real: e_o >= e_c and e_o > 0
  Real tan_lo;           ///< small root 2 (mubar + a) / (1 + sqrt(disc)) (Vieta); -> mubar as a -> 0
  Real tan_hi;           ///< large root (1 + sqrt(disc)) / (2a); +inf when a = 0
  Real cot_hi;           ///< 1 / tan_hi = 2a / (1 + sqrt(disc)); 0 when a = 0
};

/// Eq. (14) at strain e_o >= 0. Below e_c (or at e_o = 0) real = false and the roots are NaN.
template <class Real>
onset_roots<Real> sliding_onset_roots(const contact_params<Real>& p, Real e_o) {
  constexpr const char* where = "gelmech::theory::sliding_onset_roots";
  validate(where, p);
  require_nonnegative(where, "e_o", e_o);
  using std::hypot;
  using std::sqrt;
  constexpr Real nan = std::numeric_limits<Real>::quiet_NaN();
  constexpr Real inf = std::numeric_limits<Real>::infinity();
  onset_roots<Real> r{};
  r.mubar = p.mu * (p.k_n / p.k_t);  // the ratio first: mu k_n may overflow where mubar does not
  const detail::dword<Real> ec = detail::critical_strain_dw(p);
  r.critical_strain = ec.hi;
  r.excess = (e_o - ec.hi) - ec.lo;  // e_o - ec.hi is exact near the root (Sterbenz); then one rounding
  r.tan_lo = r.tan_hi = r.cot_hi = nan;
  if (e_o == Real(0)) {  // no displacement: no tangential force, nothing slides
    r.a = (p.mu * p.F0 == Real(0)) ? Real(0) : inf;
    r.discriminant = (p.mu * p.F0 == Real(0)) ? Real(1) : -inf;
    r.real = false;
    return r;
  }
  // a = mu F0 / (k_t L e_o), formed as (mu / k_t) (F0 / L) / e_o: with mu F0 = 0 it is 0 at any e_o > 0 (the
  // product k_t L e_o underflows to 0 for a tiny e_o, and 0/0 made the band edges NaN); large values go to +inf.
  r.a = (p.mu == Real(0) || p.F0 == Real(0)) ? Real(0) : (p.mu / p.k_t) * (p.F0 / p.lever) / e_o;
  // disc = 1 - 4a(mubar + a) = -4 (a - a_c)(a + 1/(4 a_c)) with a_c = 1/(2 g), g = mubar + hypot(mubar, 1),
  // and a = a_c e_c/e_o: disc = (1 - e_c/e_o)(1 + (e_c/e_o)/g^2). 1 - e_c/e_o = (e_o - e_c)/e_o with e_o - e_c from
  // the double-word e_c, so neither the naive 1 - 4a(mubar + a) ~ 1 - (1 - tiny) nor the rounding of e_c cancels.
  const Real g = r.mubar + hypot(r.mubar, Real(1));
  const Real ratio = ec.hi / e_o;
  r.discriminant = (r.excess / e_o) * (Real(1) + ratio / g / g);
  r.real = (r.excess >= Real(0)) && std::isfinite(ec.hi);
  if (!r.real) return r;
  const Real one_plus_root = Real(1) + sqrt(r.discriminant);
  r.tan_lo = Real(2) * (r.mubar + r.a) / one_plus_root;  // Vieta: t_lo t_hi = (mubar + a)/a
  r.cot_hi = Real(2) * r.a / one_plus_root;
  r.tan_hi = (r.a == Real(0)) ? inf : one_plus_root / (Real(2) * r.a);
  return r;
}

/// The sliding band at strain e_o, with its edges' angles, complements and trigonometric values.
template <class Real>
struct sliding_band {
  bool sliding;       ///< e_o > e_c: a set of contacts of positive measure slides
  band_model model;   ///< exact band or the paper's single angle
  Real theta_lo;      ///< theta_- = atan(tan_lo) [rad] (theta_r of the seed); NaN below e_c
  Real theta_hi;      ///< theta_+ = pi/2 - atan(cot_hi) (exact) or pi/2 (paper) [rad]
  Real chi_lo;        ///< pi/2 - theta_lo = atan2(1, tan_lo), accurate when tiny [rad]
  Real chi_hi;        ///< pi/2 - theta_hi = atan(cot_hi) (exact) or 0 (paper), accurate when tiny [rad]
  Real width;         ///< theta_hi - theta_lo: atan2(sqrt(disc), 2a + mubar) (exact), chi_lo (paper) [rad]
  onset_roots<Real> roots;
  detail::angle<Real> edge_lo;  ///< sin, cos, 1-cos, 1-sin of theta_lo (internal use by the closed forms)
  detail::angle<Real> edge_hi;  ///< same for theta_hi

  /// Does the contact at polar angle theta (0 <= theta <= pi/2) slide?
  bool contains(Real theta) const {
    if (!sliding) return false;
    return theta > theta_lo && (model == band_model::paper_single_angle || theta < theta_hi);
  }
};

/// Eq. (13)-(14): the band of sliding contacts at strain e_o >= 0.
/// Identities used and tested: theta_lo + theta_hi = pi/2 + atan(mubar) for every e_o >= e_c, and
/// tan(theta_hi - theta_lo) = sqrt(disc) / (2a + mubar). F0 -> 0 gives (atan(mubar), pi/2).
template <class Real>
sliding_band<Real> sliding_band_at(const contact_params<Real>& p, Real e_o, band_model model = band_model::exact) {
  using std::atan;
  using std::atan2;
  using std::sqrt;
  constexpr Real nan = std::numeric_limits<Real>::quiet_NaN();
  sliding_band<Real> b{};
  b.model = model;
  b.roots = sliding_onset_roots(p, e_o);
  const onset_roots<Real>& r = b.roots;
  if (!r.real) {
    b.sliding = false;
    b.theta_lo = b.theta_hi = b.chi_lo = b.chi_hi = nan;
    b.width = Real(0);
    b.edge_lo = b.edge_hi = {nan, nan, nan, nan};
    return b;
  }
  b.sliding = r.excess > Real(0);
  b.theta_lo = atan(r.tan_lo);
  b.chi_lo = atan2(Real(1), r.tan_lo);
  b.edge_lo = detail::angle<Real>::from_tan(r.tan_lo);
  if (model == band_model::exact) {
    b.chi_hi = atan(r.cot_hi);
    b.theta_hi = atan2(Real(1), r.cot_hi);
    b.width = atan2(sqrt(r.discriminant), Real(2) * r.a + r.mubar);
    b.edge_hi = detail::angle<Real>::from_cot(r.cot_hi);
  } else {
    b.chi_hi = Real(0);
    b.theta_hi = detail::half_pi<Real>();
    b.width = b.chi_lo;
    b.edge_hi = detail::angle<Real>::right();
  }
  return b;
}

/// Eq. (13) evaluated directly: does the contact at theta slide, k_t s > mu (k_n delta + F0)?
template <class Real>
bool contact_slides(const contact_params<Real>& p, Real e_o, Real theta) {
  validate("gelmech::theory::contact_slides", p);
  const affine_displacement<Real> u = affine_kinematics(e_o, theta, p.lever);  // checks 0 <= theta <= pi/2
  return p.k_t * u.tangential > p.mu * (p.k_n * u.normal + p.F0);
}

}  // namespace gelmech::theory
