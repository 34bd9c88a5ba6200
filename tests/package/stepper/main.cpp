// A downstream program that steps dem::system with the seed law (lane form, and the run-time AVX2 lanes where the
// CPU has them), LIGGGHTS' law and LAMMPS' law on a small gel scene with two radii (one for LAMMPS' law: its table
// attraction), two masses, walls and Brownian noise, and prints one FNV-1a hash of the final state per law. The
// build-type test builds it as Debug, RelWithDebInfo, Release and without a build type and requires that every
// build runs and prints the same hashes.
#include <gelmech/contact.hpp>
#include <gelmech/dem.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <random>
#include <vector>

namespace {
using namespace gelmech;

// 260 free spheres of diameters 0.9 and 1.1 (masses 0.729 and 1.331) at random between two frozen wall layers in a
// periodic 7 x 7 box (phi ~ 0.29 between the walls), dense enough that contacts form within the run.
dem::particles<double> scene(bool one_size = false) {
  const double L = 7, H = 12;
  dem::particles<double> ps;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  std::int64_t id = 1;
  std::vector<std::array<double, 4>> placed;
  while (placed.size() < 260) {
    const double r = one_size ? 0.5 : placed.size() % 2 ? 0.55 : 0.45;
    const std::array<double, 4> x{u(rng) * L, u(rng) * L, 1.1 + u(rng) * (H - 2.2), r};
    bool ok = true;
    for (const auto& y : placed) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = x[k] - y[k];
        if (k < 2) d -= L * std::round(d / L);
        d2 += d * d;
      }
      if (d2 < (r + y[3]) * (r + y[3])) ok = false;
    }
    if (!ok) continue;
    placed.push_back(x);
    const std::array<double, 3> v{0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5), 0.2 * (u(rng) - 0.5)};
    const std::array<double, 3> w{0.3 * (u(rng) - 0.5), 0.3 * (u(rng) - 0.5), 0.3 * (u(rng) - 0.5)};
    ps.add(id++, {x[0], x[1], x[2]}, r, 8 * r * r * r, dem::motion::free, 0, v, w);
  }
  for (int a = 0; a < 7; ++a)
    for (int b = 0; b < 7; ++b) {
      ps.add(id++, {a + 0.5, b + 0.5, 0.0}, 0.5, 1.0, dem::motion::frozen, 1);
      ps.add(id++, {a + 0.5, b + 0.5, H}, 0.5, 1.0, dem::motion::frozen, 2);
    }
  return ps;
}

dem::box<double> box() { return {{0, 0, -1}, {7, 7, 13}, {true, true, false}}; }

std::uint64_t state_hash(const dem::particles<double>& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i : order)
    for (const auto* a : {&p.x, &p.v, &p.omega, &p.f, &p.torque}) {
      unsigned char bytes[3 * sizeof(double)];
      std::memcpy(bytes, a->data() + 3 * i, sizeof bytes);
      for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
    }
  return h;
}

template <class System>
std::size_t contacts(const System& s) {
  std::size_t n = 0;
  s.for_each_contact([&](std::size_t, std::size_t, const auto&, const auto&, const double*) { ++n; });
  return n;
}
}  // namespace

int main() {
  dem::settings<double> st;
  st.dt = 0.02;
  st.skin = 0.25;
  st.gravity = {0.0, 0.0, -0.003};
  {  // the seed law: Hooke + F0 + damping + Cundall-Strack + epsd2, with Brownian noise
    using L = contact::seed_law<double>;
    const L::params p{{1.0}, {0.012}, {0.37, 0.11}, {0.83, 0.43}, {0.29}};
    dem::system<L, dem::langevin<double>> s(scene(), box(), p, st, dem::langevin<double>({2e-4, 35.0, true, 7}));
    s.run(600);
    std::printf("seed %016llx contacts %zu lanes %d\n", static_cast<unsigned long long>(state_hash(s.state())),
                contacts(s), s.lanes_in_use());
  }
  {  // LIGGGHTS' granular law (hooke/stiffness, tangential history, epsd2 rolling)
    using L = contact::liggghts_law<double>;
    L::params p{};
    p.normal.k_n = 1.0;
    p.damping.gamma_n = 0.37;
    p.damping.gamma_t = 0.11;
    p.tangential.k_t = 0.83;
    p.tangential.mu = 0.43;
    p.rolling.mu_r = 0.29;
    dem::system<L> s(scene(), box(), p, st);
    s.run(600);
    std::printf("liggghts %016llx contacts %zu\n", static_cast<unsigned long long>(state_hash(s.state())), contacts(s));
  }
  {  // LAMMPS' pair granular (hooke, linear_history, sds rolling) with its constant attraction, on spheres of one
     // size: the pair table's attraction is LAMMPS' only when every pair touches at its cutoff (law::check_radii)
    using L = contact::lammps_law<double>;
    L::params p{};
    p.normal.k_n = 1.0;
    p.cohesion.F0 = 0.012;
    p.damping.gamma_n = 0.37;
    p.damping.gamma_t = 0.11;
    p.tangential.k_t = 0.83;
    p.tangential.mu = 0.43;
    p.rolling.k_R = 0.21;
    p.rolling.gamma_R = 0.05;
    p.rolling.mu_R = 0.29;
    dem::system<L> s(scene(true), box(), p, st);
    s.run(600);
    std::printf("lammps %016llx contacts %zu\n", static_cast<unsigned long long>(state_hash(s.state())), contacts(s));
  }
  return 0;
}
