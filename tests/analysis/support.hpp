// Helpers shared by the analysis tests.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "gelmech/core/error.hpp"

namespace analysis_test {

/// The message of the gelmech::invalid_argument that f throws ("" if it throws nothing or something else).
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const gelmech::invalid_argument& e) {
    return e.what();
  } catch (...) {
    return "<other exception>";
  }
  return "";
}

/// |x - ref| <= k eps |ref| (or k eps when ref = 0).
template <class T>
bool close_ulps(T x, long double ref, long double k) {
  const long double eps = std::numeric_limits<T>::epsilon();
  const long double scale = ref == 0 ? 1.0L : std::fabs(ref);
  return std::fabs(static_cast<long double>(x) - ref) <= k * eps * scale;
}

}  // namespace analysis_test
