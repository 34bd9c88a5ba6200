// Cohesion piece: the seed's constant central attraction F0, acting only while the spheres overlap
// ("a central constant attraction force F0 acts only when the gap goes to zero"). With Hooke repulsion an
// isolated pair rests at delta = F0/k_n. F0 is the largest tensile force a contact supports.
#pragma once

#include <cstddef>

#include "gelmech/contact/lanes.hpp"
#include "gelmech/contact/types.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::contact::cohesion {

template <class Real>
struct constant {
  static constexpr std::size_t history_size = 0;
  static constexpr bool present = true;
  struct params {
    Real F0;  ///< attraction [force]; the seed uses F0/(k_n D) = 0.005 and 0.025
  };
  struct coeffs {
    Real F0;
  };
  static coeffs mix(const params& p) {
    require_nonnegative("gelmech::contact::cohesion::constant", "F0", p.F0);
    return {p.F0};
  }
  static void apply(const coeffs& c, const pair_state<Real>&, force_torque<Real>& out) noexcept {
    out.fn_cohesion = -c.F0;
  }
#if GELMECH_HAS_LANES
  static constexpr bool lanes_supported = true;
  template <int W>
  GELMECH_ALWAYS_INLINE static void apply_lanes(const coeffs& c, const lane_state<Real, W>&, lane_out<Real, W>& out) noexcept {
    out.fn_cohesion = lanes::broadcast<Real, W>(-c.F0);
  }
#endif
  /// Potential of the attraction, -F0 delta (zero at touching, falls as the overlap grows).
  static Real energy(const coeffs& c, Real delta) noexcept { return -c.F0 * delta; }
};

}  // namespace gelmech::contact::cohesion
