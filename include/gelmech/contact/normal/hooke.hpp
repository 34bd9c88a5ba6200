// Normal piece: Hookean repulsion F_n^e = k_n delta while the spheres overlap (the seed's F_N^e = -k_n delta_n).
#pragma once

#include <cstddef>

#include "gelmech/contact/lanes.hpp"
#include "gelmech/contact/types.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::contact::normal {

template <class Real>
struct hooke {
  using real = Real;
  static constexpr std::size_t history_size = 0;
  static constexpr bool present = true;
  struct params {
    Real k_n;  ///< normal stiffness [force/length]; 1 in reduced units
  };
  struct coeffs {
    Real k_n;
  };
  static coeffs mix(const params& p) {
    require_positive("gelmech::contact::normal::hooke", "k_n", p.k_n);
    return {p.k_n};
  }
  /// Sets the elastic normal force; delta > 0 is the caller's contract (GELMECH_ASSERT in the kernel).
  static void apply(const coeffs& c, const pair_state<Real>& s, force_torque<Real>& out) noexcept {
    out.fn_elastic = c.k_n * s.delta;
  }
#if GELMECH_HAS_LANES
  static constexpr bool lanes_supported = true;
  template <int W>
  GELMECH_ALWAYS_INLINE static void apply_lanes(const coeffs& c, const lane_state<Real, W>& s, lane_out<Real, W>& out) noexcept {
    out.fn_elastic = c.k_n * s.delta;
  }
#endif
  /// Tangent stiffness dF_n^e/d delta at overlap delta [force/length]: k_n at every overlap.
  static Real stiffness(const coeffs& c, Real /*delta*/) noexcept { return c.k_n; }
  /// Elastic energy stored in the normal spring, k_n delta^2 / 2.
  static Real energy(const coeffs& c, Real delta) noexcept { return Real(0.5) * c.k_n * delta * delta; }
};

}  // namespace gelmech::contact::normal
