// Small scenes shared by the DEM tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>

#include <doctest/doctest.h>

#include "gelmech/contact.hpp"
#include "gelmech/dem.hpp"

namespace gelmech_test {

using namespace gelmech;

template <class Real>
dem::box<Real> open_box(Real half = Real(20)) {
  return dem::box<Real>{{-half, -half, -half}, {half, half, half}, {false, false, false}};
}

/// N free unit spheres (D = 1, m = 1) at random non-overlapping positions in a periodic L x L box with
/// frozen square wall layers (spacing 1) at the bottom and the top, random velocities and spins.
template <class Real>
dem::particles<Real> random_gas(std::size_t n, Real L, Real H, std::uint64_t seed, Real vscale = Real(0.1),
                                bool walls = true) {
  dem::particles<Real> ps;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::int64_t id = 1;
  std::vector<std::array<Real, 3>> placed;
  auto min_image = [&](Real d) { return d - L * std::round(d / L); };
  while (placed.size() < n) {
    std::array<Real, 3> x{Real(u(rng) * L), Real(u(rng) * L), Real(1 + u(rng) * (H - 2))};
    bool ok = true;
    for (const auto& y : placed) {
      const Real dx = min_image(x[0] - y[0]), dy = min_image(x[1] - y[1]), dz = x[2] - y[2];
      if (dx * dx + dy * dy + dz * dz < Real(1.0)) {
        ok = false;
        break;
      }
    }
    if (!ok) continue;
    placed.push_back(x);
    const std::array<Real, 3> v{Real(vscale * (u(rng) - 0.5)), Real(vscale * (u(rng) - 0.5)), Real(vscale * (u(rng) - 0.5))};
    const std::array<Real, 3> w{Real(vscale * (u(rng) - 0.5)), Real(vscale * (u(rng) - 0.5)), Real(vscale * (u(rng) - 0.5))};
    ps.add(id++, x, Real(0.5), Real(1), dem::motion::free, 0, v, w);
  }
  if (walls) {
    const int m = static_cast<int>(std::round(L));
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) {
        const Real xa = (Real(a) + Real(0.5)) * L / Real(m), xb = (Real(b) + Real(0.5)) * L / Real(m);
        ps.add(id++, {xa, xb, Real(0)}, Real(0.5), Real(1), dem::motion::frozen, 1);
        ps.add(id++, {xa, xb, H}, Real(0.5), Real(1), dem::motion::frozen, 2);
      }
  }
  return ps;
}

/// Run settings with time step dt, skin and gravity (the rest as dem::settings defaults).
inline dem::settings<double> run_settings(double dt = 0.02, double skin = 0.2, std::array<double, 3> gravity = {}) {
  dem::settings<double> s;
  s.dt = dt;
  s.skin = skin;
  s.gravity = gravity;
  return s;
}

/// Two systems' states are equal value for value (== : +0 and -0 compare equal; a zero coefficient can leave a
/// signed zero where an absent piece adds nothing).
template <class A, class B>
void check_same_trajectory(const A& a, const B& b) {
  const auto& x = a.state();
  const auto& y = b.state();
  REQUIRE(x.id == y.id);
  CHECK(x.x == y.x);
  CHECK(x.v == y.v);
  CHECK(x.omega == y.omega);
  CHECK(x.f == y.f);
  CHECK(x.torque == y.torque);
}

/// max for error accumulators that keeps a NaN (std::max(m, NaN) returns m, so a NaN would pass a bound check).
inline double nan_max(double m, double d) { return std::isnan(m) || std::isnan(d) ? std::nan("") : std::max(m, d); }

template <class Real>
dem::box<Real> periodic_box(Real L, Real H) {
  return dem::box<Real>{{0, 0, Real(-1)}, {L, L, H + 1}, {true, true, false}};
}

}  // namespace gelmech_test
