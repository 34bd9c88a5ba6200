// bench_dem_gel: times gelmech on the seed's gel state (a LAMMPS data file from gelmech-gel-prep) for a window of
// steps, the walls moving on at +-V0 and the Langevin thermostat on, as gel.in's timing windows. Prints one
// RESULT line per run (parsed by compare_lammps.py) and the median over the repetitions per thread count.
// ns per particle-step counts every particle, free and wall, as LAMMPS' "atoms".
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#if defined(_OPENMP)
#include <omp.h>
#endif

#if defined(__has_include)
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>  // profile only the timed window: valgrind --tool=callgrind --instr-atstart=no
#endif
#endif
#ifndef CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include "gel_scene.hpp"

using namespace gelmech_bench;

namespace {

struct result {
  int threads;
  int lanes;  // contacts per law call (system::lanes_in_use())
  double seconds, cpu_seconds, ns_per_particle_step, z_start, z_end, rebuild_ms;
  std::size_t steps, particles, rebuilds, entries, contacts;
  std::uint64_t state_hash;
};

/// FNV-1a over the bytes of the final positions, velocities and spins in id order: equal hashes = the same
/// trajectory bit for bit (how an optimisation of the kernel shows that it did not change results).
template <class Particles>
std::uint64_t state_hash(const Particles& p) {
  std::vector<std::size_t> order(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  std::uint64_t h = 1469598103934665603ull;
  auto add = [&](const double* a) {
    unsigned char bytes[3 * sizeof(double)];
    std::memcpy(bytes, a, sizeof bytes);
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  };
  for (std::size_t i : order) {
    add(&p.x[3 * i]);
    add(&p.v[3 * i]);
    add(&p.omega[3 * i]);
  }
  return h;
}

/// CPU time of the whole process (all threads) [s]: beside the wall time, the work done, which other processes
/// on a shared machine inflate less than they inflate the wall time.
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

template <class Law, class Thermostat>
result run_one(const scene& s, const typename Law::params& lp, const gel_parameters& g, Thermostat th, int threads,
               std::size_t steps, int sort_every, bool time_rebuild, const std::string& lanes) {
#if defined(_OPENMP)
  omp_set_num_threads(threads);
#endif
  using clock = std::chrono::steady_clock;
  auto set = make_settings(g, sort_every);
  set.lane_dispatch = lanes == "auto";
  set.contact_lanes = lanes != "scalar";
  gelmech::dem::system<Law, Thermostat> sys(s.particles, s.box, lp, set, std::move(th));
  sys.set_group_velocity(1, {0, 0, g.V0});
  sys.set_group_velocity(2, {0, 0, -g.V0});
  result r{};
  r.threads = threads;
  r.steps = steps;
  r.particles = s.particles.size();
  r.lanes = sys.lanes_in_use();
  r.z_start = mean_coordination(sys);
  r.entries = sys.neighbors().entries();
  std::size_t contacts = 0;
  for (int z : sys.contact_numbers()) contacts += std::size_t(z);
  r.contacts = contacts / 2;
  const std::size_t b0 = sys.rebuilds();
  const double c0 = process_cpu_seconds();
  const auto t0 = clock::now();
  CALLGRIND_START_INSTRUMENTATION;
  sys.run(steps);
  CALLGRIND_STOP_INSTRUMENTATION;
  const auto t1 = clock::now();
  r.cpu_seconds = process_cpu_seconds() - c0;
  r.seconds = std::chrono::duration<double>(t1 - t0).count();
  r.ns_per_particle_step = 1e9 * r.seconds / (double(steps) * double(r.particles));
  r.rebuilds = sys.rebuilds() - b0;
  r.z_end = mean_coordination(sys);
  r.state_hash = state_hash(sys.state());
  if (time_rebuild) {  // one forced rebuild (wrap + bin + list + transpose + history transfer), median of 5
    std::vector<double> t;
    for (int k = 0; k < 5; ++k) {
      const auto a = clock::now();
      sys.rebuild();
      t.push_back(1e3 * std::chrono::duration<double>(clock::now() - a).count());
    }
    r.rebuild_ms = median(t);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Times gelmech on the gel state of a LAMMPS data file (gelmech-gel-prep)."};
  std::string data;
  std::size_t steps = 5000;
  std::vector<int> threads{1, 2};
  int reps = 3, sort_every = 0;
  std::string law = "seed";
  bool no_thermostat = false, time_rebuild = false;
  double V0 = 0;
  gel_parameters g;
  app.add_option("data", data, "gel data file (gelmech-gel-prep)")->required()->check(CLI::ExistingFile);
  app.add_option("-n,--steps", steps, "steps per timed window")->capture_default_str();
  app.add_option("-t,--threads", threads, "OpenMP thread counts, interleaved within each repetition")->delimiter(',')->capture_default_str();
  app.add_option("-r,--reps", reps, "repetitions")->capture_default_str();
  app.add_option("--law", law, "seed (contact::seed_law) or lammps (contact::lammps_law: gel.in's model exactly)")
      ->check(CLI::IsMember({"seed", "lammps"}))->capture_default_str();
  app.add_option("--V0", V0, "wall speed [D/t], kT = (0.6 V0)^2; default: the walls' speed in the data file");
  app.add_option("--skin", g.skin, "neighbour skin [D]")->capture_default_str();
  app.add_option("--seed", g.seed, "Langevin seed")->capture_default_str();
  app.add_option("--sort-every", sort_every, "spatial sort every this many rebuilds (0 = never)")->capture_default_str();
  app.add_flag("--no-thermostat", no_thermostat, "no Langevin thermostat (to isolate its cost)");
  app.add_flag("--time-rebuild", time_rebuild, "also time one forced neighbour rebuild after each window");
  std::string lanes = "auto";
  app.add_option("--lanes", lanes,
                 "pair loop: auto (the law's lane form, AVX2 lanes if the CPU has them in a baseline build), "
                 "baseline (the build target's lanes), scalar (one contact per law call)")
      ->check(CLI::IsMember({"auto", "baseline", "scalar"}))->capture_default_str();
  CLI11_PARSE(app, argc, argv);

  scene s = load(data);
  if (V0 <= 0) {
    for (std::size_t i = 0; i < s.particles.size(); ++i)
      if (s.particles.group[i] == 1) {
        V0 = s.particles.v[3 * i + 2];
        break;
      }
  }
  if (!(V0 > 0)) {
    std::fprintf(stderr, "bench_dem_gel: no wall speed in %s: pass --V0\n", data.c_str());
    return 1;
  }
  g.V0 = V0;
  const auto pk = packing_of(s.particles, s.box);
  std::printf("# bench_dem_gel: %s\n#   %s\n#   N = %zu (%zu free + %zu wall), phi = %.4f, law = %s, thermostat = %s, V0 = %g, "
              "kT = %.6g, dt = %g, skin = %g, sort_every = %d, steps = %zu, reps = %d\n",
              data.c_str(), s.title.c_str(), s.particles.size(), pk.n_free, s.particles.size() - pk.n_free, pk.phi,
              law.c_str(), no_thermostat ? "none" : "langevin", g.V0, g.kT(), g.dt, g.skin, sort_every, steps, reps);
  std::fflush(stdout);

  std::map<int, std::vector<result>> all;
  for (int rep = 1; rep <= reps; ++rep)
    for (int t : threads) {
      result r;
      if (law == "seed") {
        r = no_thermostat ? run_one<seed_law>(s, seed_params(g), g, gelmech::dem::no_thermostat{}, t, steps, sort_every, time_rebuild, lanes)
                          : run_one<seed_law>(s, seed_params(g), g, make_thermostat(g), t, steps, sort_every, time_rebuild, lanes);
      } else {
        r = no_thermostat ? run_one<lammps_law>(s, lammps_params(g), g, gelmech::dem::no_thermostat{}, t, steps, sort_every, time_rebuild, lanes)
                          : run_one<lammps_law>(s, lammps_params(g), g, make_thermostat(g), t, steps, sort_every, time_rebuild, lanes);
      }
      std::printf("RESULT law=%s thermostat=%s threads=%d rep=%d steps=%zu particles=%zu seconds=%.6f cpu_seconds=%.6f "
                  "ns_per_particle_step=%.3f lanes=%d z_start=%.4f z_end=%.4f rebuilds=%zu rebuild_ms=%.3f entries=%zu contacts=%zu state_hash=%016llx\n",
                  law.c_str(), no_thermostat ? "none" : "langevin", r.threads, rep, r.steps, r.particles, r.seconds, r.cpu_seconds,
                  r.ns_per_particle_step, r.lanes, r.z_start, r.z_end, r.rebuilds, r.rebuild_ms, r.entries, r.contacts,
                  static_cast<unsigned long long>(r.state_hash));
      std::fflush(stdout);
      all[t].push_back(r);
    }
  std::printf("# %7s %22s %10s %10s %8s %8s\n", "threads", "median ns/particle-step", "min", "max", "z", "rebuilds");
  for (const auto& [t, rs] : all) {
    std::vector<double> ns, z, nb;
    for (const auto& r : rs) {
      ns.push_back(r.ns_per_particle_step);
      z.push_back(0.5 * (r.z_start + r.z_end));
      nb.push_back(double(r.rebuilds));
    }
    std::printf("# %7d %22.1f %10.1f %10.1f %8.3f %8.0f\n", t, median(ns), *std::min_element(ns.begin(), ns.end()),
                *std::max_element(ns.begin(), ns.end()), median(z), median(nb));
  }
  return 0;
}
