// The load-bearing set (seed, RESULTS AND DISCUSSION, Mechanical Properties, Fig. 8: "we determined the contacts
// that contribute 95 % of the total elastic energy rise upon an incremental strain ... both the tangential and
// normal forces were accounted for"; Fig. 8 plots the "fraction of load bearing particles"): the fewest contacts
// whose energy rises add up to 95 % of the total rise, as a fraction of the contacts and as the fraction of free
// particles touching one of them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "gelmech/analysis/contact_energies.hpp"
#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::analysis {

/// What "the total elastic energy rise" is when some contacts unload (their energy falls).
enum class rise_total {
  positive,  ///< the sum of the positive rises (default): the load the rising contacts took up
  net,       ///< the net change (positive + negative); undefined (loaded = false) when it is <= 0
};

template <class Real>
struct load_bearing_options {
  Real fraction = Real(0.95);           ///< share of the total rise the set must carry, in (0, 1]
  rise_total total = rise_total::positive;
};

template <class Real>
struct load_bearing_result {
  bool loaded = false;        ///< the total to reach is > 0 (false: all rises <= 0; the set is empty)
  Real fraction = 0;          ///< the share asked for
  Real total = 0;             ///< the total the share refers to (positive part or net) [energy]
  Real positive = 0;          ///< sum of the positive rises
  Real negative = 0;          ///< sum of the negative changes (<= 0: energy released by unloading contacts)
  Real net = 0;               ///< positive + negative
  std::size_t contacts = 0;   ///< all contacts given
  std::size_t rising = 0, unloading = 0, unchanged = 0;  ///< rise > 0, < 0, == 0
  std::size_t set_size = 0;            ///< the fewest contacts reaching fraction x total
  std::size_t set_size_with_ties = 0;  ///< set_size extended through every contact tied with its last member
  Real contact_fraction = 0;           ///< set_size / contacts (0 when not loaded)
  Real contact_fraction_with_ties = 0; ///< set_size_with_ties / contacts
  std::size_t particles_counted = 0;   ///< particles in the mask (e.g. the free ones); 0 without endpoints
  std::size_t particles_in_set = 0;    ///< of those, the ones touching at least one contact of the set
  Real particle_fraction = 0;          ///< particles_in_set / particles_counted (NaN without endpoints)
  std::vector<std::size_t> order;      ///< rising contacts by decreasing rise (ties: input order)
  std::vector<Real> cumulative;        ///< cumulative[k]: sum of the k+1 largest rises / total
  std::vector<bool> in_set;            ///< per contact
};

namespace detail {

/// Neumaier's compensated sum: the cumulative share is compared against the target to a few ulps.
template <class Real>
struct compensated_sum {
  Real s = 0, c = 0;
  void add(Real x) noexcept {
    using std::abs;
    const Real t = s + x;
    c += abs(s) >= abs(x) ? (s - t) + x : (x - t) + s;
    s = t;
  }
  Real value() const noexcept { return s + c; }
};

}  // namespace detail

/// Load-bearing set of contacts with energy changes `rises`, optionally with their endpoints (particle indices)
/// and a mask of the particles to count (size = number of particles; e.g. analysis::free_particles). Contacts
/// with rise <= 0 never belong to the set: they carry no part of the added load. The set is the shortest prefix
/// of the rising contacts sorted by decreasing rise (stable: ties keep their input order) whose compensated sum
/// reaches fraction x total, with a slack of 4 eps x positive for the rounding of the sums and of the target.
template <class Real>
load_bearing_result<Real> load_bearing(const std::vector<Real>& rises,
                                       const std::vector<std::pair<std::size_t, std::size_t>>& endpoints,
                                       const std::vector<bool>& counted, const load_bearing_options<Real>& opt = {}) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::load_bearing";
  detail::require_all_finite(where, "rises", rises);
  if (!(opt.fraction > Real(0) && opt.fraction <= Real(1)))
    throw_invalid_argument(where, "fraction", opt.fraction, "must lie in (0, 1]");
  if (!endpoints.empty()) {
    detail::require_same_size(where, "endpoints", endpoints, "rises", rises);
    for (std::size_t k = 0; k < endpoints.size(); ++k) {
      const std::size_t m = std::max(endpoints[k].first, endpoints[k].second);
      if (m >= counted.size()) {
        const std::string req = "must be < counted.size() = " + std::to_string(counted.size());
        throw_invalid_argument(where, detail::indexed("endpoints", k).c_str(), m, req.c_str());
      }
    }
  }
  const std::size_t n = rises.size();
  load_bearing_result<Real> r;
  r.fraction = opt.fraction;
  r.contacts = n;
  r.in_set.assign(n, false);
  detail::compensated_sum<Real> pos, neg;
  for (std::size_t k = 0; k < n; ++k) {
    if (rises[k] > Real(0)) {
      ++r.rising;
      pos.add(rises[k]);
      r.order.push_back(k);
    } else if (rises[k] < Real(0)) {
      ++r.unloading;
      neg.add(rises[k]);
    } else {
      ++r.unchanged;
    }
  }
  r.positive = pos.value();
  r.negative = neg.value();
  detail::compensated_sum<Real> both = pos;
  both.add(neg.s);
  both.add(neg.c);
  r.net = both.value();
  r.total = opt.total == rise_total::positive ? r.positive : r.net;
  r.loaded = r.total > Real(0);
  for (const bool c : counted) r.particles_counted += c ? 1 : 0;
  r.particle_fraction = endpoints.empty() ? std::numeric_limits<Real>::quiet_NaN() : Real(0);
  std::stable_sort(r.order.begin(), r.order.end(), [&](std::size_t a, std::size_t b) { return rises[a] > rises[b]; });
  if (!r.loaded) {
    r.order.clear();
    return r;
  }
  const Real target = opt.fraction * r.total;
  const Real slack = 4 * std::numeric_limits<Real>::epsilon() * r.positive;
  detail::compensated_sum<Real> cum;
  r.cumulative.reserve(r.order.size());
  for (std::size_t k = 0; k < r.order.size(); ++k) {
    cum.add(rises[r.order[k]]);
    r.cumulative.push_back(cum.value() / r.total);
    if (r.set_size == 0 && cum.value() >= target - slack) r.set_size = k + 1;
  }
  if (r.set_size == 0) r.set_size = r.order.size();  // unreachable: positive >= total; kept for safety
  r.set_size_with_ties = r.set_size;
  const Real last = rises[r.order[r.set_size - 1]];
  while (r.set_size_with_ties < r.order.size() && rises[r.order[r.set_size_with_ties]] == last) ++r.set_size_with_ties;
  for (std::size_t k = 0; k < r.set_size; ++k) r.in_set[r.order[k]] = true;
  r.contact_fraction = Real(r.set_size) / Real(n);
  r.contact_fraction_with_ties = Real(r.set_size_with_ties) / Real(n);
  if (!endpoints.empty()) {
    std::vector<bool> touched(counted.size(), false);
    for (std::size_t k = 0; k < r.set_size; ++k) {
      const auto& e = endpoints[r.order[k]];
      touched[e.first] = true;
      touched[e.second] = true;
    }
    for (std::size_t i = 0; i < counted.size(); ++i)
      if (counted[i] && touched[i]) ++r.particles_in_set;
    r.particle_fraction =
        r.particles_counted > 0 ? Real(r.particles_in_set) / Real(r.particles_counted) : std::numeric_limits<Real>::quiet_NaN();
  }
  return r;
}

/// Contacts only (no particle fraction).
template <class Real>
load_bearing_result<Real> load_bearing(const std::vector<Real>& rises, const load_bearing_options<Real>& opt = {}) {
  return load_bearing(rises, {}, {}, opt);
}

/// From the matched changes of energy_changes(before, after) and a mask of the particles to count.
template <class Real>
load_bearing_result<Real> load_bearing(const std::vector<contact_change<Real>>& changes, const std::vector<bool>& counted,
                                       const load_bearing_options<Real>& opt = {}) {
  std::vector<Real> rises(changes.size());
  std::vector<std::pair<std::size_t, std::size_t>> ends(changes.size());
  for (std::size_t k = 0; k < changes.size(); ++k) {
    rises[k] = changes[k].rise();
    ends[k] = {changes[k].i, changes[k].j};
  }
  return load_bearing(rises, ends, counted, opt);
}

/// From the per-contact elastic energies before and after an increment (e.g. contact_energies(sys) twice), matched
/// by the unordered pair of particle ids (energy_changes), and a mask of the particles to count, indexed like the
/// `after` state's i, j (e.g. free_particles(sys.state())). The driver's one-call form of the seed's 95 % criterion.
template <class Real>
load_bearing_result<Real> load_bearing(const std::vector<contact_energy<Real>>& before,
                                       const std::vector<contact_energy<Real>>& after, const std::vector<bool>& counted,
                                       const load_bearing_options<Real>& opt = {}) {
  return load_bearing(energy_changes(before, after), counted, opt);
}

}  // namespace gelmech::analysis
