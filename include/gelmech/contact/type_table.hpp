// Per-type-pair coefficients of a contact law: several materials in one scene, as LIGGGHTS' `peratomtypepair`
// properties and LAMMPS' `pair_coeff i j` give them. Each unordered pair of types (a, b) has its own law
// parameters, mixed once (Law::mix validates them); the table is symmetric by construction, and a pair never set
// is refused where the table is used (complete()), naming it. Types are 0-based (an engine's type t is t - 1).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "gelmech/core/error.hpp"

namespace gelmech::contact {

template <class Law>
class type_table {
 public:
  using law_type = Law;
  using params = typename Law::params;
  using coeffs = typename Law::coeffs;
  /// Largest number of types (the engines' inputs give each pair; 64 types are 2080 pairs).
  static constexpr int max_types = 64;

  /// One material: every pair has the coefficients of p (what a system built from Law::params uses).
  static type_table uniform(const params& p) {
    type_table t(1);
    t.set(0, 0, p);
    return t;
  }
  /// One material from coefficients mixed already (Law::mix(params), which validated them).
  static type_table of_coeffs(const coeffs& c) {
    type_table t(1);
    t.table_[0] = c;
    t.set_[0] = 1;
    return t;
  }
  /// `types` materials, no pair set yet: set(a, b, params) each unordered pair before use.
  explicit type_table(int types) : n_(types) {
    if (types < 1 || types > max_types)
      throw_invalid_argument("gelmech::contact::type_table", "types", types,
                             ("must lie in [1, " + std::to_string(max_types) + "]").c_str());
    table_.resize(std::size_t(n_) * std::size_t(n_));
    set_.assign(table_.size(), 0);
  }

  /// The coefficients of pairs of types a and b (and b and a). Throws gelmech::invalid_argument for a type out of
  /// range or parameters Law::mix refuses (its message names the parameter and the type pair).
  type_table& set(int a, int b, const params& p) {
    check_type("a", a);
    check_type("b", b);
    coeffs c;
    try {
      c = Law::mix(p);
    } catch (const invalid_argument& e) {
      throw invalid_argument(std::string(e.what()) + " (type pair " + std::to_string(a) + ", " + std::to_string(b) +
                             " of gelmech::contact::type_table)");
    }
    for (const std::size_t k : {index(a, b), index(b, a)}) {
      table_[k] = c;
      set_[k] = 1;
    }
    return *this;
  }

  int types() const noexcept { return n_; }
  /// Whether every pair has been set.
  bool complete() const noexcept {
    for (const char s : set_)
      if (!s) return false;
    return true;
  }
  /// Throws gelmech::invalid_argument naming the first pair that was not set.
  void require_complete(const char* where) const {
    for (int a = 0; a < n_; ++a)
      for (int b = a; b < n_; ++b)
        if (!set_[index(a, b)])
          throw invalid_argument(std::string(where) + ": the type pair (" + std::to_string(a) + ", " +
                                 std::to_string(b) + ") of the contact law's type_table has no coefficients: set it");
  }
  /// The mixed coefficients of pair (a, b); a and b must be valid types of a complete table.
  const coeffs& operator()(int a, int b) const noexcept { return table_[index(a, b)]; }
  /// The same by flat index a * types() + b (the DEM kernel caches it per neighbour entry).
  const coeffs& at_index(std::size_t k) const noexcept { return table_[k]; }
  std::size_t index(int a, int b) const noexcept { return std::size_t(a) * std::size_t(n_) + std::size_t(b); }

 private:
  int n_ = 1;
  std::vector<coeffs> table_;
  std::vector<char> set_;

  void check_type(const char* name, int t) const {
    if (t < 0 || t >= n_)
      throw_invalid_argument("gelmech::contact::type_table::set", name, t,
                             ("must lie in [0, " + std::to_string(n_ - 1) + "]: the table has " + std::to_string(n_) +
                              " types")
                                 .c_str());
  }
};

}  // namespace gelmech::contact
