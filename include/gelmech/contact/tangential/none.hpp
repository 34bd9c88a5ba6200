// Tangential piece "none": frictionless contacts. An empty type: no history, no instructions.
#pragma once

#include <cstddef>

#include "gelmech/contact/types.hpp"

namespace gelmech::contact::tangential {

template <class Real>
struct none {
  static constexpr std::size_t history_size = 0;
  static constexpr bool present = false;
  struct params {};
  struct coeffs {};
  static coeffs mix(const params&) { return {}; }
  template <bool Update = true>
  static void apply(const coeffs&, const pair_state<Real>&, Real, Real, Real*, force_torque<Real>&) noexcept {}
};

}  // namespace gelmech::contact::tangential
