// Damping piece: viscous normal damping F_n^d = -gamma_n m_eff v_n (LIGGGHTS' `gamman` and LAMMPS'
// `damping mass_velocity` convention: gamma per unit effective mass, [1/time]), and optional tangential damping
// -gamma_t m_eff v_t, applied by the tangential piece. The seed damps the normal direction only (gamma_t = 0).
// Also: the analytic restitution and collision time of a Hookean contact with this damping, and their inverse.
#pragma once

#include <cmath>
#include <cstddef>

#include <boost/math/constants/constants.hpp>

#include "gelmech/contact/detail/vector_ops.hpp"
#include "gelmech/contact/lanes.hpp"
#include "gelmech/contact/types.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::contact::damping {

template <class Real>
struct viscous {
  static constexpr std::size_t history_size = 0;
  static constexpr bool present = true;
  struct params {
    Real gamma_n;       ///< normal damping per unit effective mass [1/t]
    Real gamma_t = 0;   ///< tangential damping per unit effective mass [1/t]; the seed: 0
  };
  struct coeffs {
    Real gamma_n, gamma_t;
  };
  static coeffs mix(const params& p) {
    require_nonnegative("gelmech::contact::damping::viscous", "gamma_n", p.gamma_n);
    require_nonnegative("gelmech::contact::damping::viscous", "gamma_t", p.gamma_t);
    return {p.gamma_n, p.gamma_t};
  }
  static void apply(const coeffs& c, const pair_state<Real>& s, force_torque<Real>& out) noexcept {
    out.fn_damping = -c.gamma_n * s.m_eff * detail::dot3(s.v_rel, s.n);
  }
  static Real tangential(const coeffs& c, const pair_state<Real>& s) noexcept { return c.gamma_t * s.m_eff; }
  /// The rates per unit effective mass (gamma_n, gamma_t) [1/t], for the time step.
  static damping_rates<Real> rates(const coeffs& c) noexcept { return {c.gamma_n, c.gamma_t}; }
#if GELMECH_HAS_LANES
  static constexpr bool lanes_supported = true;
  template <int W>
  GELMECH_ALWAYS_INLINE static void apply_lanes(const coeffs& c, const lane_state<Real, W>& s, lane_out<Real, W>& out) noexcept {
    out.fn_damping = -c.gamma_n * s.m_eff * lanes::dot(s.v_rel, s.n);
  }
// (returns a pack: GCC's -Wpsabi notes how a 32-byte pack would be returned without AVX; always inlined, it is
// never returned across a call)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
  template <int W>
  GELMECH_ALWAYS_INLINE static lanes::pack<Real, W> tangential_lanes(const coeffs& c,
                                                                      const lane_state<Real, W>& s) noexcept {
    return c.gamma_t * s.m_eff;
  }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif
};

/// Undamped angular frequency of a Hookean pair, sqrt(k_n/m_eff).
template <class Real>
Real natural_frequency(Real k_n, Real m_eff) {
  require_positive("gelmech::contact::damping::natural_frequency", "k_n", k_n);
  require_positive("gelmech::contact::damping::natural_frequency", "m_eff", m_eff);
  return std::sqrt(k_n / m_eff);
}

/// Duration of a head-on collision of a Hookean pair with viscous damping gamma_n (underdamped):
/// m_eff delta'' + gamma_n m_eff delta' + k_n delta = 0, t_c = pi / sqrt(k_n/m_eff - gamma_n^2/4).
template <class Real>
Real collision_time(Real k_n, Real gamma_n, Real m_eff) {
  const Real w0 = natural_frequency(k_n, m_eff);
  require_nonnegative("gelmech::contact::damping::collision_time", "gamma_n", gamma_n);
  const Real h = gamma_n / 2;
  if (!(h < w0)) throw_invalid_argument("gelmech::contact::damping::collision_time", "gamma_n", gamma_n,
                                        "must be < 2 sqrt(k_n/m_eff) (overdamped contacts never separate)");
  // w0^2 - h^2 = (w0 - h)(w0 + h): no cancellation as h -> w0.
  return boost::math::constants::pi<Real>() / std::sqrt((w0 - h) * (w0 + h));
}

/// Normal coefficient of restitution e = exp(-gamma_n t_c / 2) of the same contact (it ends when delta = 0).
template <class Real>
Real restitution(Real k_n, Real gamma_n, Real m_eff) {
  return std::exp(-gamma_n * collision_time(k_n, gamma_n, m_eff) / 2);
}

/// gamma_n that gives restitution e in (0, 1]: gamma_n = -2 ln(e) w0 / sqrt(pi^2 + ln^2 e).
template <class Real>
Real gamma_n_for_restitution(Real e, Real k_n, Real m_eff) {
  if (!(e > Real(0) && e <= Real(1)))
    throw_invalid_argument("gelmech::contact::damping::gamma_n_for_restitution", "e", e, "must lie in (0, 1]");
  const Real w0 = natural_frequency(k_n, m_eff);
  const Real l = std::log(e);
  return -2 * l * w0 / std::hypot(boost::math::constants::pi<Real>(), l);
}

/// k_n that gives collision time t_c together with restitution e: k_n = m_eff (pi^2 + ln^2 e) / t_c^2.
template <class Real>
Real k_n_for_collision(Real t_c, Real e, Real m_eff) {
  require_positive("gelmech::contact::damping::k_n_for_collision", "t_c", t_c);
  require_positive("gelmech::contact::damping::k_n_for_collision", "m_eff", m_eff);
  if (!(e > Real(0) && e <= Real(1)))
    throw_invalid_argument("gelmech::contact::damping::k_n_for_collision", "e", e, "must lie in (0, 1]");
  const Real l = std::log(e);
  const Real pi = boost::math::constants::pi<Real>();
  return m_eff * (pi * pi + l * l) / (t_c * t_c);
}

}  // namespace gelmech::contact::damping
