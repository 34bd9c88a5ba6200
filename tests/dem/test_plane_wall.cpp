// dem::plane_wall: a sphere at rest on a floor (overlap (m g + F0)/k_n), the restitution of a damped bounce off a
// floor and a ceiling with the wall's m_eff = m (against the analytic exp(-gamma t_c/2)), a moving floor, a sliding
// sphere that ends rolling at v0 a^2/(0.4 R^2 + a^2), energy conservation of an undamped bounce, and checkpoints,
// sorting and threads that leave the trajectory bitwise the same. Every coefficient is distinct (k_t != k_n, ...).
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "dem/scenes.hpp"

using namespace gelmech;
using gelmech_test::open_box;

namespace {
using seed_l = contact::seed_law<double>;
using bounce_l = contact::law<contact::normal::hooke<double>, contact::cohesion::none<double>,
                              contact::damping::viscous<double>>;
using friction_l = contact::law<contact::normal::hooke<double>, contact::cohesion::none<double>,
                                contact::damping::viscous<double>, contact::tangential::cundall_strack<double>>;
const double k_n = 1.3, F0 = 0.007, gamma_n = 0.4, gamma_t = 0.3, k_t = 0.9, mu = 0.45, mu_r = 0.35;
const seed_l::params seed_params{{k_n}, {F0}, {gamma_n, gamma_t}, {k_t, mu}, {mu_r}};


template <class Law>
dem::plane_wall<Law> floor_at(double z, const typename Law::params& lp, double velocity = 0, int side = 1) {
  typename dem::plane_wall<Law>::params p;
  p.axis = 2;
  p.position = z;
  p.side = side;
  p.velocity = velocity;
  return dem::plane_wall<Law>(p, Law::mix(lp));
}
}  // namespace

TEST_CASE("dem::plane_wall: a sphere at rest on a floor overlaps it by (m g + F0)/k_n") {
  const double m = 1.7, R = 0.6, g = 0.02;
  dem::particles<double> ps;
  ps.add(5, {0.3, -0.2, 1.0 + R}, R, m, dem::motion::free, 0, {0, 0, 0}, {0, 0, 0});
  using wall_t = dem::plane_wall<seed_l>;
  const double dt = 0.05 * 2 * M_PI / std::sqrt(k_n / m);
  dem::system<seed_l, wall_t> s(ps, open_box(20.0), seed_params, gelmech_test::run_settings(dt, 0.1, {0, 0, -g}),
                                floor_at<seed_l>(1.0, seed_params));
  s.run(20000);  // damping time 2/gamma_n = 5: 100 of them
  const double delta = 1.0 + R - s.state().x[2];
  const double expected = (m * g + F0) / k_n;  // k_n delta - F0 = m g
  CHECK(!(std::abs(delta - expected) > 1e-10 * expected));
  const auto fw = s.term<wall_t>().wall_force();
  CHECK(!(std::abs(fw[2] + m * g) > 1e-12));  // the floor carries the weight (the attraction is internal)
  CHECK(!(std::abs(fw[0]) + std::abs(fw[1]) > 1e-14));
  CHECK(s.term<wall_t>().contacts() == 1);
  CHECK(s.state().x[0] == 0.3);  // no sideways force on a sphere at rest
}

TEST_CASE("dem::plane_wall: a damped bounce off a floor and a ceiling has the restitution of m_eff = m") {
  const double m = 1.7, R = 0.45, v_in = 0.1;
  const bounce_l::params lp{{k_n}, {}, {gamma_n, 0.0}};
  const double e = contact::damping::restitution(k_n, gamma_n, m);
  CHECK(std::abs(e - contact::damping::restitution(k_n, gamma_n, m / 2)) > 0.05);  // a pair's m_eff would show
  const double tc = contact::damping::collision_time(k_n, gamma_n, m);
  for (int side : {1, -1}) {
    CAPTURE(side);
    double err[2] = {0, 0};
    for (int halve : {0, 1}) {
      dem::particles<double> ps;
      // the sphere 0.2 D from the plane, moving towards it
      const double w = side > 0 ? -1.0 : 3.0;
      ps.add(9, {0.1, 0.2, w + side * (R + 0.2)}, R, m, dem::motion::free, 0, {0, 0, -side * v_in}, {0, 0, 0});
      using wall_t = dem::plane_wall<bounce_l>;
      const double dt = tc / (200 << halve);
      dem::system<bounce_l, wall_t> s(ps, open_box(20.0), lp, gelmech_test::run_settings(dt, 0.1), floor_at<bounce_l>(w, lp, 0, side));
      s.run(static_cast<std::size_t>((0.2 / v_in + 3 * tc) / dt));
      CHECK(s.term<wall_t>().contacts() == 0);
      const double v_out = side * s.state().v[2];
      CHECK(v_out > 0);
      err[halve] = std::abs(v_out / v_in - e);
      // The damping force -gamma_n m v_n is still on when the overlap closes and the contact opens within a step
      // of it: a first-order error, at most gamma_n dt of the outgoing velocity (a factor 2 in m_eff is 10 %).
      CHECK(!(err[halve] > gamma_n * dt));
    }
    CHECK(!(err[1] > 0.6 * err[0]));  // and it halves with the step: the rebound converges to the analytic one
  }
}

TEST_CASE("dem::plane_wall: a floor moving at constant velocity carries a resting sphere with it") {
  const double m = 1.25, R = 0.55, g = 0.03, u = 0.004;
  dem::particles<double> ps;
  ps.add(2, {0.0, 0.0, R - (m * g + F0) / k_n}, R, m, dem::motion::free, 0, {0, 0, u}, {0, 0, 0});
  using wall_t = dem::plane_wall<seed_l>;
  const double dt = 0.02;
  dem::system<seed_l, wall_t> s(ps, open_box(20.0), seed_params, gelmech_test::run_settings(dt, 0.1, {0, 0, -g}),
                                floor_at<seed_l>(0.0, seed_params, u));
  const std::size_t n = 3000;
  s.run(n);
  const double t = double(n) * dt;
  CHECK(s.term<wall_t>().position() == doctest::Approx(u * t).epsilon(1e-14));
  // at rest relative to the floor: no damping force, the overlap of the static case
  CHECK(!(std::abs(s.state().v[2] - u) > 1e-12));
  const double delta = R - (s.state().x[2] - u * t);
  CHECK(!(std::abs(delta - (m * g + F0) / k_n) > 1e-10));
}

TEST_CASE("dem::plane_wall: a sliding sphere ends rolling at v0 a^2 / (0.4 R^2 + a^2), a = R - delta/2") {
  // On the floor, the normal force does not couple to the tangential motion: m v - (I/a) omega_y is conserved by
  // the friction force (lever a both for the slip and the torque in the seed convention), and the motion ends
  // when the contact point sticks and the spring has relaxed, v = a omega_y.
  const double m = 1.4, R = 0.5, g = 0.05, v0 = 0.06;
  const friction_l::params lp{{k_n}, {}, {gamma_n, gamma_t}, {k_t, mu}};
  const double delta = m * g / k_n, a = R - 0.5 * delta;
  dem::particles<double> ps;
  ps.add(4, {0.0, 0.0, R - delta}, R, m, dem::motion::free, 0, {v0, 0, 0}, {0, 0, 0});
  using wall_t = dem::plane_wall<friction_l>;
  dem::system<friction_l, wall_t> s(ps, open_box(200.0), lp, gelmech_test::run_settings(0.02, 0.1, {0, 0, -g}),
                                    floor_at<friction_l>(0.0, lp));
  s.run(40000);
  const double v_end = v0 * a * a / (0.4 * R * R + a * a);
  CHECK(!(std::abs(s.state().v[0] - v_end) > 1e-9 * v_end));
  CHECK(!(std::abs(s.state().omega[1] - v_end / a) > 1e-9 * v_end / a));
  CHECK(std::abs(v_end - v0 * 5.0 / 7.0) > 1e-3 * v0);  // a = R would be visible
  CHECK(!(std::abs(s.state().x[2] - (R - delta)) > 1e-12));
}

TEST_CASE("dem::plane_wall: an undamped bounce under gravity conserves kinetic + gravity + wall energy") {
  const double m = 0.8, R = 0.5, g = 0.04;
  const bounce_l::params lp{{k_n}, {}, {0.0, 0.0}};
  dem::particles<double> ps;
  ps.add(1, {0.0, 0.0, 2.0}, R, m, dem::motion::free, 0, {0, 0, 0}, {0, 0, 0});
  using wall_t = dem::plane_wall<bounce_l>;
  const double dt = 0.01 * 2 * M_PI / std::sqrt(k_n / m);
  dem::system<bounce_l, wall_t> s(ps, open_box(20.0), lp, gelmech_test::run_settings(dt, 0.1, {0, 0, -g}), floor_at<bounce_l>(0.0, lp));
  const auto e0 = s.energies();
  const double E0 = e0.total();
  double worst = 0, in_contact = 0;
  for (int k = 0; k < 20000; ++k) {
    s.step();
    const auto e = s.energies();
    worst = gelmech_test::nan_max(worst, std::abs(e.total() - E0));
    in_contact = gelmech_test::nan_max(in_contact, e.terms);
  }
  CAPTURE(worst);
  CAPTURE(in_contact);
  CHECK(in_contact > m * g * 1.5);  // the wall's spring holds the whole fall's energy (and a bit) at the bottom
  // Velocity Verlet's energy swings by (w dt)^2 / 4 of a harmonic contact's energy (its shadow energy differs from
  // E by that): with 100 steps per contact period 1e-3; twice that for the kink of the force at touch-down. The
  // wall's energy left out of total() would be an error of in_contact, 500 times the bound.
  const double wdt = std::sqrt(k_n / m) * dt;
  CHECK(!(worst > 0.5 * wdt * wdt * in_contact));
}

TEST_CASE("dem::plane_wall: checkpoints, the spatial sort and threads leave the trajectory bitwise the same") {
  // 64 spheres on a floor, 2 D apart (they never touch each other), sliding, spinning and Brownian: the floor's
  // per-sphere histories are all different.
  dem::particles<double> ps;
  std::int64_t id = 50;
  for (int a = 0; a < 8; ++a)
    for (int b = 0; b < 8; ++b) {
      const double v = 0.005 * double((a * 8 + b) % 7) - 0.015, w = 0.01 * double((a + 3 * b) % 5) - 0.02;
      ps.add(id++, {2.0 * a - 7, 2.0 * b - 7, 0.48}, 0.5, 1.0 + 0.01 * a, dem::motion::free, 0, {v, -w, 0},
             {w, v, 0.3 * w});
    }
  // shuffled, so that the first sort permutes
  std::vector<std::size_t> perm(ps.size());
  for (std::size_t k = 0; k < perm.size(); ++k) perm[k] = (k * 37) % perm.size();
  ps.permute(perm);
  using wall_t = dem::plane_wall<seed_l>;
  using terms_t = dem::terms<wall_t, dem::langevin<double>>;
  auto make = [&](const dem::particles<double>& p, int sort_every, int threads) {
    dem::settings<double> st = gelmech_test::run_settings(0.02, 0.1, {0, 0, -0.01});
    st.skin = 0.02;
    st.sort_every = sort_every;
    st.threads = threads;
    st.parallel_threshold = 1;
    return std::make_unique<dem::system<seed_l, terms_t>>(
        p, open_box(40.0), seed_params, st,
        terms_t(floor_at<seed_l>(0.0, seed_params), dem::langevin<double>({1e-4, 20.0, true, 3})));
  };
  auto positions = [](const auto& s) {
    std::map<std::int64_t, std::array<double, 6>> x;
    const auto& p = s.state();
    for (std::size_t i = 0; i < p.size(); ++i)
      x[p.id[i]] = {p.x[3 * i], p.x[3 * i + 1], p.x[3 * i + 2], p.omega[3 * i], p.omega[3 * i + 1], p.omega[3 * i + 2]};
    return x;
  };
  auto plain = make(ps, 0, 1);
  plain->run(800);
  const auto ref = positions(*plain);
  const auto fw_ref = plain->term<wall_t>().wall_force();
  CHECK(plain->term<wall_t>().contacts() == 64);
  double hist = 0;
  for (const auto& r : plain->term<wall_t>().records()) hist = gelmech_test::nan_max(hist, std::abs(r.history[0]));
  CHECK(hist > 1e-4);  // the springs are loaded

  for (int threads : {1, 2}) {
    auto sorted = make(ps, 1, threads);
    sorted->run(800);
    CHECK(sorted->rebuilds() > 2);
    CHECK(positions(*sorted) == ref);
    const auto fw = sorted->term<wall_t>().wall_force();  // summed in another order: round-off
    for (int d = 0; d < 3; ++d) CHECK(!(std::abs(fw[d] - fw_ref[d]) > 1e-13));
  }
  // interrupted at step 300: new systems from the saved particles, the wall's records and the step (a restored run
  // re-derives its forces by a setup evaluation, as the engines do, so it is compared with another restored one)
  auto first = make(ps, 0, 1);
  first->run(300);
  const auto wall_records = first->term<wall_t>().records();
  const auto contact_records = first->contact_records();
  CHECK(wall_records.size() == 64);
  auto resumed = [&](bool with_wall_records, int threads) {
    auto s = make(first->state(), 1, threads);
    if (with_wall_records) s->term<wall_t>().restore(wall_records);
    s->restore(first->step_count(), contact_records);
    if (with_wall_records) {
      const auto back = s->term<wall_t>().records();
      CHECK(back.size() == wall_records.size());
      for (const auto& r : wall_records) CHECK(s->term<wall_t>().history_of(r.id) == r.history);
    }
    s->run(500);
    return positions(*s);
  };
  const auto resumed1 = resumed(true, 1);
  CHECK(resumed(true, 2) == resumed1);
  // the system's checkpoint() collects the same: the step, the contacts and each term's records (the wall's; the
  // thermostat has none)
  {
    const auto c = first->checkpoint();
    CHECK(c.step == first->step_count());
    CHECK(c.contacts.size() == contact_records.size());
    CHECK(std::get<1>(c.terms).size() == wall_records.size());
    auto s = make(first->state(), 1, 2);
    s->restore(c);
    s->run(500);
    CHECK(positions(*s) == resumed1);
  }
  // the exact state continues the uninterrupted run itself, the wall's records included
  {
    auto s = make(first->state(), 0, 2);
    s->restore_exactly(first->exact_checkpoint());
    s->run(500);
    CHECK(positions(*s) == ref);
    CHECK(s->term<wall_t>().wall_force() == fw_ref);
  }
  CHECK(!(resumed(false, 1) == resumed1));  // without the wall's records the run differs: the test sees a lost history
  // and the resumed run is the uninterrupted one but for the setup evaluation's forces (one step's history
  // increment): close, not equal
  double diff = 0;
  for (const auto& [pid, x] : ref)
    for (int d = 0; d < 3; ++d) diff = gelmech_test::nan_max(diff, std::abs(x[d] - resumed1.at(pid)[d]));
  CHECK(diff < 1e-3);
}

namespace {
// The forces of the wall at setup (no history yet) on spheres at rest at the given heights above a floor at z = 0,
// each far from the others; returns (f_z, torque_y) per sphere.
template <class Law>
std::vector<std::array<double, 4>> setup_wall_forces(const typename Law::params& lp, const std::vector<double>& z,
                                                     double R, double m, std::array<double, 3> shear) {
  dem::particles<double> ps;
  for (std::size_t k = 0; k < z.size(); ++k)
    ps.add(static_cast<std::int64_t>(k + 1), {3.0 * double(k) - 6, 0.5, z[k]}, R, m, dem::motion::free, 0, {0, 0, 0},
           {0, 0, 0});
  typename dem::plane_wall<Law>::params p;
  p.axis = 2;
  p.position = 0;
  p.shear = shear;
  using wall_t = dem::plane_wall<Law>;
  dem::system<Law, wall_t> s(ps, open_box(20.0), lp, gelmech_test::run_settings(0.01, 0.1, {0, 0, 0}),
                             wall_t(p, Law::mix(lp)));
  std::vector<std::array<double, 4>> out;
  const auto& q = s.state();
  for (std::size_t k = 0; k < z.size(); ++k) {
    const std::size_t i = s.index_of(static_cast<std::int64_t>(k + 1));
    out.push_back({q.f[3 * i], q.f[3 * i + 2], q.torque[3 * i + 1], q.torque[3 * i]});
  }
  return out;
}
}  // namespace

TEST_CASE("dem::plane_wall: gelmech's wall is a solid half-space, the engines' planes are two-sided sheets") {
  // Spheres at z = 0.3, -0.3 and -0.7 against a floor at 0 (R = 0.5). gelmech (seed convention): everything below
  // the plane is wall, overlaps 0.2, 0.8 and 1.2, pushed up. LIGGGHTS' primitive and LAMMPS' zplane walls are
  // sheets: the sphere below is pushed down (overlap 0.5 - 0.3) and the one 0.7 below does not touch.
  const double R = 0.5, m = 1.1;
  const std::vector<double> z{0.3, -0.3, -0.7};
  const auto seed = setup_wall_forces<seed_l>(seed_params, z, R, m, {0, 0, 0});
  const double seed_fz[3] = {k_n * 0.2 - F0, k_n * 0.8 - F0, k_n * 1.2 - F0};
  contact::liggghts_law<double>::params lig{};
  lig.normal.k_n = k_n;
  lig.damping = {gamma_n, gamma_t};
  lig.tangential = {k_t, mu};
  lig.rolling.mu_r = mu_r;
  const auto lg = setup_wall_forces<contact::liggghts_law<double>>(lig, z, R, m, {0, 0, 0});
  contact::lammps_law<double>::params lmp{};
  lmp.normal.k_n = k_n;
  lmp.damping = {gamma_n, gamma_t};
  lmp.tangential = {k_t, mu};
  lmp.rolling = {0.8, 0.05, mu_r};
  const auto lm = setup_wall_forces<contact::lammps_law<double>>(lmp, z, R, m, {0, 0, 0});
  // 0.5 - 0.3 and 0.3 - 0.5 carry the rounding of z: 1e-15 of k_n R
  const double engine_fz[3] = {k_n * 0.2, -k_n * 0.2, 0.0};
  for (int k = 0; k < 3; ++k) {
    CAPTURE(k);
    CHECK(!(std::abs(seed[k][1] - seed_fz[k]) > 1e-14));
    CHECK(!(std::abs(lg[k][1] - engine_fz[k]) > 1e-14));
    CHECK(!(std::abs(lm[k][1] - engine_fz[k]) > 1e-14));
  }
}

TEST_CASE("dem::plane_wall: a sheared floor drags a resting sphere with gamma_t m u, the torque's lever per convention") {
  // A sphere at rest overlapping a floor whose surface moves at u along x: the slip velocity is -u, so the first
  // (setup) tangential force is the damping gamma_t m u along +x (the spring is still 0; below the Coulomb cap),
  // and the torque about y is -lever gamma_t m u: lever R - delta/2 in the seed's and LIGGGHTS' walls, R in LAMMPS'
  // (docs/engines.md 7.6). k_n delta = 0.065 >> gamma_t m u / mu, so no cap is reached.
  const double R = 0.5, m = 1.1, delta = 0.05, u = 0.03;
  const double ft = gamma_t * m * u;
  const auto seed = setup_wall_forces<seed_l>(seed_params, {R - delta}, R, m, {u, 0, 0});
  contact::liggghts_law<double>::params lig{};
  lig.normal.k_n = k_n;
  lig.damping = {gamma_n, gamma_t};
  lig.tangential = {k_t, mu};
  lig.rolling.mu_r = mu_r;
  const auto lg = setup_wall_forces<contact::liggghts_law<double>>(lig, {R - delta}, R, m, {u, 0, 0});
  contact::lammps_law<double>::params lmp{};
  lmp.normal.k_n = k_n;
  lmp.damping = {gamma_n, gamma_t};
  lmp.tangential = {k_t, mu};
  lmp.rolling = {0.8, 0.05, mu_r};
  const auto lm = setup_wall_forces<contact::lammps_law<double>>(lmp, {R - delta}, R, m, {u, 0, 0});
  const double tol = 1e-14 * ft;
  for (const auto& r : {seed[0], lg[0], lm[0]}) CHECK(!(std::abs(r[0] - ft) > tol));
  CHECK(!(std::abs(seed[0][2] + (R - delta / 2) * ft) > tol));
  CHECK(!(std::abs(lg[0][2] + (R - delta / 2) * ft) > tol));
  CHECK(!(std::abs(lm[0][2] + R * ft) > tol));
  for (const auto& r : {seed[0], lg[0], lm[0]}) CHECK(r[3] == 0.0);  // no torque about x

  typename dem::plane_wall<seed_l>::params bad;
  bad.axis = 2;
  bad.shear = {0.01, 0, 0.02};
  CHECK_THROWS_WITH_AS(dem::plane_wall<seed_l>(bad, seed_l::mix(seed_params)),
                       doctest::Contains("shear"), gelmech::invalid_argument);
}
