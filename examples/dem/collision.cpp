// Two spheres colliding head-on (optionally off-centre and spinning) with the seed's contact law: prints the
// measured normal restitution and contact duration next to the analytic values of the damped Hookean contact.
#include <cmath>
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "../common/program.hpp"
#include <gelmech/contact.hpp>
#include <gelmech/core/version.hpp>
#include <gelmech/dem.hpp>

int main(int argc, char** argv) {
  using namespace gelmech;
  CLI::App app{"gelmech-collision: two spheres (D = m = k_n = 1) colliding with the seed's contact law"};
  double speed = 0.2, gamma_n = 0.5, F0 = 0.0, mu = 0.5, mu_r = 0.5, offset = 0.0, spin = 0.0, dt = 0.0;
  app.add_option("--speed", speed, "closing speed [D/t]")->capture_default_str();
  app.add_option("--gamma-n", gamma_n, "normal damping per unit effective mass [1/t]")->capture_default_str();
  app.add_option("--F0", F0, "constant attraction while touching [k_n D]")->capture_default_str();
  app.add_option("--mu", mu, "friction coefficient")->capture_default_str();
  app.add_option("--mu-r", mu_r, "rolling friction coefficient")->capture_default_str();
  app.add_option("--offset", offset, "impact parameter [D]")->capture_default_str();
  app.add_option("--spin", spin, "initial spin of sphere 1 about z [1/t]")->capture_default_str();
  app.add_option("--dt", dt, "time step [t] (default: 1/100 of the contact time)");
  app.set_version_flag("--version", std::string("gelmech-collision ") + gelmech::version_string);
  app.footer("Exit codes: 0 done; 1 bad input; 2 bad command line.");
  if (const int rc = gelmech_programs::parse_command_line(app, argc, argv); rc >= 0) return rc;
  try {
    using L = contact::seed_law<double>;
    const L::params lp{{1.0}, {F0}, {gamma_n, 0.0}, {1.0, mu}, {mu_r}};
    const double tc = contact::damping::collision_time(1.0, gamma_n, 0.5);
    if (dt == 0) dt = tc / 100;
    dem::particles<double> ps;
    const double gap = 0.05;
    ps.add(1, {0, 0, 0}, 0.5, 1.0, dem::motion::free, 0, {speed / 2, 0, 0}, {0, 0, spin});
    ps.add(2, {1 + gap, offset, 0}, 0.5, 1.0, dem::motion::free, 0, {-speed / 2, 0, 0});
    dem::settings<double> st;
    st.dt = dt;
    st.skin = 0.2;
    dem::box<double> b{{-50, -50, -50}, {50, 50, 50}, {false, false, false}};
    dem::system<L> sys(ps, b, lp, st);
    const std::size_t a = sys.index_of(1), c = sys.index_of(2);
    auto normal_speed = [&] {
      const auto& p = sys.state();
      double n[3], r = 0, vn = 0;
      for (int k = 0; k < 3; ++k) {
        n[k] = p.x[3 * c + k] - p.x[3 * a + k];
        r += n[k] * n[k];
      }
      r = std::sqrt(r);
      for (int k = 0; k < 3; ++k) vn += (p.v[3 * c + k] - p.v[3 * a + k]) * n[k] / r;
      return std::make_pair(r, vn);
    };
    const double v_in = -normal_speed().second;
    bool touched = false, separated = false;
    std::size_t steps_in_contact = 0;
    for (std::size_t k = 0; k < static_cast<std::size_t>(20 * tc / dt) && !separated; ++k) {
      sys.step();
      const auto rv = normal_speed();
      if (rv.first < 1.0) {
        touched = true;
        ++steps_in_contact;
      } else if (touched) {
        separated = true;
      }
    }
    std::printf("gelmech-collision: k_n = 1, gamma_n = %g, F0 = %g, mu = %g, mu_r = %g, dt = %g\n", gamma_n, F0, mu,
                mu_r, dt);
    if (!separated) {
      std::printf("the spheres did not separate (the attraction F0 = %g held them): they stuck together\n", F0);
      return 0;
    }
    const double e = normal_speed().second / v_in;
    std::printf("normal restitution  measured %.6f   analytic (F0 = 0, head-on) %.6f\n", e,
                contact::damping::restitution(1.0, gamma_n, 0.5));
    std::printf("contact duration    measured %.4f   analytic %.4f\n", double(steps_in_contact) * dt, tc);
    const auto& p = sys.state();
    std::printf("spins after:        sphere 1 (%.4g %.4g %.4g), sphere 2 (%.4g %.4g %.4g)\n", p.omega[3 * a],
                p.omega[3 * a + 1], p.omega[3 * a + 2], p.omega[3 * c], p.omega[3 * c + 1], p.omega[3 * c + 2]);
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "error: %s\n", ex.what());
    return 1;
  }
  return 0;
}
