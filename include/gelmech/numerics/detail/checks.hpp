// Internals of gelmech::numerics (and of gelmech::analysis, which uses them): argument checks on data arrays.
// Messages name the function, the array element and its value, as gelmech::invalid_argument does everywhere:
// "...: strain[3] = nan must be finite".
// Not for users: names here may change without notice.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/numerics/real.hpp"

namespace gelmech::numerics::detail {

using ::gelmech::numerics::check_real;

/// Keeps a parameter out of template argument deduction, so f(strain, stress, 0.001) works for float data too.
template <class T>
struct type_identity {
  using type = T;
};
template <class T>
using nondeduced = typename type_identity<T>::type;

inline std::string indexed(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

/// a.size() == b.size(): "<where>: stress.size() = 4 must equal strain.size() = 5".
template <class A, class B>
void require_same_size(const char* where, const char* name_a, const A& a, const char* name_b, const B& b) {
  if (a.size() != b.size()) {
    const std::string req = std::string("must equal ") + name_b + ".size() = " + std::to_string(b.size());
    const std::string nm = std::string(name_a) + ".size()";
    throw_invalid_argument(where, nm.c_str(), a.size(), req.c_str());
  }
}

/// a.size() >= n.
template <class A>
void require_min_size(const char* where, const char* name, const A& a, std::size_t n, const char* why) {
  if (a.size() < n) {
    const std::string req = "must be >= " + std::to_string(n) + " (" + why + ")";
    const std::string nm = std::string(name) + ".size()";
    throw_invalid_argument(where, nm.c_str(), a.size(), req.c_str());
  }
}

/// Every element finite.
template <class Real>
void require_all_finite(const char* where, const char* name, const std::vector<Real>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) throw_invalid_argument(where, indexed(name, i).c_str(), v[i], "must be finite");
}

/// Every element finite and > 0.
template <class Real>
void require_all_positive(const char* where, const char* name, const std::vector<Real>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] > Real(0)) || !std::isfinite(v[i]))
      throw_invalid_argument(where, indexed(name, i).c_str(), v[i], "must be finite and > 0");
}

/// Every element finite and >= 0.
template <class Real>
void require_all_nonnegative(const char* where, const char* name, const std::vector<Real>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(v[i] >= Real(0)) || !std::isfinite(v[i]))
      throw_invalid_argument(where, indexed(name, i).c_str(), v[i], "must be finite and >= 0");
}

/// Finite and strictly increasing: "<where>: strain[3] = 0.002 must be > strain[2] = 0.003 (strictly increasing)".
template <class Real>
void require_increasing(const char* where, const char* name, const std::vector<Real>& v) {
  require_all_finite(where, name, v);
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) {
      const std::string req = "must be > " + indexed(name, i - 1) + " = " + gelmech::detail::format_value(v[i - 1]) +
                              " (" + name + " must increase strictly)";
      throw_invalid_argument(where, indexed(name, i).c_str(), v[i], req.c_str());
    }
}

}  // namespace gelmech::numerics::detail
