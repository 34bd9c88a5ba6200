// gelmech-gel-prep: builds the seed's gel scene (gen_gel.py's recipe) and runs flocculation + compression with
// the seed law and Langevin until the mean coordination of the free particles reaches z >= zhalt (gel.in's
// `fix halt ... v_zm >= zhalt`), then writes the state as a LAMMPS data file, the common starting point of
// gelmech's and LAMMPS' timings (bench_dem_gel, compare_lammps.py).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#if defined(__linux__)
#include <unistd.h>
#endif

#include <CLI/CLI.hpp>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "gel_scene.hpp"

using namespace gelmech_bench;

int main(int argc, char** argv) {
#if defined(__linux__)
  // On a shared machine, OpenMP threads spinning at barriers (libgomp's default policy) run 5-10x slower as soon
  // as another process wants a core; a long preparation waits passively unless the caller chose otherwise.
  // libgomp reads the variable when it is loaded: set it and re-execute once.
  if (std::getenv("OMP_WAIT_POLICY") == nullptr) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);
  }
#endif
  CLI::App app{"Builds the seed's gel scene and compresses it to z >= zhalt; writes a LAMMPS data file."};
  std::string out = "gel.data";
  std::size_t n = 20000;
  double L = 30, phi0 = 0.06, zhalt = 3.0, phi_max = 0.6, prep_skin = 0.2;
  std::size_t floc_steps = 0, check_every = 1000, report_every = 20000, max_steps = 5000000;
  std::uint64_t place_seed = 1;
  int threads = 2, sort_every = 20;
  gel_parameters g;
  app.add_option("-o,--out", out, "output data file")->capture_default_str();
  app.add_option("-N,--free", n, "free particles")->capture_default_str();
  app.add_option("-L,--length", L, "box length in x and y [D]")->capture_default_str();
  app.add_option("--phi0", phi0, "initial free-particle volume fraction")->capture_default_str();
  app.add_option("--V0", g.V0, "wall speed, each wall [D/t]; kT = (0.6 V0)^2")->capture_default_str();
  app.add_option("--zhalt", zhalt, "stop once the free particles' mean coordination reaches this")->capture_default_str();
  app.add_option("--phi-max", phi_max, "give up (exit 2) beyond this volume fraction")->capture_default_str();
  app.add_option("--floc-steps", floc_steps, "flocculation steps with the walls at rest before compressing")->capture_default_str();
  app.add_option("--skin", prep_skin, "neighbour skin during the preparation [D]")->capture_default_str();
  app.add_option("--check-every", check_every, "steps between coordination checks")->capture_default_str();
  app.add_option("--report-every", report_every, "steps between progress lines")->capture_default_str();
  app.add_option("--max-steps", max_steps, "give up (exit 2) after this many steps")->capture_default_str();
  app.add_option("--place-seed", place_seed, "seed of the initial random placement")->capture_default_str();
  app.add_option("--seed", g.seed, "Langevin seed")->capture_default_str();
  app.add_option("--threads", threads, "OpenMP threads")->capture_default_str();
  app.add_option("--sort-every", sort_every, "spatial sort every this many neighbour rebuilds (0 = never)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
#if defined(_OPENMP)
  omp_set_num_threads(threads);
#endif
  g.skin = prep_skin;
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();

  scene s = initial_gel(n, L, phi0, g.kT(), g.V0, place_seed);
  const std::size_t ntot = s.particles.size();
  std::printf("# gelmech-gel-prep: N = %zu free + %zu wall, L = %g, H = %.10g, phi0 = %g, V0 = %g, kT = %.6g, damp = %g,"
              " dt = %g, skin = %g, threads = %d, OMP_WAIT_POLICY = %s\n",
              n, ntot - n, L, s.box.hi[2] - 1.0, phi0, g.V0, g.kT(), g.damp, g.dt, g.skin, threads,
              std::getenv("OMP_WAIT_POLICY") ? std::getenv("OMP_WAIT_POLICY") : "(default)");
  std::fflush(stdout);

  // flocculation with the walls at rest, then compression at +-V0 (walls keep the velocity set below)
  auto walls_at = [&](auto& sys, double v) {
    sys.set_group_velocity(1, {0, 0, v});
    sys.set_group_velocity(2, {0, 0, -v});
  };
  gelmech::dem::system<seed_law, thermostat> sys(s.particles, s.box, seed_params(g), make_settings(g, sort_every),
                                                 make_thermostat(g));
  if (floc_steps > 0) walls_at(sys, 0.0);
  std::printf("# %10s %10s %9s %7s %6s %9s %8s %9s\n", "step", "time", "gap", "phi", "z", "rebuilds", "wall[s]",
              "ns/p-step");
  double z = 0;
  std::size_t step = 0, last_report = 0;
  auto last_t = clock::now();
  auto report = [&](bool force) {
    if (!force && step - last_report < report_every) return;
    const auto now = clock::now();
    const double dt_wall = std::chrono::duration<double>(now - last_t).count();
    const auto pk = packing_of(sys.state(), sys.domain());
    std::printf("  %10zu %10.1f %9.4f %7.4f %6.3f %9zu %8.0f %9.1f\n", step, double(step) * g.dt, pk.gap, pk.phi, z,
                sys.rebuilds(), std::chrono::duration<double>(now - t0).count(),
                step > last_report ? 1e9 * dt_wall / (double(step - last_report) * double(ntot)) : 0.0);
    std::fflush(stdout);
    last_report = step;
    last_t = now;
  };
  bool compressing = floc_steps == 0;
  while (true) {
    sys.run(check_every);
    step += check_every;
    if (!compressing && step >= floc_steps) {
      walls_at(sys, g.V0);
      compressing = true;
    }
    z = mean_coordination(sys);
    report(false);
    if (compressing && z >= zhalt) break;
    const auto pk = packing_of(sys.state(), sys.domain());
    if (pk.phi > phi_max || step >= max_steps) {
      report(true);
      std::fprintf(stderr, "gelmech-gel-prep: z = %.3f < %g at phi = %.4f after %zu steps: giving up\n", z, zhalt, pk.phi, step);
      return 2;
    }
  }
  report(true);
  sys.rebuild();  // wraps every position into the periodic box (LAMMPS would otherwise wrap them on reading)
  const auto pk = packing_of(sys.state(), sys.domain());
  char title[512];
  std::snprintf(title, sizeof title,
                "gel state by gelmech-gel-prep: N=%zu free, %zu wall, L=%g, phi0=%g, V0=%g, kT=%.6g, damp=%g, dt=%g, "
                "seed law, step=%zu, gap=%.6f, phi=%.5f, z=%.4f",
                n, ntot - n, L, phi0, g.V0, g.kT(), g.damp, g.dt, step, pk.gap, pk.phi, z);
  scene done{sys.state(), sys.domain(), title};
  save(out, done);
  std::printf("# wrote %s: step %zu, phi = %.5f, z = %.4f, %.0f s\n", out.c_str(), step, pk.phi, z,
              std::chrono::duration<double>(clock::now() - t0).count());
  return 0;
}
