// A small Brownian gel forming: spheres placed at random in a periodic box, with the seed's contact law (constant
// attraction F0 while touching, friction, rolling resistance) and Langevin noise. Prints the mean coordination
// number as flocs grow and connect, with the fraction of isolated particles.
#include <cmath>
#include <cstdio>
#include <exception>
#include <random>
#include <vector>

#include <CLI/CLI.hpp>

#include "../common/program.hpp"

#include <gelmech/contact.hpp>
#include <gelmech/core/version.hpp>
#include <gelmech/dem.hpp>

int main(int argc, char** argv) {
  using namespace gelmech;
  CLI::App app{"gelmech-brownian-gel: a Brownian gel forming in a periodic box (seed's law, Langevin noise)"};
  std::size_t n = 2000, steps = 40000, every = 2000;
  double phi = 0.15, F0 = 0.005, kT = 1e-4, damp = 100, dt = 0.05;
  std::uint64_t seed = 1;
  int threads = 0;
  app.set_version_flag("--version", std::string("gelmech-brownian-gel ") + gelmech::version_string);
  app.footer("Exit codes: 0 done; 1 bad input; 2 bad command line.");
  app.add_option("--n", n, "number of spheres")->capture_default_str()->check(gelmech_programs::non_negative_integer());
  app.add_option("--phi", phi, "volume fraction")->capture_default_str();
  app.add_option("--F0", F0, "attraction [k_n D]")->capture_default_str();
  app.add_option("--kT", kT, "temperature [k_n D^2]")->capture_default_str();
  app.add_option("--damp", damp, "Langevin damping time [t]")->capture_default_str();
  app.add_option("--dt", dt, "time step [t]")->capture_default_str();
  app.add_option("--steps", steps, "number of steps")->capture_default_str()->check(gelmech_programs::non_negative_integer());
  app.add_option("--every", every, "report interval [steps]")->capture_default_str()->check(gelmech_programs::non_negative_integer());
  app.add_option("--seed", seed, "random seed (placement and noise)")->capture_default_str()->check(gelmech_programs::non_negative_integer());
  app.add_option("--threads", threads, "OpenMP threads (0: OMP_NUM_THREADS or all cores)")->capture_default_str();
  if (const int rc = gelmech_programs::parse_command_line(app, argc, argv); rc >= 0) return rc;
  try {
    // Random sequential placement jams near phi = 0.38; it is asked for at most 0.35 here.
    require_open_interval("gelmech-brownian-gel", "phi", phi, 0.0, 0.35);
    if (n < 2 || n > 10000000) throw_invalid_argument("gelmech-brownian-gel", "n", n, "must lie in [2, 1e7]");
    if (every == 0) throw_invalid_argument("gelmech-brownian-gel", "every", every, "must be >= 1");
    const double pi = 3.141592653589793;
    const double L = std::cbrt(double(n) * pi / 6 / phi);
    dem::particles<double> ps;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, L);
    // Random sequential placement on a cell grid (cells of side >= D: overlaps are found in the 27 around a cell),
    // giving up after 1000 attempts per sphere.
    const int m = std::max(1, static_cast<int>(std::floor(L)));
    const double h = L / m;
    std::vector<std::vector<std::array<double, 3>>> cells(static_cast<std::size_t>(m) * m * m);
    auto cell = [&](double c) { return std::min(m - 1, std::max(0, static_cast<int>(c / h))); };
    auto wrap = [&](int c) { return (c % m + m) % m; };
    auto image = [&](double d) { return d - L * std::round(d / L); };
    std::size_t placed = 0, attempts = 0;
    const std::size_t max_attempts = 1000 * n;
    while (placed < n) {
      if (++attempts > max_attempts)
        throw_invalid_argument("gelmech-brownian-gel", "phi", phi,
                               ("is not reached: random placement put " + std::to_string(placed) + " of " +
                                std::to_string(n) + " spheres in " + std::to_string(max_attempts) +
                                " attempts (lower --phi)").c_str());
      const std::array<double, 3> x{u(rng), u(rng), u(rng)};
      const int cx = cell(x[0]), cy = cell(x[1]), cz = cell(x[2]);
      bool ok = true;
      for (int a = -1; a <= 1 && ok; ++a)
        for (int b = -1; b <= 1 && ok; ++b)
          for (int c = -1; c <= 1 && ok; ++c) {
            const auto& here = cells[static_cast<std::size_t>((wrap(cx + a) * m + wrap(cy + b)) * m + wrap(cz + c))];
            for (const auto& y : here) {
              const double dx = image(x[0] - y[0]), dy = image(x[1] - y[1]), dz = image(x[2] - y[2]);
              if (dx * dx + dy * dy + dz * dz < 1.0) {
                ok = false;
                break;
              }
            }
          }
      if (ok) {
        cells[static_cast<std::size_t>((cx * m + cy) * m + cz)].push_back(x);
        ps.add(static_cast<std::int64_t>(++placed), x, 0.5, 1.0);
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
