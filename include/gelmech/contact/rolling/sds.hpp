// Rolling piece: LAMMPS' `rolling sds k_R gamma_R mu_R`. A spring-dashpot-slider on the rolling displacement
// xi_r, incremented by the rolling velocity v_r = R_eff (omega_i - omega_j) x n; F_r = -k_R xi_r - gamma_R v_r,
// capped at mu_R F_cap; the torque on i is R_eff n x F_r, minus that on j. Equivalences (equal spheres):
// k_R = k_t, mu_R = mu_r is LIGGGHTS' epsd2; k_R = 4 k_t, mu_R = 2 mu_r is the seed's rolling law (Eq. 3-4).
#pragma once

#include <cmath>
#include <cstddef>

#include "gelmech/contact/convention.hpp"
#include "gelmech/contact/detail/vector_ops.hpp"
#include "gelmech/contact/types.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::contact::rolling {

template <class Real, class Convention = lammps_convention>
struct sds {
  using convention = Convention;
  static constexpr std::size_t history_size = 3;  ///< rolling displacement xi_r [D]
  static constexpr bool present = true;
  struct params {
    Real k_R;          ///< rolling spring [force/length]
    Real gamma_R = 0;  ///< rolling damping [force time/length]
    Real mu_R;         ///< rolling friction coefficient
  };
  struct coeffs {
    Real k_R, gamma_R, mu_R;
  };
  static constexpr bool lanes_supported = false;  // scalar only (LIGGGHTS' sds is not the seed's law)
  static coeffs mix(const params& p, Real /*k_t*/) {
    require_positive("gelmech::contact::rolling::sds", "k_R", p.k_R);
    require_nonnegative("gelmech::contact::rolling::sds", "gamma_R", p.gamma_R);
    require_nonnegative("gelmech::contact::rolling::sds", "mu_R", p.mu_R);
    return {p.k_R, p.gamma_R, p.mu_R};
  }
  /// cap = normal force bounding the rolling force (>= 0). Update = false: evaluate without advancing.
  template <bool Update = true>
  GELMECH_ALWAYS_INLINE static void apply(const coeffs& c, const pair_state<Real>& s, Real cap, Real* history,
                                          force_torque<Real>& out) noexcept {
    const Real reff = s.r_eff;
    const vec3<Real> vr = reff * (s.omega_i - s.omega_j).cross(s.n);
    const Real f_crit = c.mu_R * cap;
    vec3<Real> xi = Eigen::Map<const vec3<Real>>(history);
    if constexpr (Update) {
      if constexpr (Convention::frame_update_threshold) {
        detail::lammps_frame_update(xi, s.n, c.k_R, f_crit);
      } else {
        detail::rotate_into_plane(xi, s.n);
      }
      xi += vr * s.dt;
    }
    vec3<Real> fr = -c.k_R * xi - c.gamma_R * vr;
    const Real fmag2 = fr.squaredNorm();
    bool rewritten = false;
    if (fmag2 > f_crit * f_crit) {
      out.rolling = true;
      if (Convention::empty_history_capped_gives_zero && xi.squaredNorm() == Real(0)) {
        fr.setZero();
      } else {
        fr *= f_crit / std::sqrt(fmag2);
        xi = -(fr + c.gamma_R * vr) / c.k_R;
        rewritten = true;
      }
    }
    if (Update || (Convention::cap_rewrite_at_setup && rewritten)) {
      Eigen::Map<vec3<Real>> stored(history);
      stored = xi;
    }
    const vec3<Real> tor = reff * s.n.cross(fr);
    out.torque_i += tor;
    out.torque_j -= tor;
  }
  /// Equivalent torsional stiffness k_R R_eff^2 (torque per radian of relative rolling rotation).
  static Real stiffness(const coeffs& c, const pair_state<Real>& s) noexcept {
    const Real reff = s.r_eff;
    return c.k_R * reff * reff;
  }
  static Real energy(const coeffs& c, const pair_state<Real>&, const Real* history) noexcept {
    return Real(0.5) * c.k_R * (history[0] * history[0] + history[1] * history[1] + history[2] * history[2]);
  }
};

}  // namespace gelmech::contact::rolling
