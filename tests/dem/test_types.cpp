// dem::system with several materials (contact::type_table): each type pair's contact has its own law, checked by
// the analytic restitution of three head-on collisions (types 0-0, 0-1, 1-1) and of bounces off a typed plane wall;
// the critical time step of the stiffest pair (here the mixed one) against 2 sqrt(m_eff/k_n); a table whose pairs
// all have one law gives the one-material trajectory bit for bit; bad tables and types are refused by name. The
// engines' own two-material runs are tests/engines (cluster_types, plane_walls_types).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "dem/scenes.hpp"

using namespace gelmech;
using gelmech_test::open_box;

namespace {
using bounce_l = contact::law<contact::normal::hooke<double>, contact::cohesion::none<double>,
                              contact::damping::viscous<double>>;
using hooke_l = contact::law<contact::normal::hooke<double>>;
using seed_l = contact::seed_law<double>;

// Two materials, every coefficient distinct: k_n and gamma_n per type pair (0,0), (0,1), (1,1).
const double k_ab[2][2] = {{1.3, 0.8}, {0.8, 0.5}};
const double g_ab[2][2] = {{0.4, 0.25}, {0.25, 0.15}};
const double mass_of[2] = {1.7, 0.9}, radius_of[2] = {0.45, 0.35};

contact::type_table<bounce_l> bounce_table() {
  contact::type_table<bounce_l> t(2);
  for (int a = 0; a < 2; ++a)
    for (int b = a; b < 2; ++b) t.set(a, b, bounce_l::params{{k_ab[a][b]}, {}, {g_ab[a][b], 0.0}});
  return t;
}
}  // namespace

TEST_CASE("dem::system: two materials: each type pair's head-on collision has its own restitution") {
  const int pairs[3][2] = {{0, 0}, {0, 1}, {1, 1}};
  const double v_in = 0.1, gap = 0.2;
  double tc_min = 1e300;
  for (const auto& pr : pairs) {
    const double meff = mass_of[pr[0]] * mass_of[pr[1]] / (mass_of[pr[0]] + mass_of[pr[1]]);
    tc_min = std::min(tc_min, contact::damping::collision_time(k_ab[pr[0]][pr[1]], g_ab[pr[0]][pr[1]], meff));
  }
  const double dt = tc_min / 200;
  dem::particles<double> ps;
  for (int k = 0; k < 3; ++k) {  // pair k along x at y = 4 k: far from the others
    const int a = pairs[k][0], b = pairs[k][1];
    const double ra = radius_of[a], rb = radius_of[b];
    ps.add(10 * k + 1, {-(ra + gap / 2), 4.0 * k, 0}, ra, mass_of[a], dem::motion::free, 0, {v_in / 2, 0, 0}, {},
           a);
    ps.add(10 * k + 2, {rb + gap / 2, 4.0 * k, 0}, rb, mass_of[b], dem::motion::free, 0, {-v_in / 2, 0, 0}, {}, b);
  }
  dem::system<bounce_l> s(dem::by_type, ps, open_box(20.0), bounce_table(), gelmech_test::run_settings(dt, 0.1));
  CHECK(s.lanes_in_use() == 1);  // several materials: one contact per law call
  s.run(static_cast<std::size_t>((gap / v_in + 40 * tc_min) / dt));
  CHECK(s.contact_numbers() == std::vector<int>(6, 0));
  for (int k = 0; k < 3; ++k) {
    const int a = pairs[k][0], b = pairs[k][1];
    CAPTURE(a);
    CAPTURE(b);
    const double meff = mass_of[a] * mass_of[b] / (mass_of[a] + mass_of[b]);
    const double e = contact::damping::restitution(k_ab[a][b], g_ab[a][b], meff);
    const auto& p = s.state();
    const std::size_t i = s.index_of(10 * k + 1), j = s.index_of(10 * k + 2);
    const double e_run = (p.v[3 * j] - p.v[3 * i]) / v_in;
    // As dem::plane_wall's bounce test: the damping force is on until the contact opens within a step of the
    // overlap's closing, a first-order error of at most gamma_n dt.
    CHECK(!(std::abs(e_run - e) > g_ab[a][b] * dt));
    // and another pair's law would show: each other pair's restitution differs by more than ten times that bound
    for (const auto& other : pairs) {
      if (other[0] == a && other[1] == b) continue;
      const double e_other = contact::damping::restitution(k_ab[other[0]][other[1]], g_ab[other[0]][other[1]], meff);
      CHECK(std::abs(e_other - e) > 10 * g_ab[a][b] * dt);
    }
  }
}

TEST_CASE("dem::plane_wall: a wall of one material of a type table bounces each sphere type with its own pair") {
  const double v_in = 0.1, gap = 0.2;
  const int wall_type = 1;
  const double tc = contact::damping::collision_time(k_ab[1][0], g_ab[1][0], mass_of[0]);
  const double dt = std::min(tc, contact::damping::collision_time(k_ab[1][1], g_ab[1][1], mass_of[1])) / 200;
  dem::particles<double> ps;
  for (int t = 0; t < 2; ++t)
    ps.add(t + 1, {4.0 * t, 0, radius_of[t] + gap}, radius_of[t], mass_of[t], dem::motion::free, 0, {0, 0, -v_in},
           {}, t);
  typename dem::plane_wall<bounce_l>::params wp;
  wp.axis = 2;
  wp.position = 0;
  using wall_t = dem::plane_wall<bounce_l>;
  const auto table = bounce_table();
  dem::system<bounce_l, wall_t> s(dem::by_type, ps, open_box(20.0), table, gelmech_test::run_settings(dt, 0.1),
                                  wall_t(wp, table, wall_type));
  s.run(static_cast<std::size_t>((gap / v_in + 6 * tc) / dt));
  CHECK(s.term<wall_t>().contacts() == 0);
  for (int t = 0; t < 2; ++t) {
    CAPTURE(t);
    const double e = contact::damping::restitution(k_ab[wall_type][t], g_ab[wall_type][t], mass_of[t]);
    const double e_run = s.state().v[3 * s.index_of(t + 1) + 2] / v_in;
    CHECK(!(std::abs(e_run - e) > g_ab[wall_type][t] * dt));
    // the wall's pair with the other sphere type would show
    const double e_other = contact::damping::restitution(k_ab[wall_type][1 - t], g_ab[wall_type][1 - t], mass_of[t]);
    CHECK(std::abs(e_other - e) > 10 * g_ab[wall_type][t] * dt);
  }
  // bad wall and sphere types
  CHECK_THROWS_WITH_AS(wall_t(wp, table, 2), "gelmech::dem::plane_wall: wall_type = 2 must lie in [0, 1]",
                       invalid_argument);
  CHECK_THROWS_WITH_AS(wall_t(wp, contact::type_table<bounce_l>(2), 0),
                       doctest::Contains("the type pair (0, 0) of the contact law's type_table has no coefficients"),
                       invalid_argument);
}

TEST_CASE("contact::critical_time_step: two materials: the mixed pair can decide, 2 sqrt(m_eff/k_n)") {
  // k_n of the mixed pair 10: its step 2 sqrt((2/3)/10) = 0.516 is the smallest (the like pairs': 1.41 and 2.31)
  const double k[2][2] = {{1.0, 10.0}, {10.0, 1.5}};
  contact::type_table<hooke_l> t(2);
  for (int a = 0; a < 2; ++a)
    for (int b = a; b < 2; ++b) t.set(a, b, hooke_l::params{{k[a][b]}});
  const std::vector<contact::sphere_species<double>> sp{{0.5, 1.0, 0}, {0.5, 2.0, 1}};
  const double expected = 2 * std::sqrt((2.0 / 3.0) / 10.0);
  const auto lim = contact::critical_time_step<hooke_l>(t, sp);
  CHECK(!(std::abs(lim.dt_critical - expected) > 1e-12 * expected));
  CHECK(lim.mode == "normal");
  // one material (type pair (0, 0)'s coefficients for every pair) would not see it
  CHECK(contact::critical_time_step<hooke_l>(t(0, 0), sp).dt_critical > 2 * expected);
  // the system asks the same question of its particles
  dem::particles<double> ps;
  ps.add(1, {0, 0, 0}, 0.5, 1.0, dem::motion::free, 0, {}, {}, 0);
  ps.add(2, {3, 0, 0}, 0.5, 2.0, dem::motion::free, 0, {}, {}, 1);
  auto st = gelmech_test::run_settings(0.1, 0.1);
  dem::system<hooke_l> s(dem::by_type, ps, open_box(20.0), t, st);
  CHECK(!(std::abs(s.time_step_limit().dt_critical - expected) > 1e-12 * expected));
  st.dt = 0.99 * expected;
  CHECK_THROWS_WITH_AS(dem::system<hooke_l>(dem::by_type, ps, open_box(20.0), t, st), doctest::Contains("dt = "),
                       invalid_argument);
  CHECK_THROWS_WITH_AS(contact::critical_time_step<hooke_l>(t, {{0.5, 1.0, 2}}),
                       "gelmech::contact::critical_time_step: species type = 2 must lie in [0, 1]", invalid_argument);
}

TEST_CASE("dem::system: a type table whose pairs all have one law gives the one-material trajectory bit for bit") {
  // the seed's law, every coefficient distinct; types alternate; the typed system runs the scalar pair loop, the
  // other the lane form where the build has one (the kernel's claim: the two are bitwise the same)
  const seed_l::params lp{{1.3}, {0.007}, {0.4, 0.3}, {0.9, 0.45}, {0.35}};
  auto ps = gelmech_test::random_gas<double>(150, 6.0, 9.0, 20271225, 0.3);
  auto typed = ps;
  for (std::size_t i = 0; i < typed.size(); ++i) typed.type[i] = static_cast<std::int32_t>(i % 2);
  contact::type_table<seed_l> t(2);
  t.set(0, 0, lp).set(0, 1, lp).set(1, 1, lp);
  auto st = gelmech_test::run_settings(0.02, 0.2, {0, 0, -0.05});
  st.sort_every = 5;  // spatial sorts permute the types with the particles
  dem::system<seed_l> one(ps, gelmech_test::periodic_box(6.0, 9.0), lp, st);
  dem::system<seed_l> two(dem::by_type, typed, gelmech_test::periodic_box(6.0, 9.0), t, st);
  one.run(400);
  two.run(400);
  CHECK(one.rebuilds() > 5);
  gelmech_test::check_same_trajectory(one, two);
  CHECK(one.energies().total() == two.energies().total());
  int contacts = 0;
  for (int z : one.contact_numbers()) contacts += z;
  CHECK(contacts > 50);
}

TEST_CASE("contact::type_table and dem::system: bad tables and types are refused by name") {
  CHECK_THROWS_WITH_AS(contact::type_table<bounce_l>(0), "gelmech::contact::type_table: types = 0 must lie in [1, 64]",
                       invalid_argument);
  contact::type_table<bounce_l> t(2);
  CHECK_THROWS_WITH_AS(t.set(0, 2, {{1.0}, {}, {0.1, 0.0}}),
                       "gelmech::contact::type_table::set: b = 2 must lie in [0, 1]: the table has 2 types",
                       invalid_argument);
  // the law's own message, with the pair it belongs to
  CHECK_THROWS_WITH_AS(t.set(1, 0, {{-1.0}, {}, {0.1, 0.0}}), doctest::Contains("k_n = -1"), invalid_argument);
  CHECK_THROWS_WITH_AS(t.set(1, 0, {{-1.0}, {}, {0.1, 0.0}}), doctest::Contains("(type pair 1, 0 of"),
                       invalid_argument);
  t.set(0, 0, {{1.0}, {}, {0.1, 0.0}}).set(1, 1, {{0.7}, {}, {0.05, 0.0}});
  CHECK(!t.complete());
  dem::particles<double> ps;
  ps.add(3, {0, 0, 0}, 0.5, 1.0, dem::motion::free, 0, {}, {}, 0);
  ps.add(7, {2, 0, 0}, 0.5, 1.0, dem::motion::free, 0, {}, {}, 1);
  const auto st = gelmech_test::run_settings(0.02, 0.1);
  CHECK_THROWS_WITH_AS(dem::system<bounce_l>(dem::by_type, ps, open_box(20.0), t, st),
                       "gelmech::dem::system: the type pair (0, 1) of the contact law's type_table has no coefficients: "
                       "set it",
                       invalid_argument);
  t.set(0, 1, {{0.8}, {}, {0.07, 0.0}});
  CHECK(t.complete());
  CHECK(t(1, 0).normal.k_n == t(0, 1).normal.k_n);
  ps.type[1] = 2;
  CHECK_THROWS_WITH_AS(dem::system<bounce_l>(dem::by_type, ps, open_box(20.0), t, st),
                       "gelmech::dem::system: type of particle id 7 = 2 must lie in [0, 1]: the law's type_table has 2 "
                       "types",
                       invalid_argument);
  ps.type[1] = 1;  // a one-material system refuses a typed particle too
  CHECK_THROWS_WITH_AS(dem::system<bounce_l>(ps, open_box(20.0), {{1.0}, {}, {0.1, 0.0}}, st),
                       doctest::Contains("type of particle id 7 = 1 must lie in [0, 0]"), invalid_argument);
  CHECK_THROWS_WITH_AS(ps.add(8, {4, 0, 0}, 0.5, 1.0, dem::motion::free, 0, {}, {}, -1),
                       "gelmech::dem::particles::add: material = -1 must be >= 0", invalid_argument);
}
