// A small particle state with awkward numbers (non-contiguous and large ids, three groups, values that need all
// 17 digits, one particle outside the box along the bounded axis) shared by the output tests and the fixture
// that the external readers (VTK, LAMMPS) check.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#include "gelmech/dem/box.hpp"
#include "gelmech/dem/particles.hpp"
#include "gelmech/io/particle_column.hpp"

namespace gelmech_test {

template <class Real>
struct output_sample {
  gelmech::dem::particles<Real> particles;
  gelmech::dem::box<Real> box;
  std::vector<int> coordination;
  std::vector<gelmech::io::particle_column> extra;
};

/// n particles in a box periodic along x and y; frame k of a series keeps the ids and moves everything.
template <class Real>
output_sample<Real> make_output_sample(std::size_t n, unsigned frame = 0) {
  output_sample<Real> s;
  s.box = gelmech::dem::box<Real>{{Real(-2.5), Real(0), Real(0)}, {Real(7.25), Real(10) / Real(3), Real(12)}, {true, true, false}};
  std::mt19937_64 rng(4711 + frame);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  gelmech::io::particle_column stress{"stress_zz", {}}, cluster{"cluster", {}};
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t id = i + 1 == n ? 2147483000 : static_cast<std::int64_t>(3 + 7 * i + i * i);
    std::array<Real, 3> x{};
    for (int k = 0; k < 3; ++k) {
      const Real lo = s.box.lo[k], hi = s.box.hi[k];
      const Real inset = k == 2 ? Real(0.5) : Real(0.001);  // strictly inside: no reader wraps or drops them
      x[k] = lo + inset + Real(u(rng)) * (hi - lo - 2 * inset);
    }
    if (i == 1) x[2] = Real(-0.75);  // below box.lo along the bounded z axis (a wall that moved out)
    const std::array<Real, 3> v{Real(g(rng)), Real(g(rng) / 3), Real(-u(rng) * 1e-7)};
    const auto grp = static_cast<std::int32_t>(i % 3);
    const auto how = grp == 0 ? gelmech::dem::motion::free : gelmech::dem::motion::prescribed;
    s.particles.add(id, x, Real(0.45 + 0.1 * u(rng)), Real(1), how, grp, v);
    s.coordination.push_back(static_cast<int>((i * 5 + frame) % 7));
    stress.values.push_back(g(rng) * 1e-3);
    cluster.values.push_back(static_cast<double>(i / 4));
  }
  s.extra = {stress, cluster};
  return s;
}

}  // namespace gelmech_test
