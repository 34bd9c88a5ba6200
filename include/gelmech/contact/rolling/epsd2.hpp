// Rolling piece: the epsd2 family (elastic-plastic spring-dashpot without dashpot). A torsional spring on the
// relative rolling rotation, M_r = k_r dtheta_r, capped at full mobilisation (Eq. 2-4 of the seed):
//   seed:      k_r = k_t D^2/4, |M_r| <= mu_r (D/2) k_n delta    with D/2 -> lever = 2 R_eff (= R, equal spheres)
//   LIGGGHTS:  k_r = k_t R_eff^2, |M_r| <= mu_r R_eff |F_n|       (lever = R_eff; the convention's choice)
// The normal spin component (torsion) is not resisted. No rolling damping (the seed: "no viscous damping for the
// rolling mode"). History: the rolling torque M_r itself [force length].
#pragma once

#include <cmath>
#include <cstddef>

#include "gelmech/contact/convention.hpp"
#include "gelmech/contact/detail/vector_ops.hpp"
#include "gelmech/contact/lanes.hpp"
#include "gelmech/contact/types.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::contact::rolling {

template <class Real, class Convention = seed_convention>
struct epsd2 {
  using convention = Convention;
  static constexpr std::size_t history_size = 3;  ///< stored rolling torque M_r
  static constexpr bool present = true;
  struct params {
    Real mu_r;     ///< rolling friction coefficient (dimensionless; the seed: 0.5)
    Real k_t = 0;  ///< tangential stiffness entering k_r; 0 = take the tangential piece's k_t (Eq. 3)
  };
  struct coeffs {
    Real k_t, mu_r;
  };
  static coeffs mix(const params& p, Real k_t_of_tangential) {
    require_nonnegative("gelmech::contact::rolling::epsd2", "mu_r", p.mu_r);
    require_nonnegative("gelmech::contact::rolling::epsd2", "k_t", p.k_t);
    const Real k_t = p.k_t > Real(0) ? p.k_t : k_t_of_tangential;
    require_positive("gelmech::contact::rolling::epsd2", "k_t (from the tangential piece)", k_t);
    return {k_t, p.mu_r};
  }
  /// The rolling lever: 2 R_eff in the seed convention (D/2 for equal spheres), R_eff in LIGGGHTS'.
  static Real lever(const pair_state<Real>& s) noexcept {
    return Real(Convention::rolling_lever_per_reff) * s.r_eff;
  }
  /// Rolling stiffness k_r = k_t lever^2 [force length / rad].
  static Real stiffness(const coeffs& c, const pair_state<Real>& s) noexcept {
    const Real l = lever(s);
    return c.k_t * l * l;
  }

  /// cap = normal force bounding the rolling torque (>= 0). Update = false: evaluate without advancing.
  template <bool Update = true>
  GELMECH_ALWAYS_INLINE static void apply(const coeffs& c, const pair_state<Real>& s, Real cap, Real* history,
                                          force_torque<Real>& out) noexcept {
    apply_contact<Update, false>(c, s, cap, history, out);
  }
  /// The contact of a sphere (i) with a plane wall (dem::plane_wall, omega_j = 0): as apply(), but in LIGGGHTS'
  /// convention the rolling rotation is the surface model's wall rotation omega_i (R - delta/2)/r (r = R - delta
  /// there), not omega_i (docs/engines.md 7.6).
  template <bool Update = true>
  GELMECH_ALWAYS_INLINE static void apply_wall(const coeffs& c, const pair_state<Real>& s, Real cap, Real* history,
                                               force_torque<Real>& out) noexcept {
    apply_contact<Update, true>(c, s, cap, history, out);
  }

 private:
  template <bool Update, bool Wall>
  GELMECH_ALWAYS_INLINE static void apply_contact(const coeffs& c, const pair_state<Real>& s, Real cap, Real* history,
                                                  force_torque<Real>& out) noexcept {
    const Real l = lever(s);
    vec3<Real> m = Eigen::Map<const vec3<Real>>(history);
    if constexpr (Update || Convention::rolling_increment_at_setup) {
      const Real k_r = c.k_t * l * l;
      vec3<Real> w_rel = s.omega_i - s.omega_j;
      if constexpr (Wall && Convention::wall_rolling_scaled_omega) {
        const Real cr = s.radius_i - Real(0.5) * s.delta, rinv = Real(1) / s.r;
        w_rel = (cr * s.omega_i) * rinv;
      }
      const vec3<Real> w_roll = detail::tangent_part(w_rel, s.n);  // no torsion
      if constexpr (Update && Convention::rolling_update == history_update::rotate_then_increment) {
        detail::rotate_into_plane(m, s.n);
      }
      m += k_r * s.dt * w_roll;  // LIGGGHTS: accumulated, never rotated with the contact
    }
    const Real m_crit = c.mu_r * l * cap;
    const Real mmag2 = detail::norm2(m);
    if (mmag2 > m_crit * m_crit) {
      m *= m_crit / std::sqrt(mmag2);
      out.rolling = true;
    }
    if constexpr (Update) {
      Eigen::Map<vec3<Real>> stored(history);
      stored = m;
    }
    out.torque_i -= m;
    out.torque_j += m;
  }

 public:
#if GELMECH_HAS_LANES
  /// The lane form covers the objective (rotate-then-increment) conventions: the seed's.
  static constexpr bool lanes_supported = Convention::rolling_update == history_update::rotate_then_increment;

  /// apply<true> for W contacts; history[l] + offset holds contact l's torque. Lane l is bitwise apply()'s result.
  template <int W>
  GELMECH_ALWAYS_INLINE static void apply_lanes(const coeffs& c, const lane_state<Real, W>& s, lanes::pack<Real, W> cap,
                                                Real* const* history, std::size_t offset, lane_out<Real, W>& out) noexcept {
    static_assert(lanes_supported, "epsd2::apply_lanes: this convention has no lane form");
    using P = lanes::pack<Real, W>;
    using V = lanes::v3<P>;
    const P l = Real(Convention::rolling_lever_per_reff) * s.r_eff;
    V m = lanes::gather3<Real, W>(history, offset);
    const P k_r = c.k_t * l * l;
    const V w = s.omega_i - s.omega_j;
    const V w_roll = w - lanes::dot(w, s.n) * s.n;
    lanes::rotate_into_plane(m, s.n);
    m += (k_r * s.dt) * w_roll;
    const P m_crit = c.mu_r * l * cap;
    const P mmag2 = lanes::squared_norm(m);
    const auto capped = mmag2 > m_crit * m_crit;
    if (lanes::any(capped)) m = lanes::where(capped, (m_crit / lanes::sqrt(mmag2)) * m, m);
    lanes::scatter3<Real, W>(m, history, offset);
    out.torque_i -= m;
    out.torque_j += m;
  }
#endif

  /// Elastic energy in the rolling spring, |M_r|^2 / (2 k_r).
  static Real energy(const coeffs& c, const pair_state<Real>& s, const Real* history) noexcept {
    const Real m2 = history[0] * history[0] + history[1] * history[1] + history[2] * history[2];
    return m2 / (2 * stiffness(c, s));
  }
};

}  // namespace gelmech::contact::rolling
