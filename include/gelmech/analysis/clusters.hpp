// Clusters of a contact network and whether they percolate through a periodic box (seed, SIMULATION PROCEDURE:
// "Brownian motion causes the particles to flocculate"; issue 15's end criterion of flocculation, "the largest
// cluster spanning the box"). A cluster is a connected component of the bonds; it wraps around a periodic axis when
// it contains a closed path of bonds whose displacements, each taken as the minimum image, add up to a non-zero
// multiple of the box length along that axis: a cluster that merely crosses the boundary does not wrap, one that
// reconnects with its own periodic image does (the infinite network of a percolated gel).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/core/error.hpp"
#include "gelmech/dem/box.hpp"

namespace gelmech::analysis {

/// The clusters of a network, largest first.
template <class Real>
struct cluster_set {
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> label;           ///< per node: its cluster (0 = the largest), `none` if not a member
  std::vector<std::size_t> size;            ///< per cluster: its nodes (decreasing; ties by smallest node index)
  std::vector<std::array<bool, 3>> wraps;   ///< per cluster: it wraps around periodic axis d
  std::vector<std::array<Real, 3>> extent;  ///< per cluster: max - min of its unwrapped coordinates along d [length]
                                            ///< (along a wrapped axis, that of one spanning tree: not a size)
  std::size_t members = 0;                  ///< nodes counted (the sum of size)

  std::size_t clusters() const noexcept { return size.size(); }
  /// The largest cluster's share of the members (0 without members).
  Real largest_fraction() const noexcept {
    return members == 0 ? Real(0) : Real(size.front()) / Real(members);
  }
  /// Whether cluster c wraps around every periodic axis of the box it was found in (false for a box without one).
  bool spans(std::size_t c, const dem::box<Real>& b) const noexcept {
    bool any = false;
    for (int d = 0; d < 3; ++d)
      if (b.periodic[d]) {
        if (!wraps[c][d]) return false;
        any = true;
      }
    return any;
  }
};

/// The clusters of the nodes at positions x (3 per node, any periodic image) joined by `bonds` (pairs of node
/// indices), in box b. Only nodes with member[i] count (empty: all); a bond with an end that does not count is
/// ignored, and a node without bonds is a cluster of one. A bond's displacement is the minimum image of
/// x_j - x_i along each periodic axis, so every bond must be shorter than half the box there (contacts are: the
/// kernel's boxes are at least 3 D wide). Breadth-first search places each cluster's nodes at unwrapped
/// coordinates; a bond whose ends disagree there by more than half a box length along an axis closes a path around
/// it. O(nodes + bonds). Throws gelmech::invalid_argument for a bond index out of range or a non-finite position
/// of a member.
template <class Real = double>
cluster_set<Real> contact_clusters(const std::vector<Real>& x,
                                   const std::vector<std::pair<std::size_t, std::size_t>>& bonds,
                                   const dem::box<Real>& b, const std::vector<bool>& member = {}) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::contact_clusters";
  if (x.size() % 3 != 0) throw_invalid_argument(where, "x.size()", x.size(), "must be a multiple of 3");
  const std::size_t n = x.size() / 3;
  if (!member.empty() && member.size() != n)
    throw_invalid_argument(where, "member.size()", member.size(), ("must be 0 or " + std::to_string(n)).c_str());
  auto counts = [&](std::size_t i) { return member.empty() || member[i]; };
  for (std::size_t i = 0; i < n; ++i)
    if (counts(i))
      for (int d = 0; d < 3; ++d)
        if (!std::isfinite(x[3 * i + std::size_t(d)]))
          throw_invalid_argument(where, detail::indexed("x", 3 * i + std::size_t(d)).c_str(), x[3 * i + std::size_t(d)],
                                 "must be finite");
  for (int d = 0; d < 3; ++d)
    if (b.periodic[d] && !(b.length(d) > 0))
      throw_invalid_argument(where, "box length", b.length(d), "must be > 0 along a periodic axis");

  // Adjacency (CSR) of the bonds between members.
  std::vector<std::size_t> start(n + 1, 0);
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const auto [i, j] = bonds[k];
    if (i >= n) throw_invalid_argument(where, detail::indexed("bonds.first", k).c_str(), i, "is not a node");
    if (j >= n) throw_invalid_argument(where, detail::indexed("bonds.second", k).c_str(), j, "is not a node");
    if (i == j || !counts(i) || !counts(j)) continue;
    ++start[i + 1];
    ++start[j + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::size_t> adj(start[n]), fill(start.begin(), start.end() - 1);
  for (const auto& [i, j] : bonds) {
    if (i == j || !counts(i) || !counts(j)) continue;
    adj[fill[i]++] = j;
    adj[fill[j]++] = i;
  }

  auto min_image = [&](Real v, int d) {
    if (!b.periodic[d]) return v;
    const Real L = b.length(d);
    return v - L * std::round(v / L);
  };
  // Components in order of their smallest node; then sorted by size.
  std::vector<std::size_t> comp(n, cluster_set<Real>::none), queue;
  std::vector<Real> u(3 * n, Real(0));
  std::vector<std::size_t> sizes;
  std::vector<std::array<bool, 3>> wraps;
  std::vector<std::array<Real, 3>> lo, hi;
  queue.reserve(n);
  for (std::size_t s = 0; s < n; ++s) {
    if (!counts(s) || comp[s] != cluster_set<Real>::none) continue;
    const std::size_t c = sizes.size();
    sizes.push_back(0);
    wraps.push_back({false, false, false});
    lo.push_back({x[3 * s], x[3 * s + 1], x[3 * s + 2]});
    hi.push_back(lo.back());
    comp[s] = c;
    for (int d = 0; d < 3; ++d) u[3 * s + std::size_t(d)] = x[3 * s + std::size_t(d)];
    queue.clear();
    queue.push_back(s);
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const std::size_t i = queue[q];
      ++sizes[c];
      for (std::size_t e = start[i]; e < start[i + 1]; ++e) {
        const std::size_t j = adj[e];
        std::array<Real, 3> uj;
        for (int d = 0; d < 3; ++d) {
          const auto di = 3 * i + std::size_t(d), dj = 3 * j + std::size_t(d);
          uj[std::size_t(d)] = u[di] + min_image(x[dj] - x[di], d);
        }
        if (comp[j] == cluster_set<Real>::none) {
          comp[j] = c;
          for (int d = 0; d < 3; ++d) {
            u[3 * j + std::size_t(d)] = uj[std::size_t(d)];
            lo[c][std::size_t(d)] = std::min(lo[c][std::size_t(d)], uj[std::size_t(d)]);
            hi[c][std::size_t(d)] = std::max(hi[c][std::size_t(d)], uj[std::size_t(d)]);
          }
          queue.push_back(j);
        } else {
          // Already placed: the path through this bond closes a loop; its net displacement is a lattice vector.
          for (int d = 0; d < 3; ++d)
            if (b.periodic[d] && std::abs(uj[std::size_t(d)] - u[3 * j + std::size_t(d)]) > b.length(d) / 2)
              wraps[c][std::size_t(d)] = true;
        }
      }
    }
  }
  std::vector<std::size_t> order(sizes.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) { return sizes[a] > sizes[c]; });
  std::vector<std::size_t> rank(sizes.size());
  cluster_set<Real> r;
  r.label.assign(n, cluster_set<Real>::none);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t c = order[k];
    rank[c] = k;
    r.size.push_back(sizes[c]);
    r.wraps.push_back(wraps[c]);
    r.extent.push_back({hi[c][0] - lo[c][0], hi[c][1] - lo[c][1], hi[c][2] - lo[c][2]});
    r.members += sizes[c];
  }
  for (std::size_t i = 0; i < n; ++i)
    if (comp[i] != cluster_set<Real>::none) r.label[i] = rank[comp[i]];
  return r;
}

}  // namespace gelmech::analysis
