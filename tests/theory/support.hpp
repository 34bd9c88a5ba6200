// Helpers shared by the theory tests: the mpmath reference table (tests/reference/theory/reference.txt, made by
// make_reference.py), relative errors measured in units of the type's epsilon, and exception messages.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "gelmech/core/error.hpp"

namespace theory_test {

/// A row of the reference table: its fields after the section name and class.
struct row {
  std::string cls;
  std::vector<std::string> f;
};

/// Rows of `section` whose inputs are exactly representable in T (class f: all; d: double, long double; l: long double).
template <class T>
std::vector<row> reference_rows(const std::string& section) {
  static_assert(std::is_floating_point_v<T>);
  const std::string path = std::string(GELMECH_TEST_SOURCE_DIR) + "/reference/theory/reference.txt";
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot open " << path);
  std::vector<row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string sec, cls, tok;
    ls >> sec >> cls;
    if (sec != section) continue;
    const bool usable = cls == "f" || (cls == "d" && !std::is_same_v<T, float>) ||
                        (cls == "l" && std::is_same_v<T, long double> && std::numeric_limits<long double>::digits >= 64);
    if (!usable) continue;
    row r{cls, {}};
    while (ls >> tok) r.f.push_back(tok);
    rows.push_back(r);
  }
  REQUIRE_MESSAGE(!rows.empty(), "no reference rows for section " << section);
  return rows;
}

/// Correctly rounded conversion of a decimal string to T.
template <class T>
T parse(const std::string& s) {
  if constexpr (std::is_same_v<T, float>) {
    return std::strtof(s.c_str(), nullptr);
  } else if constexpr (std::is_same_v<T, double>) {
    return std::strtod(s.c_str(), nullptr);
  } else {
    return std::strtold(s.c_str(), nullptr);
  }
}

/// The reference value as long double (for error measurement; it carries 40 digits, long double keeps 19).
inline long double parse_ref(const std::string& s) { return std::strtold(s.c_str(), nullptr); }

/// |x - ref| / |ref| in units of epsilon of T ("ulps" below); 0/0 counts as 0; ref = 0 uses the absolute error.
template <class T>
long double ulps(T x, long double ref) {
  const long double eps = std::numeric_limits<T>::epsilon();
  const long double diff = std::fabs(static_cast<long double>(x) - ref);
  if (diff == 0) return 0;
  if (ref == 0) return diff / eps;
  return diff / (std::fabs(ref) * eps);
}

template <class T>
constexpr long double eps_of() {
  return std::numeric_limits<T>::epsilon();
}

template <class T>
std::string type_name() {
  if constexpr (std::is_same_v<T, float>) return "float";
  if constexpr (std::is_same_v<T, double>) return "double";
  return "long double";
}

/// The message of the gelmech::invalid_argument that f throws, or "<no exception>".
template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const gelmech::invalid_argument& e) {
    return e.what();
  }
  return "<no exception>";
}

}  // namespace theory_test
