// The orientation-averaged normal stress sigma_33 of a network of chains under uniaxial strain e_o,
// Eq. (17)-(20), in closed form. Chains of length q (the lever of Eq. 5 at chain level) carry
// P = k_n,c q e_o cos^2 (Eq. 11) and a tangential force T along e_theta (Eq. 12-13); averaging F_3 n_3 over the
// isotropic hemisphere (E = 1/4 pi, Eq. 17) gives
//   sigma_33 = K [ int P cos^2 sin + int T sin^2 cos ],   K = q n_c z_c alpha,
// T = k_t s where the contact sticks and T = mu (P + F0) where it slides (Coulomb with the attraction, the seed's
// own T_r; its Eq. 19 drops F0 - available as slip_law::seed_eq19). With m = 2 a rolling spring (k_r/q^2 =
// kr_ratio k_t, cap mu_r (P + F0)) acts in parallel with the sliding spring, each with its own band.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "gelmech/theory/angular_integrals.hpp"
#include "gelmech/theory/contact.hpp"
#include "gelmech/theory/kinematics.hpp"
#include "gelmech/theory/rolling.hpp"
#include "gelmech/theory/sliding_band.hpp"

namespace gelmech::theory {

/// The tangential force where a spring has reached its cap.
enum class slip_law {
  coulomb,    ///< T = mu (P + F0) per spring, from T_r below Eq. (12); m = 2 doubles both regions (parallel springs)
  seed_eq19,  ///< Eq. (19) as printed: T = mu P (no F0) on the sliding band, m k_t s elsewhere
};

template <class Real>
struct stress_params {
  static constexpr Real unset = std::numeric_limits<Real>::quiet_NaN();  // unset fields fail validation
  Real k_n = unset;     ///< chain normal stiffness k_n,c [force/length], > 0
  Real k_t = unset;     ///< chain tangential stiffness k_t,c [force/length], > 0
  Real mu = unset;      ///< sliding friction coefficient [-], >= 0
  Real F0 = unset;      ///< attraction [force], >= 0
  Real q = unset;       ///< chain length, the lever of the affine kinematics [length], > 0
  Real n_c = unset;     ///< number density of chains [1/length^3], > 0
  Real z_c = unset;     ///< coordination number of the chains [-], > 0
  Real alpha = unset;   ///< load-bearing fraction [-], > 0
  int m = 1;            ///< 1: sliding only; 2: rolling and sliding (Eq. 19)
  Real mu_r = unset;    ///< rolling friction [-], >= 0 (read when m = 2 with slip_law::coulomb)
  Real kr_ratio = 1;    ///< k_r/(k_t q^2) [-], > 0 (read when m = 2); Eq. (3) gives 1
  band_model band = band_model::exact;
  slip_law slip = slip_law::coulomb;
  /// The contact whose Eq. (13) decides which contacts slide (only its band is used; the forces stay the chain's).
  /// Empty: the chain contact (k_n, k_t, mu, F0, q) itself - self-consistent, and the force is continuous at the
  /// band edges. The seed's Eq. (19)-(20) take theta_r from the particle-level Eq. (14) (lever D/2, particle k_n,
  /// k_t) while P and T are the chain's: criterion = particle_contact(k_n, k_t, mu, F0, D) reproduces that.
  std::optional<contact_params<Real>> criterion;
};

template <class Real>
void validate(const char* where, const stress_params<Real>& p) {
  detail::check_real<Real>();
  require_positive(where, "k_n", p.k_n);
  require_positive(where, "k_t", p.k_t);
  require_nonnegative(where, "mu", p.mu);
  require_nonnegative(where, "F0", p.F0);
  require_positive(where, "q", p.q);
  require_positive(where, "n_c", p.n_c);
  require_positive(where, "z_c", p.z_c);
  require_positive(where, "alpha", p.alpha);
  detail::require_m(where, p.m);
  if (p.m == 2) {
    require_positive(where, "kr_ratio", p.kr_ratio);
    if (p.slip == slip_law::coulomb) require_nonnegative(where, "mu_r", p.mu_r);
  }
  if (p.criterion) validate(where, *p.criterion);
}

/// The chain contact of the sliding spring: (k_n,c, k_t,c, mu, F0, lever q).
template <class Real>
contact_params<Real> sliding_contact(const stress_params<Real>& p) {
  return {p.k_n, p.k_t, p.mu, p.F0, p.q};
}

/// The rolling spring as a tangential spring: (k_n,c, kr_ratio k_t,c, mu_r, F0, q) (see rolling.hpp).
template <class Real>
contact_params<Real> rolling_contact(const stress_params<Real>& p) {
  return {p.k_n, p.kr_ratio * p.k_t, p.mu_r, p.F0, p.q};
}

/// The contact whose band decides where the sliding spring slides: p.criterion, or the chain contact.
template <class Real>
contact_params<Real> sliding_criterion(const stress_params<Real>& p) {
  return p.criterion ? *p.criterion : sliding_contact(p);
}

/// The same for the rolling spring: the criterion contact with k_t -> kr_ratio k_t, mu -> mu_r (rolling.hpp).
template <class Real>
contact_params<Real> rolling_criterion(const stress_params<Real>& p) {
  if (!p.criterion) return rolling_contact(p);
  const contact_params<Real>& c = *p.criterion;
  return {c.k_n, p.kr_ratio * c.k_t, p.mu_r, c.F0, c.lever};
}

/// The strain at which the first contacts slide or roll: the smaller critical strain (Eq. 15) of the active springs.
template <class Real>
Real onset_strain(const stress_params<Real>& p) {
  validate("gelmech::theory::onset_strain", p);
  Real e = critical_strain(sliding_criterion(p));
  if (p.m == 2 && p.slip == slip_law::coulomb) e = std::min(e, critical_strain(rolling_criterion(p)));
  return e;
}

/// Total elastic tangential stiffness: k_t for m = 1, k_t (1 + kr_ratio) for m = 2 (= 2 k_t, the seed's m k_t).
template <class Real>
Real elastic_tangential_stiffness(const stress_params<Real>& p) {
  return p.m == 2 ? p.k_t * (Real(1) + p.kr_ratio) : p.k_t;
}

/// sigma_33 split by origin; every term already carries K = q n_c z_c alpha [stress].
template <class Real>
struct stress_terms {
  Real normal;              ///< K k_n q e_o / 5 (Eq. 18)
  Real tangential_elastic;  ///< K k q e_o int sin^3 cos^2 over the sticking contacts (Eq. 20, first line)
  Real tangential_slip;     ///< K mu (k_n q e_o int cos^3 sin^2 + F0 int sin^2 cos) over the band (Eq. 20, second)
  Real total;               ///< sigma_33 (Eq. 17), compressive positive
  bool sliding;             ///< some contacts slide or roll (e_o above the smaller critical strain)
};

/// Eq. (17)-(20) in closed form at strain e_o >= 0. Error bound in docs/theory.md ("Accuracy").
template <class Real>
stress_terms<Real> sigma33_terms(const stress_params<Real>& p, Real e_o) {
  constexpr const char* where = "gelmech::theory::sigma33";
  validate(where, p);
  require_nonnegative(where, "e_o", e_o);
  const Real K = p.q * p.n_c * p.z_c * p.alpha;
  const Real qe = p.q * e_o;
  stress_terms<Real> t{};
  t.normal = p.k_n * qe / Real(5);
  t.tangential_elastic = Real(0);
  t.tangential_slip = Real(0);
  t.sliding = false;

  // One spring (contact c: its stiffness and friction f set the band) with elastic stiffness k_elastic outside
  // the band and the cap f (P + F0) (or f P without the attraction) inside it.
  auto add_spring = [&](const contact_params<Real>& c, Real k_elastic, bool with_F0, Real f) {
    const sliding_band<Real> b = sliding_band_at(c, e_o, p.band);
    if (!b.sliding) {
      t.tangential_elastic += k_elastic * qe * (Real(2) / Real(15));
      return;
    }
    t.sliding = true;
    // Elastic over [0, theta_lo] and [theta_hi, pi/2] (one-sided forms of Eq. 20, corrected).
    t.tangential_elastic +=
        k_elastic * qe * (detail::sin3cos2_from_zero(b.edge_lo) + detail::sin3cos2_to_right(b.edge_hi));
    // Capped over the band. dcos, dsin from the same edge values as the elastic pieces, so the three pieces tile
    // [0, pi/2] consistently (the force is continuous at the edges, so edge errors then cancel to first order).
    const detail::arc<Real> band{b.edge_lo, b.edge_hi, b.edge_lo.cos - b.edge_hi.cos,
                                 b.edge_lo.one_minus_sin - b.edge_hi.one_minus_sin};
    Real slip = f * p.k_n * qe * detail::cos3sin2_over(band);
    if (with_F0) slip += f * p.F0 * detail::sin2cos_over(band);
    t.tangential_slip += slip;
  };

  if (p.slip == slip_law::coulomb) {
    add_spring(sliding_criterion(p), p.k_t, true, p.mu);
    if (p.m == 2) add_spring(rolling_criterion(p), p.kr_ratio * p.k_t, true, p.mu_r);
  } else {  // Eq. (19) as printed: one band (the sliding one), m k_t s outside it, mu P inside it
    add_spring(sliding_criterion(p), elastic_tangential_stiffness(p), false, p.mu);
  }
  t.normal *= K;
  t.tangential_elastic *= K;
  t.tangential_slip *= K;
  t.total = t.normal + t.tangential_elastic + t.tangential_slip;
  return t;
}

/// sigma_33 (Eq. 17-20), closed form, compressive positive [stress].
template <class Real>
Real sigma33(const stress_params<Real>& p, Real e_o) {
  return sigma33_terms(p, e_o).total;
}

/// The purely elastic stress (theta_r = pi/2 in Eq. 20): K q e_o (k_n/5 + 2 k_el/15), k_el = k_t (1 + (m-1) kr_ratio).
/// Equal to sigma33 up to the smaller critical strain; the yield stress of Eq. (21) is its value there.
template <class Real>
Real sigma33_elastic(const stress_params<Real>& p, Real e_o) {
  constexpr const char* where = "gelmech::theory::sigma33_elastic";
  validate(where, p);
  require_nonnegative(where, "e_o", e_o);
  const Real K = p.q * p.n_c * p.z_c * p.alpha;
  return K * p.q * e_o * (p.k_n / Real(5) + Real(2) * elastic_tangential_stiffness(p) / Real(15));
}

/// The integrand of Eq. (17) as defined, for quadrature: f(theta) = -K F_3 n_3 sin(theta) with F_i = -P n_i + T_i
/// (Eq. 9), P = k_n delta, delta and s from Eq. (7)-(8), T_3 = -T sin(theta), and T from the Coulomb rule
/// T = min(k s, mu (P + F0)) applied pointwise (exact band, own criterion) or by band membership (paper's single
/// angle, an external criterion, slip_law::seed_eq19). The closed form is not used; the bands only supply the kinks
/// as breakpoints and, where the force jumps, the jump locations (so that they coincide with the breakpoints).
template <class Real>
class sigma33_integrand {
 public:
  sigma33_integrand(const stress_params<Real>& p, Real e_o) : p_(p), e_o_(e_o) {
    constexpr const char* where = "gelmech::theory::sigma33_integrand";
    validate(where, p);
    require_nonnegative(where, "e_o", e_o);
    K_ = p.q * p.n_c * p.z_c * p.alpha;
    slide_ = sliding_band_at(sliding_criterion(p), e_o, p.band);
    has_roll_ = (p.m == 2 && p.slip == slip_law::coulomb);
    if (has_roll_) roll_ = sliding_band_at(rolling_criterion(p), e_o, p.band);
    // With an external criterion the force jumps at its band edges, like Eq. (19)'s: membership by the band.
    by_band_ = (p.band == band_model::paper_single_angle) || p.criterion.has_value();
    breaks_ = {Real(0), detail::half_pi<Real>()};
    auto add = [&](const sliding_band<Real>& b) {
      if (!b.sliding) return;
      breaks_.push_back(b.theta_lo);
      if (p.band == band_model::exact) breaks_.push_back(b.theta_hi);
    };
    add(slide_);
    if (has_roll_) add(roll_);
    std::sort(breaks_.begin(), breaks_.end());
    breaks_.erase(std::unique(breaks_.begin(), breaks_.end()), breaks_.end());
    breaks_.erase(std::remove_if(breaks_.begin(), breaks_.end(),
                                 [](Real x) { return !(x >= Real(0) && x <= detail::half_pi<Real>()); }),
                  breaks_.end());
  }

  Real operator()(Real theta) const {
    using std::cos;
    using std::sin;
    const Real n3 = cos(theta);
    const Real st = sin(theta);
    const Real qe = p_.q * e_o_;
    const Real delta = qe * n3 * n3;  // Eq. (7)
    const Real s = qe * st * n3;      // Eq. (8)
    const Real P = p_.k_n * delta;    // Eq. (11)
    Real T = 0;
    if (p_.slip == slip_law::coulomb) {
      T = spring(p_.k_t, p_.mu, slide_, theta, s, P);
      if (has_roll_) T += spring(p_.kr_ratio * p_.k_t, p_.mu_r, roll_, theta, s, P);
    } else {
      // Eq. (19)'s force jumps at the band edges (m k_t s -> mu P), so membership must agree exactly with the
      // breakpoints: a pointwise Eq. (13) test would misplace the jump by rounding, inside a piece.
      T = slide_.contains(theta) ? p_.mu * P : elastic_tangential_stiffness(p_) * s;
    }
    const Real T3 = -T * st;           // T along e_theta, whose 3-component is -sin(theta)
    const Real F3 = -P * n3 + T3;      // Eq. (9)
    return -K_ * F3 * n3 * st;         // Eq. (17)
  }

  /// 0, the band edges inside (0, pi/2), pi/2: sorted, without duplicates.
  const std::vector<Real>& breakpoints() const { return breaks_; }

 private:
  Real spring(Real k, Real f, const sliding_band<Real>& b, Real theta, Real s, Real P) const {
    const Real elastic = k * s;             // Eq. (12)
    const Real cap = f * (P + p_.F0);       // T_r = mu (P + F0)
    if (!by_band_) return std::min(elastic, cap);  // Coulomb, Eq. (13), pointwise
    return b.contains(theta) ? cap : elastic;
  }

  stress_params<Real> p_;
  Real e_o_;
  Real K_ = 0;
  sliding_band<Real> slide_{};
  sliding_band<Real> roll_{};
  bool has_roll_ = false;
  bool by_band_ = false;
  std::vector<Real> breaks_;
};

}  // namespace gelmech::theory
