// Per-contact elastic energies of a DEM system (normal + tangential + rolling springs, Law::energy), and their
// changes between two states matched by particle ids: the input of the load-bearing fraction (seed, RESULTS AND
// DISCUSSION, Mechanical Properties, Fig. 8: "both the tangential and normal forces were accounted for").
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "gelmech/core/error.hpp"

namespace gelmech::analysis {

template <class Real>
struct contact_energy {
  std::size_t i = 0, j = 0;           ///< particle indices in the system's arrays
  std::int64_t id_i = 0, id_j = 0;    ///< their user ids
  Real normal = 0, tangential = 0, rolling = 0;  ///< spring energies [k_n D^2]
  Real elastic() const noexcept { return normal + tangential + rolling; }
};

/// Every contact of `sys` (any gelmech::dem::system: for_each_contact, coeffs(), state(), law_type) with its
/// elastic energies. The cohesive potential -F0 delta is not elastic and is left out, as in the seed's
/// "both the tangential and normal forces were accounted for".
template <class System>
std::vector<contact_energy<typename System::real>> contact_energies(const System& sys) {
  using Real = typename System::real;
  using Law = typename System::law_type;
  std::vector<contact_energy<Real>> out;
  const auto& ids = sys.state().id;
  sys.for_each_contact([&](std::size_t i, std::size_t j, const auto& s, const auto&, const Real* history) {
    const auto e = Law::energy(sys.coeffs(), s, history);
    contact_energy<Real> c;
    c.i = i;
    c.j = j;
    c.id_i = ids[i];
    c.id_j = ids[j];
    c.normal = e.normal;
    c.tangential = e.tangential;
    c.rolling = e.rolling;
    out.push_back(c);
  });
  return out;
}

template <class Real>
struct contact_change {
  std::size_t i = 0, j = 0;         ///< particle indices (of the later state; of the earlier for contacts that opened)
  std::int64_t id_i = 0, id_j = 0;
  Real before = 0, after = 0;       ///< elastic energies [k_n D^2] (0 where the contact does not exist)
  Real rise() const noexcept { return after - before; }
};

/// Elastic-energy change of every contact between two states, matched by the (unordered) pair of ids. A contact
/// only in `after` (it closed) rises from 0; one only in `before` (it opened) falls to 0. Order: the contacts of
/// `after` in their order, then those that opened. Indices are those of each state: identical unless the system
/// sorted its arrays in between (settings.sort_every). A pair listed twice in one state (or a particle in contact
/// with itself) is an error: gelmech::invalid_argument names the entry and its ids.
template <class Real>
std::vector<contact_change<Real>> energy_changes(const std::vector<contact_energy<Real>>& before,
                                                 const std::vector<contact_energy<Real>>& after) {
  constexpr const char* where = "gelmech::analysis::energy_changes";
  using pair_key = std::pair<std::int64_t, std::int64_t>;
  auto key = [](const contact_energy<Real>& c) {
    return c.id_i < c.id_j ? std::make_pair(c.id_i, c.id_j) : std::make_pair(c.id_j, c.id_i);
  };
  auto check_unique = [&](const char* name, const std::vector<contact_energy<Real>>& v,
                          std::map<pair_key, std::size_t>& index) {
    for (std::size_t k = 0; k < v.size(); ++k) {
      const std::string nm = std::string(name) + "[" + std::to_string(k) + "].id_j";
      if (v[k].id_i == v[k].id_j) throw_invalid_argument(where, nm.c_str(), v[k].id_j, "must differ from id_i");
      const auto ins = index.emplace(key(v[k]), k);
      if (!ins.second) {
        const std::string req = "with id_i = " + std::to_string(v[k].id_i) + " repeats the pair of " + name + "[" +
                                std::to_string(ins.first->second) + "] (each contact once per state)";
        throw_invalid_argument(where, nm.c_str(), v[k].id_j, req.c_str());
      }
    }
  };
  std::map<pair_key, std::size_t> index, seen_after;
  check_unique("before", before, index);
  check_unique("after", after, seen_after);
  std::vector<bool> matched(before.size(), false);
  std::vector<contact_change<Real>> out;
  out.reserve(after.size());
  for (const auto& a : after) {
    contact_change<Real> c{a.i, a.j, a.id_i, a.id_j, Real(0), a.elastic()};
    const auto it = index.find(key(a));
    if (it != index.end()) {
      c.before = before[it->second].elastic();
      matched[it->second] = true;
    }
    out.push_back(c);
  }
  for (std::size_t k = 0; k < before.size(); ++k)
    if (!matched[k]) {
      const auto& b = before[k];
      out.push_back({b.i, b.j, b.id_i, b.id_j, b.elastic(), Real(0)});
    }
  return out;
}

}  // namespace gelmech::analysis
