// bench_dem_precision: what the kernel's precision costs and buys on the seed's gel (issue 10, "precision";
// docs/accuracy.md, "Precision"). The kernel is one template on the law's Real, so the whole step (positions,
// velocities, histories, pair forces, thermostat) runs in double or in float; a mixed kernel (pair forces in float,
// state in double) does not exist yet. From the same gel state (a LAMMPS data file of gelmech-gel-prep), the walls
// closing at +-V0 and the Langevin thermostat on, as bench_dem_gel:
//   * cost: ns per particle-step of the double and the float kernel, interleaved repetitions, medians;
//   * error: the float run against the double run step by step (wall stress of the top layer, rms displacement
//     difference of the free particles, kinetic energy, mean coordination), next to two runs that differ from the
//     double run in round-off only: one free coordinate moved by one ulp, and another neighbour skin (which changes
//     the order of the force sums). Those show how fast the gel's chaos carries a last-bit difference: float's
//     difference is meaningful only where it stays above theirs.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "gel_scene.hpp"

using namespace gelmech_bench;

namespace {

template <class Real>
gm::dem::particles<Real> convert(const gm::dem::particles<double>& p) {
  gm::dem::particles<Real> q;
  q.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    q.add(p.id[i], {Real(p.x[3 * i]), Real(p.x[3 * i + 1]), Real(p.x[3 * i + 2])}, Real(p.radius[i]),
          Real(p.mass[i]), p.mode[i], p.group[i],
          {Real(p.v[3 * i]), Real(p.v[3 * i + 1]), Real(p.v[3 * i + 2])});
    for (int k = 0; k < 3; ++k) q.omega[3 * i + k] = Real(p.omega[3 * i + k]);
  }
  return q;
}

template <class Real>
gm::dem::box<Real> convert(const gm::dem::box<double>& b) {
  return gm::dem::box<Real>{{Real(b.lo[0]), Real(b.lo[1]), Real(b.lo[2])},
                            {Real(b.hi[0]), Real(b.hi[1]), Real(b.hi[2])},
                            {b.periodic[0], b.periodic[1], b.periodic[2]}};
}

template <class Real>
struct kernel {
  using law = gm::contact::seed_law<Real>;
  using thermostat = gm::dem::langevin<Real>;
  using system = gm::dem::system<law, thermostat>;

  static std::unique_ptr<system> make(const scene& s, gel_parameters g, double skin, int threads) {
    g.skin = skin;
    auto st = make_settings<Real>(g, 0);
    st.threads = threads;
    auto sys = std::make_unique<system>(convert<Real>(s.particles), convert<Real>(s.box), seed_params<Real>(g), st,
                                        make_thermostat<Real>(g));
    sys->set_group_velocity(1, {0, 0, Real(g.V0)});
    sys->set_group_velocity(2, {0, 0, Real(-g.V0)});
    return sys;
  }
};

/// What is compared between runs, in double whatever the run's precision. Arrays keep the data file's order
/// (no sorting: sort_every = 0).
struct observation {
  double sigma_top = 0;        ///< z force on the top layer / area
  double kinetic = 0;          ///< translational kinetic energy of the free particles
  double z = 0;                ///< mean coordination of the free particles
  std::vector<double> x;       ///< unwrapped positions of the free particles
};

template <class System>
observation observe(const System& sys, double area) {
  observation o;
  const auto& p = sys.state();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.mode[i] == gm::dem::motion::free) {
      for (int k = 0; k < 3; ++k) {
        const double v = double(p.v[3 * i + k]);
        o.kinetic += 0.5 * double(p.mass[i]) * v * v;
        o.x.push_back(double(p.unwrapped(i, k, sys.domain())));
      }
    } else if (p.group[i] == 2) {
      o.sigma_top += double(p.f[3 * i + 2]);
    }
  }
  o.sigma_top /= area;
  o.z = mean_coordination(sys);
  return o;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s / double(a.size() / 3));
}

template <class Real>
double time_window(const scene& s, const gel_parameters& g, std::size_t steps, int threads) {
  auto sys = kernel<Real>::make(s, g, g.skin, threads);
  const auto t0 = std::chrono::steady_clock::now();
  sys->run(steps);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return 1e9 * sec / (double(steps) * double(s.particles.size()));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The double and the float kernel on the gel state of a LAMMPS data file (gelmech-gel-prep): cost "
               "and difference."};
  std::string data;
  std::size_t time_steps = 2000;
  int reps = 5, threads = 1;
  std::vector<std::size_t> marks{1, 10, 100, 1000, 3000, 10000};
  app.add_option("data", data, "gel data file (gelmech-gel-prep)")->required()->check(CLI::ExistingFile);
  app.add_option("--time-steps", time_steps, "steps per timed window")->capture_default_str();
  app.add_option("-r,--reps", reps, "timed repetitions per precision, interleaved")->capture_default_str();
  app.add_option("-t,--threads", threads, "OpenMP threads")->capture_default_str();
  app.add_option("--marks", marks, "steps at which the runs are compared (increasing)")->delimiter(',');
  CLI11_PARSE(app, argc, argv);
  if (!std::is_sorted(marks.begin(), marks.end()) || marks.empty() || marks[0] == 0) {
    std::fprintf(stderr, "bench_dem_precision: --marks must be increasing and positive\n");
    return 2;
  }
#if defined(_OPENMP)
  omp_set_num_threads(threads);
#endif
  gel_parameters g;
  scene s = load(data);
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.group[i] == 1) {
      g.V0 = s.particles.v[3 * i + 2];
      break;
    }
  const double area = s.box.length(0) * s.box.length(1);
  const auto pk = packing_of(s.particles, s.box);
  std::printf("# bench_dem_precision: %s\n#   N = %zu (%zu free), phi = %.4f, seed law + Langevin, V0 = %g, dt = %g, "
              "skin = %g, threads = %d\n",
              data.c_str(), s.particles.size(), pk.n_free, pk.phi, g.V0, g.dt, g.skin, threads);

  // Cost: interleaved windows, median per precision.
  std::vector<double> td, tf;
  for (int r = 0; r < reps; ++r) {
    td.push_back(time_window<double>(s, g, time_steps, threads));
    tf.push_back(time_window<float>(s, g, time_steps, threads));
  }
  std::printf("RESULT cost double_ns=%.2f float_ns=%.2f speedup=%.3f reps=%d steps=%zu\n", median(td), median(tf),
              median(td) / median(tf), reps, time_steps);

  // Error: the double run, its two round-off twins and the float run, compared at each mark.
  scene ulp = s;
  for (std::size_t i = 0; i < ulp.particles.size(); ++i)
    if (ulp.particles.mode[i] == gm::dem::motion::free) {
      ulp.particles.x[3 * i] = std::nextafter(ulp.particles.x[3 * i], 1e300);
      break;
    }
  auto ref = kernel<double>::make(s, g, g.skin, threads);
  auto one_ulp = kernel<double>::make(ulp, g, g.skin, threads);
  auto skin = kernel<double>::make(s, g, 1.5 * g.skin, threads);
  auto flt = kernel<float>::make(s, g, g.skin, threads);
  std::printf("# %7s %-8s %14s %14s %14s %12s %10s\n", "step", "run", "sigma_top", "|dsigma|/sigma", "rms dx [D]",
              "dK/K", "dz");
  std::size_t done = 0;
  for (std::size_t m : marks) {
    ref->run(m - done);
    one_ulp->run(m - done);
    skin->run(m - done);
    flt->run(m - done);
    done = m;
    const observation o = observe(*ref, area);
    std::printf("RESULT step=%zu run=double sigma_top=%.10g\n", m, o.sigma_top);
    auto row = [&](const char* name, const observation& v) {
      const double ds = std::abs(v.sigma_top - o.sigma_top) / std::abs(o.sigma_top);
      const double dx = rms_difference(v.x, o.x);
      const double dk = std::abs(v.kinetic - o.kinetic) / o.kinetic;
      std::printf("RESULT step=%zu run=%s sigma_top=%.10g dsigma_rel=%.3e dx_rms=%.3e dK_rel=%.3e dz=%.3e\n", m, name,
                  v.sigma_top, ds, dx, dk, v.z - o.z);
    };
    row("one_ulp", observe(*one_ulp, area));
    row("skin", observe(*skin, area));
    row("float", observe(*flt, area));
    std::fflush(stdout);
  }
  return 0;
}
