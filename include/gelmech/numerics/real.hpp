// The Real types gelmech's numerical code is written for: the three built-in floating-point types.
#pragma once

#include <type_traits>

namespace gelmech::numerics {

/// Compile-time check that Real is float, double or long double (the types the accuracy of every formula and fit
/// is stated and tested for; docs/theory.md, "Accuracy").
template <class Real>
constexpr void check_real() {
  static_assert(std::is_floating_point_v<Real>, "gelmech is templated on float, double or long double");
}

}  // namespace gelmech::numerics
