// The seed's initial configuration (SIMULATION PROCEDURE): N free spheres of diameter D placed at random without
// overlap between two walls that are single layers of identical spheres, periodic in x and y. The walls are square
// lattices of floor(L/D) x floor(L/D) spheres (spacing L/floor(L/D) >= D, so a free sphere cannot pass through);
// their centre planes are z = 0 and z = H0, and phi = N (pi/6) D^3 / (L^2 H) with H the gap between them.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/dem/box.hpp"
#include "gelmech/dem/particles.hpp"
#include "gelmech/protocol/scene.hpp"

namespace gelmech::protocol {

/// Group labels of the scene's particles.
enum group : std::int32_t { network = 0, bottom_wall = 1, top_wall = 2 };

struct initial_configuration {
  dem::particles<double> particles;
  dem::box<double> box;
  double side = 0;  ///< L [D]
  double gap = 0;   ///< H0 [D]
  std::size_t wall_particles = 0;  ///< per wall
};

/// Particles of the scene: n free ones and two wall layers of floor(L)^2 each.
inline double total_particles(const scene& sc) {
  const double nw = std::floor(sc.box_side() + 1e-9);
  return double(sc.n) + 2 * nw * nw;
}

/// What a run of the scene holds in memory at its peak, roughly [bytes]: about 4 KiB per particle (measured
/// 3 KiB per particle at phi = 0.3 from the peak resident sizes of runs with n = 1000 and 4000: the state, the
/// neighbour list with histories, the copy a decompression probe runs on, the measurements kept per target).
inline double estimated_memory_bytes(const scene& sc) { return 4096.0 * total_particles(sc); }

/// The scene's box: periodic [0, L)^2, bounded along z one diameter beyond the walls' centre planes 0 and H0.
inline dem::box<double> scene_box(const scene& sc) {
  dem::box<double> b;
  const double L = sc.box_side(), H = sc.initial_gap();
  b.lo = {0, 0, -1};
  b.hi = {L, L, H + 1};
  b.periodic = {true, true, false};
  return b;
}

/// Whether a fresh run of the scene sorts its free particles by cells (spatial_order; "auto": from
/// spatial_order_min_particles particles on).
inline bool orders_by_cells(const scene& sc) {
  if (sc.spatial_order == "cells") return true;
  if (sc.spatial_order == "placement") return false;
  return total_particles(sc) >= double(spatial_order_min_particles);
}

/// Reorders the free particles of c (every array; ids, positions and the wall layers after them unchanged) by cells
/// of one diameter, z first, then y, then x, each cell in placement order: particles close in space become close
/// in memory, so the pair loop of a large scene reads its partners from the caches instead of from anywhere in a
/// state of tens of megabytes.
inline void order_by_cells(initial_configuration& c) {
  auto& p = c.particles;
  std::size_t nfree = 0;
  while (nfree < p.size() && p.mode[nfree] == dem::motion::free) ++nfree;
  const double L = c.side;
  const auto cells = static_cast<std::int64_t>(std::max(1.0, std::floor(L)));
  const double inv = double(cells) / L;
  std::vector<std::int64_t> key(nfree);
  for (std::size_t i = 0; i < nfree; ++i) {
    const auto cx = std::min(cells - 1, static_cast<std::int64_t>(p.x[3 * i] * inv));
    const auto cy = std::min(cells - 1, static_cast<std::int64_t>(p.x[3 * i + 1] * inv));
    const auto cz = static_cast<std::int64_t>(std::floor(p.x[3 * i + 2]));
    key[i] = (cz * cells + cy) * cells + cx;
  }
  std::vector<std::size_t> perm(nfree);
  for (std::size_t i = 0; i < nfree; ++i) perm[i] = i;
  std::stable_sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  p.permute(perm);
}

/// Random sequential placement (uniform, rejection of overlaps, a cell grid of side >= D for the overlap test).
/// Free sphere centres lie in [0, L)^2 x [D, H0 - D], so no sphere overlaps a wall sphere. Ids: 1..N free, then
/// the bottom wall, then the top wall. Deterministic for a given scene.seed (std::mt19937_64).
inline initial_configuration make_initial_configuration(const scene& sc) {
  constexpr const char* where = "gelmech::protocol::make_initial_configuration";
  sc.validate();
  initial_configuration c;
  const double L = sc.box_side(), H = sc.initial_gap();
  c.side = L;
  c.gap = H;
  if (H < 3) throw_invalid_argument(where, "initial gap H0", H, "must be >= 3 D");
  const double m = 1, r = 0.5;
  const int nw = static_cast<int>(std::floor(L + 1e-9));
  const double a = L / nw;
  c.wall_particles = static_cast<std::size_t>(nw) * static_cast<std::size_t>(nw);
  c.particles.reserve(static_cast<std::size_t>(sc.n) + 2 * c.wall_particles);

  // Cell grid for the overlap test: cells of side >= D along x, y (periodic) and z.
  const int cx = std::max(1, static_cast<int>(std::floor(L))), cz = std::max(1, static_cast<int>(std::floor(H)));
  const double hx = L / cx, hz = H / cz;
  std::vector<std::vector<std::array<double, 3>>> cells(static_cast<std::size_t>(cx) * cx * cz);
  auto cell_of = [&](const std::array<double, 3>& p, int& ix, int& iy, int& iz) {
    ix = std::min(cx - 1, static_cast<int>(p[0] / hx));
    iy = std::min(cx - 1, static_cast<int>(p[1] / hx));
    iz = std::min(cz - 1, std::max(0, static_cast<int>(p[2] / hz)));
  };
  auto wrap = [&](double d) { return d - L * std::round(d / L); };
  std::mt19937_64 rng(sc.seed);
  std::uniform_real_distribution<double> ux(0, L), uz(1.0, H - 1.0);
  const std::uint64_t max_tries = 1000 * static_cast<std::uint64_t>(sc.n) + 100000;
  std::uint64_t tries = 0;
  std::int64_t placed = 0;
  while (placed < sc.n) {
    if (++tries > max_tries)
      throw_invalid_argument(where, "phi0", sc.phi0, "is too dense for random sequential placement");
    const std::array<double, 3> p{ux(rng), ux(rng), uz(rng)};
    int ix, iy, iz;
    cell_of(p, ix, iy, iz);
    bool ok = true;
    for (int dz = -1; dz <= 1 && ok; ++dz) {
      const int jz = iz + dz;
      if (jz < 0 || jz >= cz) continue;
      for (int dy = -1; dy <= 1 && ok; ++dy)
        for (int dx = -1; dx <= 1 && ok; ++dx) {
          const int jx = (ix + dx + cx) % cx, jy = (iy + dy + cx) % cx;
          for (const auto& q : cells[(static_cast<std::size_t>(jz) * cx + jy) * cx + jx]) {
            const double ddx = wrap(p[0] - q[0]), ddy = wrap(p[1] - q[1]), ddz = p[2] - q[2];
            if (ddx * ddx + ddy * ddy + ddz * ddz < 1.0) {
              ok = false;
              break;
            }
          }
        }
    }
    if (!ok) continue;
    cells[(static_cast<std::size_t>(iz) * cx + iy) * cx + ix].push_back(p);
    ++placed;
    c.particles.add(placed, p, r, m, dem::motion::free, network);
  }
  std::int64_t id = sc.n;
  for (int w = 0; w < 2; ++w) {
    const double z = w == 0 ? 0.0 : H;
    for (int j = 0; j < nw; ++j)
      for (int i = 0; i < nw; ++i)
        c.particles.add(++id, {(i + 0.5) * a, (j + 0.5) * a, z}, r, m, dem::motion::prescribed,
                        w == 0 ? bottom_wall : top_wall);
  }
  c.box = scene_box(sc);
  return c;
}

}  // namespace gelmech::protocol
