// The seed paper's gel scene, shared by the DEM benchmark programs: N free unit spheres (D = m = k_n = 1) between
// two wall layers of particles moving inward at +-V0, periodic in x and y, seed law + Langevin (kT = (0.6 V0)^2,
// damp 100), dt 0.05. The same scene as /work/shared/reference/gel (gel.in, gen_gel.py): the data files use its
// types (1 free, 2 wall), so the reference gel.in and bench/dem/lammps/gel_bench.in read them unchanged.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "gelmech/contact.hpp"
#include "gelmech/dem.hpp"
#include "gelmech/io.hpp"

namespace gelmech_bench {

namespace gm = gelmech;

/// The model and run parameters, as in gel.in. Reduced units: lengths [D], masses [m], forces [k_n D].
struct gel_parameters {
  double k_n = 1.0;       ///< normal stiffness [k_n]
  double F0 = 0.005;      ///< constant attraction while overlapping [k_n D]
  double gamma_n = 0.75;  ///< normal damping per unit effective mass [1/t] (LAMMPS `damping mass_velocity`)
  double gamma_t = 0.75;  ///< tangential damping [1/t]: gel.in's `linear_history 1.0 1.0 0.5` has xgammat = 1
  double k_t = 1.0;       ///< tangential stiffness [k_n]
  double mu = 0.5;        ///< sliding friction
  double mu_r = 0.5;      ///< rolling friction (k_r = k_t D^2/4, cap mu_r (D/2) k_n delta)
  double V0 = 2e-3;       ///< wall speed (each wall) [D/t]
  double damp = 100.0;    ///< Langevin damping time [t]
  double dt = 0.05;       ///< time step [t]
  double skin = 0.1;      ///< neighbour skin [D]
  std::uint64_t seed = 4711;  ///< Langevin noise seed
  double kT() const { return (0.6 * V0) * (0.6 * V0); }  ///< V/V0 = 0.6 with V = sqrt(kT/m)
};

using seed_law = gm::contact::seed_law<double>;
using lammps_law = gm::contact::lammps_law<double>;
using thermostat = gm::dem::langevin<double>;

/// The seed law's parameters of the gel, in any precision (bench_dem_precision runs the kernel in float too).
template <class Real = double>
typename gm::contact::seed_law<Real>::params seed_params(const gel_parameters& g) {
  typename gm::contact::seed_law<Real>::params p{};
  p.normal.k_n = Real(g.k_n);
  p.cohesion.F0 = Real(g.F0);
  p.damping.gamma_n = Real(g.gamma_n);
  p.damping.gamma_t = Real(g.gamma_t);
  p.tangential.k_t = Real(g.k_t);
  p.tangential.mu = Real(g.mu);
  p.rolling.mu_r = Real(g.mu_r);
  return p;
}

/// gel.in's LAMMPS model in gelmech's LAMMPS convention: same table (N 2001, r in [0.5, 1]), rolling sds
/// k_R = 4 k_t, mu_R = 2 mu_r (= the seed's rolling law for equal spheres, docs/engines.md 5.18).
inline lammps_law::params lammps_params(const gel_parameters& g) {
  lammps_law::params p{};
  p.normal.k_n = g.k_n;
  p.cohesion.F0 = g.F0;
  p.damping.gamma_n = g.gamma_n;
  p.damping.gamma_t = g.gamma_t;
  p.tangential.k_t = g.k_t;
  p.tangential.mu = g.mu;
  p.rolling.k_R = 4 * g.k_t;
  p.rolling.gamma_R = 0;
  p.rolling.mu_R = 2 * g.mu_r;
  return p;
}

template <class Real = double>
gm::dem::langevin<Real> make_thermostat(const gel_parameters& g) {
  return gm::dem::langevin<Real>({Real(g.kT()), Real(g.damp), true, g.seed});
}

template <class Real = double>
gm::dem::settings<Real> make_settings(const gel_parameters& g, int sort_every) {
  gm::dem::settings<Real> s;
  s.dt = Real(g.dt);
  s.skin = Real(g.skin);
  s.sort_every = sort_every;
  // dt = 0.05 is the seed's step; with z ~ 3-6 contacts the guard's default 0.5 x critical is too strict
  s.max_dt_fraction = Real(1);
  return s;
}

/// Median of a sample (the benchmarks' repetitions).
inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

/// A configuration: particles (group 0 free, 1 bottom wall, 2 top wall) and the box.
struct scene {
  gm::dem::particles<double> particles;
  gm::dem::box<double> box;
  std::string title;
};

constexpr double pi = 3.14159265358979323846;
inline double unit_density() { return 6.0 / pi; }  ///< gen_gel.py's density: m = 0.9999999999999999 for D = 1

/// The initial state of gen_gel.py's recipe (own implementation, own random numbers): N free spheres at
/// volume fraction phi0 placed at random without overlap (centre distance >= D + gap) with x, y in [0, L),
/// z in [1, H - 1], H = N (pi/6) / (phi0 L^2); two square wall layers (round(L) x round(L), spacing L/round(L))
/// at z = 0 (group 1, velocity +V0) and z = H (group 2, -V0). Free velocities Gaussian with variance kT/m.
/// Box: [0, L) x [0, L) periodic, z in [-1, H + 1].
inline scene initial_gel(std::size_t n, double L, double phi0, double kT, double V0, std::uint64_t seed,
                         double gap = 0.05) {
  scene s;
  const double H = double(n) * pi / 6.0 / (phi0 * L * L);
  const double zlo = 1.0, zhi = H - 1.0;
  const double dmin = 1.0 + gap;
  if (!(zhi > zlo)) throw gm::invalid_argument("initial_gel: the box is too thin for N = " + std::to_string(n));
  // cell grid for the overlap test: cells of at least dmin
  const int nc = std::max(1, int(L / dmin));
  const int ncz = std::max(1, int((zhi - zlo) / dmin));
  const double cs = L / nc, csz = (zhi - zlo) / ncz;
  std::vector<std::vector<std::array<double, 3>>> cells(std::size_t(nc) * nc * ncz);
  auto cell_index = [&](int ix, int iy, int iz) { return (std::size_t(iz) * nc + iy) * nc + ix; };
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, std::sqrt(kT));
  const double radius = 0.5;
  const double mass = gm::io::lammps_sphere_mass(unit_density(), radius);
  s.particles.reserve(n + 2 * std::size_t(std::lround(L)) * std::size_t(std::lround(L)));
  std::int64_t id = 1;
  std::size_t tries = 0;
  while (s.particles.size() < n) {
    if (++tries > 1000 * n) throw gm::runtime_error("initial_gel: random placement failed (phi0 too high?)");
    const std::array<double, 3> x{u(rng) * L, u(rng) * L, zlo + u(rng) * (zhi - zlo)};
    const int ix = std::min(nc - 1, int(x[0] / cs)), iy = std::min(nc - 1, int(x[1] / cs));
    const int iz = std::min(ncz - 1, int((x[2] - zlo) / csz));
    bool ok = true;
    for (int dz = -1; dz <= 1 && ok; ++dz) {
      const int kz = iz + dz;
      if (kz < 0 || kz >= ncz) continue;
      for (int dy = -1; dy <= 1 && ok; ++dy)
        for (int dx = -1; dx <= 1 && ok; ++dx) {
          const int kx = (ix + dx + nc) % nc, ky = (iy + dy + nc) % nc;
          for (const auto& y : cells[cell_index(kx, ky, kz)]) {
            double rx = x[0] - y[0], ry = x[1] - y[1];
            rx -= L * std::round(rx / L);
            ry -= L * std::round(ry / L);
            const double rz = x[2] - y[2];
            if (rx * rx + ry * ry + rz * rz < dmin * dmin) {
              ok = false;
              break;
            }
          }
        }
    }
    if (!ok) continue;
    cells[cell_index(ix, iy, iz)].push_back(x);
    s.particles.add(id++, x, radius, mass, gm::dem::motion::free, 0, {gauss(rng), gauss(rng), gauss(rng)});
  }
  const int nw = int(std::lround(L));
  const double sp = L / nw;
  for (int layer = 0; layer < 2; ++layer)
    for (int i = 0; i < nw; ++i)
      for (int j = 0; j < nw; ++j) {
        const std::array<double, 3> x{(i + 0.5) * sp, (j + 0.5) * sp, layer == 0 ? 0.0 : H};
        s.particles.add(id++, x, radius, mass, gm::dem::motion::prescribed, layer + 1, {0, 0, layer == 0 ? V0 : -V0});
      }
  s.box = gm::dem::box<double>{{0, 0, -1.0}, {L, L, H + 1.0}, {true, true, false}};
  return s;
}

/// Types as gen_gel.py: 1 free, 2 wall (both layers).
inline gm::io::lammps_write_options<double> data_file_types(const std::string& title) {
  gm::io::lammps_write_options<double> o;
  o.type = [](const gm::dem::particles<double>& p, std::size_t i) { return p.mode[i] == gm::dem::motion::free ? 1 : 2; };
  o.atom_types = 2;
  o.title = title;
  return o;
}

inline void save(const std::string& path, const scene& s) {
  gm::io::write_lammps_data(path, s.particles, s.box, data_file_types(s.title));
}

/// Reads a gel data file: type 1 free (group 0), type 2 wall particles moving with the velocity of the file,
/// split like gel.in at the mid plane of the walls: below = group 1 (bottom), above = group 2 (top).
inline scene load(const std::string& path) {
  gm::io::lammps_read_options<double> o;
  o.kind = gm::io::kinds_by_type<double>({{1, {gm::dem::motion::free, 0}}, {2, {gm::dem::motion::prescribed, 1}}});
  auto d = gm::io::read_lammps_data<double>(path, o);
  scene s{std::move(d.particles), d.box, d.title};
  auto& p = s.particles;
  double zmin = 1e300, zmax = -1e300;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mode[i] != gm::dem::motion::free) {
      zmin = std::min(zmin, p.x[3 * i + 2]);
      zmax = std::max(zmax, p.x[3 * i + 2]);
    }
  const double zmid = 0.5 * (zmin + zmax);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mode[i] != gm::dem::motion::free) p.group[i] = p.x[3 * i + 2] < zmid ? 1 : 2;
  return s;
}

/// Mean coordination of the free particles (contacts with walls included), as gel.in's v_zm.
template <class System>
double mean_coordination(const System& sys) {
  const auto z = sys.contact_numbers();
  const auto& p = sys.state();
  long long sum = 0, nf = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.mode[i] == gm::dem::motion::free) {
      sum += z[i];
      ++nf;
    }
  return nf ? double(sum) / double(nf) : 0.0;
}

/// Wall gap (centre distance of the layers, gel.in's v_gap) and free-particle volume fraction (v_phi).
struct packing {
  double gap, phi;
  std::size_t n_free;
};
inline packing packing_of(const gm::dem::particles<double>& p, const gm::dem::box<double>& b) {
  double top = 1e300, bottom = -1e300;
  std::size_t nf = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.mode[i] == gm::dem::motion::free) {
      ++nf;
    } else if (p.group[i] == 1) {
      bottom = std::max(bottom, p.x[3 * i + 2]);
    } else {
      top = std::min(top, p.x[3 * i + 2]);
    }
  }
  const double gap = top - bottom;
  return {gap, double(nf) * pi / 6.0 / (b.length(0) * b.length(1) * gap), nf};
}

}  // namespace gelmech_bench
