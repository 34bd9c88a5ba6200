// Tangential piece: the Cundall-Strack history spring. The elastic tangential force is -k_t s, s the stored
// elastic part of the relative tangential displacement of the contact points, bounded by Coulomb's
// |F_t| <= mu F_cap (the seed: "sliding takes place when F_T >= mu F_N^e"). How s is carried between steps,
// whether damping enters the capped force and which normal force is F_cap come from the Convention
// (see convention.hpp and docs/contact.md).
#pragma once

#include <cmath>
#include <cstddef>

#include "gelmech/contact/convention.hpp"
#include "gelmech/contact/detail/vector_ops.hpp"
#include "gelmech/contact/lanes.hpp"
#include "gelmech/contact/types.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::contact::tangential {

template <class Real, class Convention = seed_convention>
struct cundall_strack {
  using convention = Convention;
  static constexpr std::size_t history_size = 3;  ///< the spring displacement s [D]
  static constexpr bool present = true;
  struct params {
    Real k_t;  ///< tangential stiffness [force/length]; the seed: k_t/k_n = 1
    Real mu;   ///< Coulomb friction coefficient; the seed: 0.5
  };
  struct coeffs {
    Real k_t, mu;
  };
  static coeffs mix(const params& p) {
    require_positive("gelmech::contact::tangential::cundall_strack", "k_t", p.k_t);
    require_nonnegative("gelmech::contact::tangential::cundall_strack", "mu", p.mu);
    return {p.k_t, p.mu};
  }

  /// Stiffness of the tangential spring [force/length] (the time step's k_t; epsd2's k_r = k_t lever^2).
  static Real stiffness(const coeffs& c) noexcept { return c.k_t; }

  /// Relative tangential velocity of the contact points (i minus j).
  static vec3<Real> slip_velocity(const pair_state<Real>& s) noexcept {
    Real lever_i = s.radius_i, lever_j = s.radius_j;
    if constexpr (Convention::contact_radius_velocity) {
      lever_i -= Real(0.5) * s.delta;
      lever_j -= Real(0.5) * s.delta;
    }
    const vec3<Real> wr = lever_i * s.omega_i + lever_j * s.omega_j;
    return s.v_rel - detail::dot3(s.v_rel, s.n) * s.n - detail::cross3(wr, s.n);
  }

  /// damp_t = gamma_t m_eff [force/velocity]; cap = normal force bounding friction (>= 0) [force].
  /// Update = false evaluates the force from the stored spring without advancing or rewriting it (the engines'
  /// setup force computation at step 0).
  template <bool Update = true>
  GELMECH_ALWAYS_INLINE static void apply(const coeffs& c, const pair_state<Real>& s, Real damp_t, Real cap,
                                          Real* history, force_torque<Real>& out) noexcept {
    apply_contact<Update, false>(c, s, damp_t, cap, history, out);
  }
  /// The contact of a sphere (i) with a plane wall (dem::plane_wall): as apply(), with the convention's wall
  /// lever for the torque (LAMMPS' fix wall/gran: the full radius R).
  template <bool Update = true>
  GELMECH_ALWAYS_INLINE static void apply_wall(const coeffs& c, const pair_state<Real>& s, Real damp_t, Real cap,
                                               Real* history, force_torque<Real>& out) noexcept {
    apply_contact<Update, true>(c, s, damp_t, cap, history, out);
  }

 private:
  template <bool Update, bool Wall>
  GELMECH_ALWAYS_INLINE static void apply_contact(const coeffs& c, const pair_state<Real>& s, Real damp_t, Real cap,
                                                  Real* history, force_torque<Real>& out) noexcept {
    const vec3<Real> vt = slip_velocity(s);
    const Real f_crit = c.mu * cap;
    vec3<Real> h = Eigen::Map<const vec3<Real>>(history);
    if constexpr (Update) {
      if constexpr (Convention::tangential_update == history_update::rotate_then_increment) {
        if constexpr (Convention::frame_update_threshold) {
          detail::lammps_frame_update(h, s.n, c.k_t, f_crit);
        } else {
          detail::rotate_into_plane(h, s.n);
        }
        h += vt * s.dt;
      } else {
        h = detail::tangent_part(vec3<Real>(h + vt * s.dt), s.n);
      }
    }
    vec3<Real> ft;
    bool rewritten = false;
    if constexpr (Convention::damping_in_trial_force) {
      ft = -c.k_t * h - damp_t * vt;
      const Real fmag2 = detail::norm2(ft);
      if (fmag2 > f_crit * f_crit) {
        out.sliding = true;
        if (Convention::empty_history_capped_gives_zero && detail::norm2(h) == Real(0)) {
          ft.setZero();  // LAMMPS: a zero spring with damping above the cap gives no tangential force
        } else {
          ft *= f_crit / std::sqrt(fmag2);
          h = -(ft + damp_t * vt) / c.k_t;
          rewritten = true;
        }
      }
    } else {
      // Spring-only Coulomb test; damping only while sticking (LIGGGHTS 3.8.0).
      ft = -c.k_t * h;
      const Real fmag2 = detail::norm2(ft);
      if (fmag2 > f_crit * f_crit) {
        h *= f_crit / std::sqrt(fmag2);
        ft = -c.k_t * h;
        out.sliding = true;
        rewritten = true;
      } else {
        ft -= damp_t * vt;
      }
    }
    if (Update || (Convention::cap_rewrite_at_setup && rewritten)) {
      Eigen::Map<vec3<Real>> stored(history);
      stored = h;
    }
    out.force += ft;
    const vec3<Real> tor = detail::cross3(s.n, ft);
    if constexpr (Wall && Convention::wall_torque_full_radius) {
      out.torque_i -= s.radius_i * tor;
    } else {
      out.torque_i -= (s.radius_i - Real(0.5) * s.delta) * tor;
    }
    out.torque_j -= (s.radius_j - Real(0.5) * s.delta) * tor;
  }

 public:
#if GELMECH_HAS_LANES
  /// The lane form covers the objective conventions (rotate-then-increment, damping in the trial force, no engine
  /// quirks): the seed's. Laws in the engines' conventions use the scalar path.
  static constexpr bool lanes_supported =
      Convention::tangential_update == history_update::rotate_then_increment && Convention::damping_in_trial_force &&
      !Convention::frame_update_threshold && !Convention::empty_history_capped_gives_zero;

  /// apply<true> for W contacts; history[l] + offset holds contact l's spring. Lane l is bitwise apply()'s result.
  template <int W>
  GELMECH_ALWAYS_INLINE static void apply_lanes(const coeffs& c, const lane_state<Real, W>& s, lanes::pack<Real, W> damp_t,
                                                lanes::pack<Real, W> cap, Real* const* history, std::size_t offset,
                                                lane_out<Real, W>& out) noexcept {
    static_assert(lanes_supported, "cundall_strack::apply_lanes: this convention has no lane form");
    using P = lanes::pack<Real, W>;
    using V = lanes::v3<P>;
    P lever_i = s.radius_i, lever_j = s.radius_j;
    if constexpr (Convention::contact_radius_velocity) {
      lever_i -= Real(0.5) * s.delta;
      lever_j -= Real(0.5) * s.delta;
    }
    const V wr = lever_i * s.omega_i + lever_j * s.omega_j;
    const V vt = (s.v_rel - lanes::dot(s.v_rel, s.n) * s.n) - lanes::cross(wr, s.n);
    const P f_crit = c.mu * cap;
    V h = lanes::gather3<Real, W>(history, offset);
    lanes::rotate_into_plane(h, s.n);
    h += s.dt * vt;
    V ft = -c.k_t * h - damp_t * vt;
    const P fmag2 = lanes::squared_norm(ft);
    const auto sliding = fmag2 > f_crit * f_crit;
    if (lanes::any(sliding)) {
      const V ft_capped = (f_crit / lanes::sqrt(fmag2)) * ft;
      const V h_capped = {-(ft_capped.x + damp_t * vt.x) / c.k_t, -(ft_capped.y + damp_t * vt.y) / c.k_t,
                          -(ft_capped.z + damp_t * vt.z) / c.k_t};
      ft = lanes::where(sliding, ft_capped, ft);
      h = lanes::where(sliding, h_capped, h);
    }
    lanes::scatter3<Real, W>(h, history, offset);
    out.force += ft;
    const V tor = lanes::cross(s.n, ft);
    out.torque_i -= (s.radius_i - Real(0.5) * s.delta) * tor;
    out.torque_j -= (s.radius_j - Real(0.5) * s.delta) * tor;
  }
#endif

  /// Elastic energy in the tangential spring, k_t |s|^2 / 2.
  static Real energy(const coeffs& c, const Real* history) noexcept {
    return Real(0.5) * c.k_t * (history[0] * history[0] + history[1] * history[1] + history[2] * history[2]);
  }
};

}  // namespace gelmech::contact::tangential
