// Contact-number distribution and mean coordination z of the free particles (seed, RESULTS AND DISCUSSION, Particle
// arrangement, Figs. 2-4: "contact distribution" at several phi, "the average coordination number increases from
// 3.76 to 4.11").
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/analysis/estimate.hpp"
#include "gelmech/core/error.hpp"
#include "gelmech/dem/particles.hpp"

namespace gelmech::analysis {

template <class Real>
struct contact_histogram {
  std::vector<std::size_t> counts;  ///< counts[z]: particles with z contacts, z = 0 ... max z
  std::vector<Real> fraction;       ///< counts[z] / n (sums to 1)
  std::size_t n = 0;                ///< particles counted
  estimate<Real> mean;              ///< mean z; std_error = std_dev / sqrt(n) (particles taken as independent)
  Real std_dev = 0;                 ///< sample standard deviation of z (n - 1)
};

/// Histogram of the contact numbers z[i] of the particles with counted[i] (empty: all), excluding particles with
/// no contact unless include_isolated. z counts every contact of a particle, wall contacts included (as
/// dem::system::contact_numbers does). Throws for negative z or a mask of the wrong size.
template <class Real = double>
contact_histogram<Real> contact_number_distribution(const std::vector<int>& z, const std::vector<bool>& counted = {},
                                                    bool include_isolated = true) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::contact_number_distribution";
  if (!counted.empty()) detail::require_same_size(where, "counted", counted, "z", z);
  contact_histogram<Real> h;
  Real sum = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    if (z[i] < 0) throw_invalid_argument(where, detail::indexed("z", i).c_str(), z[i], "must be >= 0");
    if (!counted.empty() && !counted[i]) continue;
    if (z[i] == 0 && !include_isolated) continue;
    const auto k = static_cast<std::size_t>(z[i]);
    if (h.counts.size() <= k) h.counts.resize(k + 1, 0);
    ++h.counts[k];
    ++h.n;
    sum += Real(z[i]);
  }
  h.fraction.assign(h.counts.size(), Real(0));
  if (h.n == 0) {
    h.mean = {std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::quiet_NaN()};
    h.std_dev = std::numeric_limits<Real>::quiet_NaN();
    return h;
  }
  const Real mean = sum / Real(h.n);
  Real ss = 0;
  for (std::size_t k = 0; k < h.counts.size(); ++k) {
    h.fraction[k] = Real(h.counts[k]) / Real(h.n);
    ss += Real(h.counts[k]) * (Real(k) - mean) * (Real(k) - mean);
  }
  using std::sqrt;
  h.std_dev = h.n > 1 ? sqrt(ss / Real(h.n - 1)) : Real(0);
  h.mean = {mean, h.n > 1 ? h.std_dev / sqrt(Real(h.n)) : std::numeric_limits<Real>::quiet_NaN()};
  return h;
}

/// Mask of the free (integrated) particles: the network, without wall layers.
template <class Real>
std::vector<bool> free_particles(const dem::particles<Real>& ps) {
  std::vector<bool> m(ps.size());
  for (std::size_t i = 0; i < ps.size(); ++i) m[i] = ps.mode[i] == dem::motion::free;
  return m;
}

/// The distribution over the free particles of `ps` (z as from dem::system::contact_numbers()).
template <class Real>
contact_histogram<Real> contact_number_distribution(const dem::particles<Real>& ps, const std::vector<int>& z,
                                                    bool include_isolated = true) {
  detail::require_same_size("gelmech::analysis::contact_number_distribution", "z", z, "particles", ps);
  return contact_number_distribution<Real>(z, free_particles(ps), include_isolated);
}

}  // namespace gelmech::analysis
