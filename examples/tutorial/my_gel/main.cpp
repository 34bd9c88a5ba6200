// The tutorial's program (docs/tutorial.md, step 5). Part 1: the seed's yield-stress law (Eq. 21) for the stronger
// Table I attraction at three volume fractions. Part 2: two touching spheres with the seed's contact law settle
// where the Hookean repulsion balances the attraction, at overlap delta = F0 / k_n; the program checks that.
#include <cmath>
#include <cstdio>

#include <gelmech/contact.hpp>
#include <gelmech/dem.hpp>
#include <gelmech/theory.hpp>

int main() {
  using namespace gelmech;

  // ---- 1. theory: e_y and P_Y of Eq. (21), reduced units D = k_n = 1 ----
  theory::yield_params<double> y;  // Table I: k_t = k_n, mu = mu_r = 0.5, d_f = 2.3, alpha = 3.3 phi^(4/3)
  y.F0 = 0.025;
  std::printf("%8s %12s %12s %10s\n", "phi", "e_y", "P_Y", "dlnP/dlnphi");
  for (double phi : {0.15, 0.2, 0.3}) {
    const auto p = theory::yield_at(y, phi);
    std::printf("%8.3f %12.6g %12.6g %10.4f\n", p.phi, p.strain, p.stress, p.exponent);
  }

  // ---- 2. DEM: two spheres (D = m = 1) in contact, at rest ----
  using Law = contact::seed_law<double>;  // Hooke + constant attraction + damping + Cundall-Strack + epsd2 rolling
  const double F0 = 0.025, gamma_n = 0.5;
  const Law::params law{{1.0}, {F0}, {gamma_n, 0.0}, {1.0, 0.5}, {0.5}};  // k_n; F0; gamma_n, gamma_t; k_t, mu; mu_r
  dem::particles<double> ps;
  ps.add(1, {0, 0, 0}, 0.5, 1.0, dem::motion::free, 0);  // id, position, radius, mass, motion, group
  ps.add(2, {0.999, 0, 0}, 0.5, 1.0, dem::motion::free, 0);  // overlapping by 1e-3: in contact
  dem::settings<double> st;
  st.dt = contact::damping::collision_time(1.0, gamma_n, 0.5) / 50;  // 1/50 of the contact time
  st.skin = 0.2;
  const dem::box<double> box{{-10, -10, -10}, {10, 10, 10}, {false, false, false}};
  dem::system<Law> sys(ps, box, law, st);
  for (int k = 0; k < 20000; ++k) sys.step();
  const auto& p = sys.state();
  const std::size_t a = sys.index_of(1), b = sys.index_of(2);
  const double gap = std::abs(p.x[3 * b] - p.x[3 * a]);
  const double overlap = 1.0 - gap;
  std::printf("settled overlap %.9f, F0 / k_n = %.9f\n", overlap, F0);
  return std::abs(overlap - F0) <= 1e-6 ? 0 : 1;  // equilibrium k_n delta = F0 (damped to well below 1e-6)
}
