// gelmech's exception types and the argument checks every module's setup code uses.
// Messages name the function, the parameter and its value: "gelmech::contact::hooke: k_n = -1 must be > 0".
#pragma once

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>

namespace gelmech {

/// Thrown by setup code for a parameter outside its domain (negative stiffness, NaN, phi outside (0,1), ...).
class invalid_argument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Thrown when a computation cannot proceed (an unsafe time step, a lost particle, an I/O failure).
class runtime_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {

/// Shortest round-trip text of a value: enough digits that the reader sees exactly what was passed.
template <class T>
std::string format_value(const T& value) {
  std::ostringstream os;
  if constexpr (std::is_floating_point_v<T>) {
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
    // std::to_chars: the shortest text that reads back exactly, in fixed or scientific form, whichever is
    // shorter ("10", not "1e+01"; "1e-300").
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    if (r.ec == std::errc()) return std::string(buf, r.ptr);
#endif
    os.precision(std::numeric_limits<T>::max_digits10);
    os << value;
    std::string s = os.str();
    // Prefer the short form when it reads back to the same value (-1 rather than -1.0000000000000000).
    for (int p = 1; p < std::numeric_limits<T>::max_digits10; ++p) {
      std::ostringstream shorter;
      shorter.precision(p);
      shorter << value;
      std::istringstream back(shorter.str());
      long double parsed = 0;
      back >> parsed;
      if (static_cast<T>(parsed) == value) return shorter.str();
    }
    return s;
  } else {
    os << value;
    return os.str();
  }
}

}  // namespace detail

/// Throw gelmech::invalid_argument "<where>: <name> = <value> <requirement>".
template <class T>
[[noreturn]] void throw_invalid_argument(const char* where, const char* name, const T& value,
                                         const char* requirement) {
  throw invalid_argument(std::string(where) + ": " + name + " = " + detail::format_value(value) + " " +
                         requirement);
}

/// value must be finite (not NaN, not infinite).
template <class T>
void require_finite(const char* where, const char* name, T value) {
  if (!std::isfinite(value)) throw_invalid_argument(where, name, value, "must be finite");
}

/// value must be finite and > 0.
template <class T>
void require_positive(const char* where, const char* name, T value) {
  if (!(value > T(0)) || !std::isfinite(value)) throw_invalid_argument(where, name, value, "must be finite and > 0");
}

/// value must be finite and >= 0.
template <class T>
void require_nonnegative(const char* where, const char* name, T value) {
  if (!(value >= T(0)) || !std::isfinite(value)) throw_invalid_argument(where, name, value, "must be finite and >= 0");
}

/// lo < value < hi (open interval); NaN fails.
template <class T>
void require_open_interval(const char* where, const char* name, T value, T lo, T hi) {
  if (!(value > lo && value < hi)) {
    const std::string req = "must lie in (" + detail::format_value(lo) + ", " + detail::format_value(hi) + ")";
    throw_invalid_argument(where, name, value, req.c_str());
  }
}

/// lo <= value <= hi (closed interval); NaN fails.
template <class T>
void require_closed_interval(const char* where, const char* name, T value, T lo, T hi) {
  if (!(value >= lo && value <= hi)) {
    const std::string req = "must lie in [" + detail::format_value(lo) + ", " + detail::format_value(hi) + "]";
    throw_invalid_argument(where, name, value, req.c_str());
  }
}

}  // namespace gelmech
