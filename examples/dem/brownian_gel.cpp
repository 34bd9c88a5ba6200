// A small Brownian gel forming: spheres placed at random in a periodic box, with the seed's contact law (constant
// attraction F0 while touching, friction, rolling resistance) and Langevin noise. Prints the mean coordination
// number as flocs grow and connect, with the fraction of isolated particles.
#include <cmath>
#include <cstdio>
#include <exception>
#include <random>
#include <vector>

#include <CLI/CLI.hpp>

#include <gelmech/contact.hpp>
#include <gelmech/dem.hpp>

int main(int argc, char** argv) {
  using namespace gelmech;
  CLI::App app{"gelmech-brownian-gel: a Brownian gel forming in a periodic box (seed's law, Langevin noise)"};
  std::size_t n = 2000, steps = 40000, every = 2000;
  double phi = 0.15, F0 = 0.005, kT = 1e-4, damp = 100, dt = 0.05;
  std::uint64_t seed = 1;
  int threads = 0;
  app.add_option("--n", n, "number of spheres")->capture_default_str();
  app.add_option("--phi", phi, "volume fraction")->capture_default_str();
  app.add_option("--F0", F0, "attraction [k_n D]")->capture_default_str();
  app.add_option("--kT", kT, "temperature [k_n D^2]")->capture_default_str();
  app.add_option("--damp", damp, "Langevin damping time [t]")->capture_default_str();
  app.add_option("--dt", dt, "time step [t]")->capture_default_str();
  app.add_option("--steps", steps, "number of steps")->capture_default_str();
  app.add_option("--every", every, "report interval [steps]")->capture_default_str();
  app.add_option("--seed", seed, "random seed (placement and noise)")->capture_default_str();
  app.add_option("--threads", threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    require_open_interval("gelmech-brownian-gel", "phi", phi, 0.0, 0.5);
    if (n < 2) throw_invalid_argument("gelmech-brownian-gel", "n", n, "must be >= 2");
    if (every == 0) throw_invalid_argument("gelmech-brownian-gel", "every", every, "must be >= 1");
    const double pi = 3.141592653589793;
    const double L = std::cbrt(double(n) * pi / 6 / phi);
    dem::particles<double> ps;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, L);
    std::vector<std::array<double, 3>> placed;
    auto image = [&](double d) { return d - L * std::round(d / L); };
    while (placed.size() < n) {
      const std::array<double, 3> x{u(rng), u(rng), u(rng)};
      bool ok = true;
      for (const auto& y : placed) {
        const double dx = image(x[0] - y[0]), dy = image(x[1] - y[1]), dz = image(x[2] - y[2]);
        if (dx * dx + dy * dy + dz * dz < 1.0) {
          ok = false;
          break;
        }
      }
      if (ok) {
        placed.push_back(x);
        ps.add(static_cast<std::int64_t>(placed.size()), x, 0.5, 1.0);
      }
    }
    using L_t = contact::seed_law<double>;
    const L_t::params lp{{1.0}, {F0}, {0.75, 0.0}, {1.0, 0.5}, {0.5}};
    dem::settings<double> st;
    st.dt = dt;
    st.skin = 0.2;
    st.threads = threads;
    dem::box<double> b{{0, 0, 0}, {L, L, L}, {true, true, true}};
    dem::langevin<double> th({kT, damp, true, seed});
    dem::system<L_t, dem::langevin<double>> sys(ps, b, lp, st, th);
    std::printf("gelmech-brownian-gel: N = %zu, phi = %g, box %.3f^3, F0 = %g, kT = %g, dt = %g (critical %.3f)\n", n,
                phi, L, F0, kT, dt, sys.time_step_limit().dt_critical);
    std::printf("%10s %10s %18s %12s\n", "step", "time", "mean coordination", "isolated");
    for (std::size_t done = 0; done <= steps; done += every) {
      const auto z = sys.contact_numbers();
      double zm = 0, iso = 0;
      for (int c : z) {
        zm += c;
        iso += (c == 0);
      }
      std::printf("%10zu %10.1f %18.3f %11.1f%%\n", done, sys.time(), zm / double(n), 100 * iso / double(n));
      std::fflush(stdout);
      if (done + every <= steps) sys.run(every);
    }
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "error: %s\n", ex.what());
    return 1;
  }
  return 0;
}
