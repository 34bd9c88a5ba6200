// analysis: clusters of a contact network and their wrapping around a periodic box - hand-built chains, rings and
// sheets whose answer is known by construction (a ring around x wraps, the same chain cut once does not, a cluster
// that only crosses the boundary does not), and random geometric graphs near the continuum percolation threshold
// against an independent reference: the covering graph in a supercell of 2 and 3 boxes along an axis, built by
// union-find, in which two periodic copies of a node are connected exactly when the node's cluster winds around
// that axis (an odd number of times for 2 copies, one not divisible by 3 for 3: together any winding not divisible
// by 6).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "gelmech/analysis.hpp"
#include "support.hpp"

using namespace gelmech::analysis;
using analysis_test::message_of;
using bond_list = std::vector<std::pair<std::size_t, std::size_t>>;

namespace {

template <class T>
gelmech::dem::box<T> make_box(T lx, T ly, T lz) {
  gelmech::dem::box<T> b;
  b.lo = {0, 0, 0};
  b.hi = {lx, ly, lz};
  b.periodic = {true, true, false};
  return b;
}

// A chain of n nodes along x at spacing `a`, from x0, at y = y0, z = z0.
template <class T>
std::vector<T> chain(std::size_t n, T x0, T a, T y0, T z0) {
  std::vector<T> x;
  for (std::size_t k = 0; k < n; ++k) {
    x.push_back(x0 + a * T(k));
    x.push_back(y0);
    x.push_back(z0);
  }
  return x;
}

struct union_find {
  std::vector<std::size_t> parent;
  explicit union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) { parent[find(a)] = find(b); }
};

}  // namespace

TEST_CASE_TEMPLATE("analysis::contact_clusters: a ring around x wraps, the same chain cut once does not", T, float,
                   double) {
  const auto b = make_box<T>(10, 12, 7);
  const auto x = chain<T>(10, T(0.5), T(1), T(5), T(3));
  bond_list bonds;
  for (std::size_t k = 0; k + 1 < 10; ++k) bonds.emplace_back(k, k + 1);
  SUBCASE("cut") {
    const auto r = contact_clusters(x, bonds, b);
    REQUIRE(r.clusters() == 1);
    CHECK(r.size[0] == 10);
    CHECK_FALSE(r.wraps[0][0]);
    CHECK_FALSE(r.wraps[0][1]);
    CHECK(r.extent[0][0] == doctest::Approx(9).epsilon(1e-6));
    CHECK(r.extent[0][1] == T(0));
    CHECK(r.largest_fraction() == T(1));
  }
  SUBCASE("closed through the boundary") {
    bonds.emplace_back(9, 0);  // 9.5 -> 0.5 across x = 10
    const auto r = contact_clusters(x, bonds, b);
    REQUIRE(r.clusters() == 1);
    CHECK(r.wraps[0][0]);
    CHECK_FALSE(r.wraps[0][1]);
    CHECK_FALSE(r.wraps[0][2]);
    CHECK_FALSE(r.spans(0, b));  // around x only
  }
  SUBCASE("a member left out breaks the ring") {
    bonds.emplace_back(9, 0);
    std::vector<bool> member(10, true);
    member[4] = false;
    const auto r = contact_clusters(x, bonds, b, member);
    REQUIRE(r.clusters() == 1);
    CHECK(r.members == 9);
    CHECK(r.size[0] == 9);
    CHECK_FALSE(r.wraps[0][0]);
    CHECK(r.label[4] == cluster_set<T>::none);
    CHECK(r.extent[0][0] == doctest::Approx(8).epsilon(1e-6));  // 5.5 ... 9.5, 10.5 ... 13.5
  }
}

TEST_CASE_TEMPLATE("analysis::contact_clusters: crossing the boundary is not wrapping, in any image", T, float,
                   double) {
  const auto b = make_box<T>(10, 10, 10);
  // 9.5 | 0.5, 1.5 across x = 10; the same nodes given in other images (-0.5, 21.5) give the same answer.
  for (const std::vector<T>& x : {std::vector<T>{T(9.5), 2, 2, T(0.5), 2, 2, T(1.5), 2, 2},
                                  std::vector<T>{T(-0.5), 2, 2, T(20.5), 2, 2, T(1.5), T(-8), 2}}) {
    const auto r = contact_clusters(x, bond_list{{0, 1}, {1, 2}}, b);
    REQUIRE(r.clusters() == 1);
    CHECK_FALSE(r.wraps[0][0]);
    CHECK_FALSE(r.wraps[0][1]);
    CHECK(r.extent[0][0] == doctest::Approx(2).epsilon(1e-6));
  }
}

TEST_CASE_TEMPLATE("analysis::contact_clusters: a periodic sheet spans, clusters sorted by size", T, float, double) {
  const auto b = make_box<T>(6, 6, 20);
  std::vector<T> x;
  bond_list bonds;
  for (std::size_t iy = 0; iy < 6; ++iy)
    for (std::size_t ix = 0; ix < 6; ++ix) {
      x.insert(x.end(), {T(ix) + T(0.5), T(iy) + T(0.5), T(4)});
      const std::size_t i = 6 * iy + ix;
      bonds.emplace_back(i, 6 * iy + (ix + 1) % 6);
      bonds.emplace_back(i, 6 * ((iy + 1) % 6) + ix);
    }
  // a pair and a lone node above the sheet: nodes 36, 37 and 38, listed before the sheet's bonds end
  x.insert(x.end(), {1, 1, 10, 2, 1, 10, 3, 3, 15});
  bonds.emplace_back(37, 36);
  const auto r = contact_clusters(x, bonds, b);
  REQUIRE(r.clusters() == 3);
  CHECK(r.size == std::vector<std::size_t>{36, 2, 1});
  CHECK(r.members == 39);
  CHECK(r.label[0] == 0);
  CHECK(r.label[36] == 1);
  CHECK(r.label[37] == 1);
  CHECK(r.label[38] == 2);
  CHECK(r.wraps[0][0]);
  CHECK(r.wraps[0][1]);
  CHECK(r.spans(0, b));
  CHECK_FALSE(r.spans(1, b));
  CHECK_FALSE(r.spans(2, b));
  CHECK(r.extent[0][2] == T(0));
  CHECK(r.largest_fraction() == doctest::Approx(36.0 / 39.0).epsilon(1e-6));
}

TEST_CASE("analysis::contact_clusters: random geometric graphs against the covering graph of a supercell") {
  // 400 nodes in 8 x 8 x 8 (periodic x, y); bonds between nodes closer than r, for r around the continuum
  // percolation threshold (reduced density 0.34 at r = 0.94): clusters that wrap and clusters that do not.
  const double Lx = 8, Ly = 8, Lz = 8;
  const auto b = make_box<double>(Lx, Ly, Lz);
  const std::size_t n = 400;
  int wrapping = 0, not_wrapping = 0, spanning = 0;
  for (unsigned seed = 1; seed <= 6; ++seed)
    for (double r : {0.8, 0.94, 1.1, 1.3}) {
      std::mt19937_64 rng(seed);
      std::uniform_real_distribution<double> ux(0, Lx), uy(0, Ly), uz(0, Lz);
      std::vector<double> x(3 * n);
      for (std::size_t i = 0; i < n; ++i) {
        x[3 * i] = ux(rng);
        x[3 * i + 1] = uy(rng);
        x[3 * i + 2] = uz(rng);
      }
      // bonds with their image shifts (sx, sy): x_j + (sx Lx, sy Ly) is the image of j within r of i
      bond_list bonds;
      std::vector<std::array<int, 2>> shift;
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
          for (int sx = -1; sx <= 1; ++sx)
            for (int sy = -1; sy <= 1; ++sy) {
              const double dx = x[3 * j] + sx * Lx - x[3 * i], dy = x[3 * j + 1] + sy * Ly - x[3 * i + 1];
              const double dz = x[3 * j + 2] - x[3 * i + 2];
              if (dx * dx + dy * dy + dz * dz < r * r) {
                bonds.emplace_back(i, j);
                shift.push_back({sx, sy});
              }
            }
      const auto c = contact_clusters(x, bonds, b);
      // The partition: union-find over the bonds.
      union_find uf(n);
      for (const auto& [i, j] : bonds) uf.join(i, j);
      std::map<std::size_t, std::size_t> root_of_label;
      for (std::size_t i = 0; i < n; ++i) {
        const auto [it, fresh] = root_of_label.emplace(c.label[i], uf.find(i));
        CHECK(it->second == uf.find(i));  // one root per label ...
      }
      std::map<std::size_t, std::size_t> count;
      for (std::size_t i = 0; i < n; ++i) ++count[uf.find(i)];
      REQUIRE(count.size() == c.clusters());  // ... and as many roots as labels
      for (std::size_t k = 0; k < c.clusters(); ++k) CHECK(count[root_of_label[k]] == c.size[k]);
      for (std::size_t k = 1; k < c.clusters(); ++k) CHECK(c.size[k - 1] >= c.size[k]);
      // Winding: in a supercell of m boxes along axis d, node i's copy a joins copy (a + s_d) mod m of j.
      for (int d = 0; d < 2; ++d) {
        std::vector<bool> winds(c.clusters(), false);
        for (std::size_t m : {2u, 3u}) {
          union_find cover(m * n);
          for (std::size_t k = 0; k < bonds.size(); ++k)
            for (std::size_t a = 0; a < m; ++a) {
              const auto a2 = std::size_t((int(a) + shift[k][std::size_t(d)] + int(m)) % int(m));
              cover.join(a * n + bonds[k].first, a2 * n + bonds[k].second);
            }
          for (std::size_t i = 0; i < n; ++i)
            if (cover.find(i) == cover.find(n + i)) winds[c.label[i]] = true;
        }
        for (std::size_t k = 0; k < c.clusters(); ++k) {
          CHECK(c.wraps[k][std::size_t(d)] == winds[k]);
          (winds[k] ? wrapping : not_wrapping) += c.size[k] > 1;
        }
      }
      spanning += c.spans(0, b);
    }
  // Both kinds occurred (the comparison above saw wrapping and non-wrapping clusters), and so did spanning ones.
  CHECK(wrapping > 10);
  CHECK(not_wrapping > 100);
  CHECK(spanning > 3);
  CHECK(spanning < 24);
}

TEST_CASE("analysis::contact_clusters: bad input is named") {
  const auto b = make_box<double>(10, 10, 10);
  const std::vector<double> x{1, 1, 1, 2, 1, 1, 3, 1, 1};
  CHECK(message_of([&] { contact_clusters(x, bond_list{{0, 1}, {1, 3}}, b); }).find("bonds.second[1] = 3") !=
        std::string::npos);
  CHECK(message_of([&] { contact_clusters(std::vector<double>{1, 2}, bond_list{}, b); }).find("x.size() = 2") !=
        std::string::npos);
  auto bad = x;
  bad[4] = std::numeric_limits<double>::quiet_NaN();
  CHECK(message_of([&] { contact_clusters(bad, bond_list{}, b); }).find("x[4]") != std::string::npos);
  CHECK(message_of([&] { contact_clusters(bad, bond_list{}, b, {true, false, true}); }).empty());  // not a member
  CHECK(message_of([&] { contact_clusters(x, bond_list{}, b, {true}); }).find("member.size() = 1") !=
        std::string::npos);
}
