// core: the argument checks throw gelmech::invalid_argument with function, parameter and value in the message.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "gelmech/core.hpp"

namespace {
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const gelmech::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}
}  // namespace

TEST_CASE("core::error: message names function, parameter and value") {
  CHECK(message_of([] { gelmech::require_positive("gelmech::contact::hooke", "k_n", -1.0); }) ==
        "gelmech::contact::hooke: k_n = -1 must be finite and > 0");
  CHECK(message_of([] { gelmech::require_positive("f", "x", 0.1); }) == "<no exception>");
  CHECK(message_of([] { gelmech::require_positive("f", "x", 0.1f); }) == "<no exception>");
  CHECK(message_of([] { gelmech::require_nonnegative("f", "mu", -0.25); }) == "f: mu = -0.25 must be finite and >= 0");
  CHECK(message_of([] { gelmech::require_open_interval("f", "phi", 1.0, 0.0, 1.0); }) ==
        "f: phi = 1 must lie in (0, 1)");
  CHECK(message_of([] { gelmech::require_closed_interval("f", "m", 3, 1, 2); }) == "f: m = 3 must lie in [1, 2]");
}

TEST_CASE_TEMPLATE("core::error: NaN and infinity are rejected", T, float, double, long double) {
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  CHECK_THROWS_AS(gelmech::require_positive("f", "x", nan), gelmech::invalid_argument);
  CHECK_THROWS_AS(gelmech::require_positive("f", "x", inf), gelmech::invalid_argument);
  CHECK_THROWS_AS(gelmech::require_nonnegative("f", "x", nan), gelmech::invalid_argument);
  CHECK_THROWS_AS(gelmech::require_finite("f", "x", -inf), gelmech::invalid_argument);
  CHECK_THROWS_AS(gelmech::require_open_interval("f", "x", nan, T(0), T(1)), gelmech::invalid_argument);
  CHECK(message_of([&] { gelmech::require_finite("f", "x", nan); }).find("f: x = ") == 0);
  CHECK_NOTHROW(gelmech::require_finite("f", "x", T(0)));
}

TEST_CASE("core::error: values are printed so that they read back exactly") {
  const double v = 0.1 + 0.2;  // 0.30000000000000004
  const std::string m = message_of([&] { gelmech::require_open_interval("f", "x", v, 0.5, 1.0); });
  CHECK(m.find("x = 0.30000000000000004 ") != std::string::npos);
  CHECK(std::stod(gelmech::detail::format_value(v)) == v);
}
