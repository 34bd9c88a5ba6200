// Damping piece "none": no viscous forces. An empty type: no storage, no instructions.
#pragma once

#include <cstddef>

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
};

}  // namespace gelmech::contact::damping
