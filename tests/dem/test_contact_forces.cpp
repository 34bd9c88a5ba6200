// dem::contact_forces: the contact network a viewer and a force-chain analysis get, against the forces the law
// must give (a pair at rest: k_n delta - F0 along the centre line, no friction; through the periodic boundary the
// branch vector reaches the image of j that i touches), and the split of a sheared contact's force into its
// normal and tangential parts.
#include <doctest/doctest.h>

#include <cmath>

#include "dem/scenes.hpp"
#include "gelmech/dem/contact_forces.hpp"

using namespace gelmech;

namespace {
using L = contact::seed_law<double>;
// every coefficient distinct: a swap of two of them changes the forces checked here
const L::params law_params{{1.3}, {0.004}, {0.7, 0.3}, {0.9, 0.45}, {0.2}};

dem::settings<double> settings() {
  dem::settings<double> st;
  st.dt = 0.01;
  st.skin = 0.2;
  return st;
}
}  // namespace

TEST_CASE("dem::contact_forces: a pair at rest across the periodic boundary carries k_n delta - F0, no friction") {
  const double L_box = 6, delta = 0.1;
  dem::particles<double> ps;
  ps.add(7, {0.2, 3.0, 2.0}, 0.5, 1.0, dem::motion::free, 0);
  ps.add(3, {L_box - 0.7, 3.0, 2.0}, 0.5, 1.0, dem::motion::free, 0);  // 0.9 = 1 - delta through x = 0
  ps.add(11, {3.0, 3.0, 2.0}, 0.5, 1.0, dem::motion::free, 0);         // touches nothing
  const dem::box<double> b{{0, 0, -1}, {L_box, L_box, 5}, {true, true, false}};
  dem::system<L> sys(ps, b, law_params, settings());
  const auto c = dem::contact_forces(sys);
  REQUIRE(c.size() == 1);
  const auto& e = c[0];
  const auto& p = sys.state();
  CHECK(((e.id_i == 7 && e.id_j == 3) || (e.id_i == 3 && e.id_j == 7)));
  CHECK(p.id[e.i] == e.id_i);
  CHECK(p.id[e.j] == e.id_j);
  // tolerance: a few roundings of numbers of order 1 (positions 0.2 and 5.3, radii 0.5)
  const double tol = 1e-14;
  const double expected_fn = 1.3 * delta - 0.004;  // at rest: no damping, cohesion F0 while touching
  CHECK(std::abs(e.overlap - delta) <= tol);
  CHECK(std::abs(e.normal - expected_fn) <= tol);
  CHECK(e.tangential <= tol);
  // the branch runs from i to the image of j it touches: length 1 - delta along x, across the boundary
  const double sign = e.id_i == 7 ? -1.0 : 1.0;  // 7 sits right of the boundary, 3 left of it
  CHECK(std::abs(e.branch[0] - sign * (1 - delta)) <= tol);
  CHECK(std::abs(e.branch[1]) <= tol);
  CHECK(std::abs(e.branch[2]) <= tol);
  // the force on i is repulsive: it pushes i away from j, against the branch
  CHECK(e.force[0] * e.branch[0] < 0);
  CHECK(std::abs(std::abs(e.force[0]) - expected_fn) <= tol);
}

TEST_CASE("dem::contact_forces: a sheared contact's force splits into its normal and its tangential part") {
  dem::particles<double> ps;
  ps.add(1, {0.0, 0.0, 0.0}, 0.5, 1.0, dem::motion::free, 0);
  ps.add(2, {0.95, 0.0, 0.0}, 0.5, 1.0, dem::motion::free, 0, {0.0, 0.02, 0.01});
  dem::system<L> sys(ps, gelmech_test::open_box<double>(), law_params, settings());
  for (int k = 0; k < 5; ++k) sys.step();
  const auto c = dem::contact_forces(sys);
  REQUIRE(c.size() == 1);
  const auto& e = c[0];
  const double r = std::sqrt(e.branch[0] * e.branch[0] + e.branch[1] * e.branch[1] + e.branch[2] * e.branch[2]);
  CHECK(std::abs(r - (1 - e.overlap)) <= 1e-14);
  double f2 = 0, fn = 0;
  for (int k = 0; k < 3; ++k) {
    f2 += e.force[k] * e.force[k];
    fn -= e.force[k] * e.branch[k] / r;  // n = -branch / r
  }
  CHECK(std::abs(fn - e.normal) <= 1e-15);
  CHECK(std::abs(e.normal * e.normal + e.tangential * e.tangential - f2) <= 1e-14 * f2);
  // friction resists the shear: non-zero, and at most the Coulomb cap mu k_n delta (seed: cap on the elastic part)
  CHECK(e.tangential > 1e-5);
  CHECK(e.tangential <= 0.45 * 1.3 * e.overlap * (1 + 1e-12));
  // the force on i is what the system applied to i (the pair is alone)
  const auto& p = sys.state();
  for (int k = 0; k < 3; ++k) CHECK(std::abs(e.force[k] - p.f[3 * e.i + k]) <= 1e-15);
}
