// Damping piece "none": no viscous forces. An empty type: no storage, no instructions.
#pragma once

#include <cstddef>

#include "gelmech/contact/lanes.hpp"
#include "gelmech/contact/types.hpp"

namespace gelmech::contact::damping {

template <class Real>
struct none {
  static constexpr std::size_t history_size = 0;
  static constexpr bool present = false;
  struct params {};
  struct coeffs {};
  static coeffs mix(const params&) { return {}; }
  static void apply(const coeffs&, const pair_state<Real>&, force_torque<Real>&) noexcept {}
  /// Tangential damping coefficient (times m_eff) handed to the tangential piece.
  static constexpr Real tangential(const coeffs&, const pair_state<Real>&) noexcept { return Real(0); }
#if GELMECH_HAS_LANES
  static constexpr bool lanes_supported = true;
  template <int W>
  GELMECH_ALWAYS_INLINE static void apply_lanes(const coeffs&, const lane_state<Real, W>&, lane_out<Real, W>&) noexcept {}
  template <int W>
  GELMECH_ALWAYS_INLINE static lanes::pack<Real, W> tangential_lanes(const coeffs&, const lane_state<Real, W>&) noexcept {
    return lanes::pack<Real, W>{};
  }
#endif
};

}  // namespace gelmech::contact::damping
