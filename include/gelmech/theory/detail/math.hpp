// Internals of gelmech::theory: the supported Real types, constants, and argument-check shorthands.
// Not for users: names here may change without notice.
#pragma once

#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <type_traits>

#include "gelmech/core/error.hpp"
#include "gelmech/numerics/real.hpp"

namespace gelmech::theory::detail {

/// The theory module is written for the three IEEE-like built-in types (see docs/theory.md, "Accuracy").
using ::gelmech::numerics::check_real;

template <class Real>
constexpr Real half_pi() {
  return boost::math::constants::half_pi<Real>();
}
template <class Real>
constexpr Real pi() {
  return boost::math::constants::pi<Real>();
}

template <class Real>
constexpr Real sq(Real x) {
  return x * x;
}

/// value must be finite and < bound (bound named in the message): "d_f = 3 must be finite and < d = 3".
template <class Real>
void require_less(const char* where, const char* name, Real value, const char* bound_name, Real bound) {
  if (!(value < bound) || !std::isfinite(value)) {
    const std::string req =
        std::string("must be finite and < ") + bound_name + " = " + gelmech::detail::format_value(bound);
    throw_invalid_argument(where, name, value, req.c_str());
  }
}

/// The rolling-resistance switch m of Eq. (19): 1 (sliding only) or 2 (rolling and sliding).
inline void require_m(const char* where, int m) {
  if (m != 1 && m != 2) throw_invalid_argument(where, "m", m, "must be 1 (sliding only) or 2 (rolling and sliding)");
}

}  // namespace gelmech::theory::detail

namespace gelmech::theory::detail {

/// values[i] must be finite and > 0: "x[3] = -1 must be finite and > 0".
template <class Real>
void require_positive_at(const char* where, const char* name, std::size_t i, Real value) {
  if (!(value > Real(0)) || !std::isfinite(value)) {
    const std::string indexed = std::string(name) + "[" + std::to_string(i) + "]";
    throw_invalid_argument(where, indexed.c_str(), value, "must be finite and > 0");
  }
}

/// pi/2 - half_pi<Real>(): the rounding error of pi/2 in Real, so that pi/2 - theta = (hi - theta) + lo keeps its
/// relative accuracy for theta near pi/2 (hi - theta is exact there by Sterbenz's lemma).
template <class Real>
constexpr Real half_pi_lo() {
  if constexpr (std::is_same_v<Real, float>) {
    return -4.371139000186242830836025e-8f;
  } else if constexpr (std::is_same_v<Real, double>) {
    return 6.12323399573676588613033e-17;
  } else {
    static_assert(std::numeric_limits<long double>::digits == 64 || std::numeric_limits<long double>::digits == 53 ||
                      std::numeric_limits<long double>::digits == 113,
                  "gelmech::theory: unknown long double format");
    if constexpr (std::numeric_limits<long double>::digits == 64) {
      return -2.508278806334166011778664e-20L;
    } else if constexpr (std::numeric_limits<long double>::digits == 53) {
      return 6.12323399573676588613033e-17L;
    } else {
      return 4.335905065061890512398522e-35L;  // binary128: pi/2 - RN(pi/2)
    }
  }
}

/// pi/2 - theta to a few ulps of the result, also for theta within ulps of pi/2.
template <class Real>
Real complement(Real theta) {
  return (half_pi<Real>() - theta) + half_pi_lo<Real>();
}

}  // namespace gelmech::theory::detail
