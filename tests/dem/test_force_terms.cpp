// dem: force terms (dem/force_terms.hpp): a constant field against the exact velocity-Verlet solution, a harmonic
// trap against Verlet's discrete frequency and its conserved shadow energy, terms in the setup evaluation and
// before the post-force hook, and per-particle term data that follows the spatial sort at any thread count.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include "dem/scenes.hpp"

using namespace gelmech;
using gelmech_test::open_box;

namespace {
using seed_l = contact::seed_law<double>;
const seed_l::params seed_params{{1.0}, {0.005}, {0.5, 0.0}, {1.0, 0.5}, {0.5}};

// A uniform force and torque on every free particle (a user field).
struct constant_field {
  static constexpr bool present = true;
  std::array<double, 3> force{}, torque{};
  template <bool Update>
  void add(const dem::term_view<double>&, std::size_t, double* f, double* t) const noexcept {
    for (int d = 0; d < 3; ++d) {
      f[d] += force[d];
      t[d] += torque[d];
    }
  }
};

// Each free particle tied to its own anchor by a spring of stiffness K: F = -K (x - a), U = K |x - a|^2 / 2.
// The anchors are per-particle rows in the system's order (bind() builds them from the ids, permute() follows
// the sort), which is what a term with per-particle data has to get right.
struct trap {
  static constexpr bool present = true;
  double K = 1;
  std::map<std::int64_t, std::array<double, 3>> anchor_of;  // by id
  std::vector<double> anchor;                               // rows in the system's order
  void bind(const dem::particles<double>& p) {
    anchor.assign(3 * p.size(), 0.0);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto it = anchor_of.find(p.id[i]);
      if (it != anchor_of.end())
        for (int d = 0; d < 3; ++d) anchor[3 * i + d] = it->second[d];
    }
  }
  void permute(const std::vector<std::size_t>& perm) { dem::permute_rows(anchor, perm, 3); }
  template <bool Update>
  void add(const dem::term_view<double>& q, std::size_t i, double* f, double*) const noexcept {
    for (int d = 0; d < 3; ++d) f[d] -= K * (q.x[3 * i + d] - anchor[3 * i + d]);
  }
  double energy(const dem::particles<double>& p, const dem::box<double>&) const {
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.mode[i] == dem::motion::free)
        for (int d = 0; d < 3; ++d) e += 0.5 * K * (p.x[3 * i + d] - anchor[3 * i + d]) * (p.x[3 * i + d] - anchor[3 * i + d]);
    return e;
  }
};

}  // namespace

TEST_CASE("dem force terms: a constant field moves a free sphere as velocity Verlet solves it exactly") {
  // m != 1, R != 0.5, every component distinct; a frozen sphere far away must not move or feel the field.
  dem::particles<double> ps;
  const double m = 2.5, R = 0.7, I = 0.4 * m * R * R;
  const std::array<double, 3> x0{0.3, -1.1, 0.7}, v0{0.02, -0.03, 0.05}, w0{0.1, -0.2, 0.3};
  ps.add(1, x0, R, m, dem::motion::free, 0, v0, w0);
  ps.add(2, {10.0, 10.0, 10.0}, 0.5, 1.0, dem::motion::frozen, 1);
  const constant_field field{{0.011, -0.023, 0.037}, {0.0041, 0.0053, -0.0067}};
  const double dt = 0.01;
  const int n = 1000;
  using sys_t = dem::system<seed_l, constant_field>;
  sys_t s(ps, open_box(40.0), seed_params, gelmech_test::run_settings(dt), field);
  s.run(n);
  const auto& p = s.state();
  const std::size_t i = s.index_of(1), j = s.index_of(2);
  const double t = n * dt;
  for (int d = 0; d < 3; ++d) {
    // Verlet is exact for a constant force: x = x0 + v0 t + F t^2 / 2m, omega = omega0 + T t / I
    const double x = x0[d] + v0[d] * t + 0.5 * field.force[d] / m * t * t;
    const double w = w0[d] + field.torque[d] / I * t;
    CHECK(!(std::abs(p.x[3 * i + d] - x) > 1e-12 * std::abs(x) + 1e-13));  // round-off of 1000 additions
    CHECK(!(std::abs(p.omega[3 * i + d] - w) > 1e-12 * std::abs(w) + 1e-13));
    CHECK(p.x[3 * j + d] == 10.0);
    CHECK(p.f[3 * j + d] == 0.0);
  }
  // settings::gravity is the system's first term: g = F/m there and a listed gravity term give the same bits.
  dem::settings<double> sg = gelmech_test::run_settings(dt);
  for (int d = 0; d < 3; ++d) sg.gravity[d] = field.force[d] / m;
  dem::system<seed_l> by_settings(ps, open_box(40.0), seed_params, sg);
  dem::system<seed_l, dem::gravity<double>> by_term(ps, open_box(40.0), seed_params, gelmech_test::run_settings(dt),
                                                     dem::gravity<double>(sg.gravity));
  by_settings.run(n);
  by_term.run(n);
  for (int d = 0; d < 3; ++d) {
    CHECK(by_settings.state().x[3 * i + d] == by_term.state().x[3 * i + d]);
    // and the field's trajectory to round-off (m g and F differ in their last bits)
    CHECK(!(std::abs(by_settings.state().x[3 * i + d] - p.x[3 * i + d]) > 1e-12));
  }
  // the gravitational energy -m g . x of the settings' term and of the listed one
  const double eg = -m * (sg.gravity[0] * p.x[0 + 3 * i] + sg.gravity[1] * p.x[1 + 3 * i] + sg.gravity[2] * p.x[2 + 3 * i]);
  CHECK(by_settings.energies().gravity == doctest::Approx(eg).epsilon(1e-11));
  CHECK(by_term.energies().terms == doctest::Approx(eg).epsilon(1e-11));
  CHECK(by_term.energies().gravity == 0.0);
}

TEST_CASE("dem force terms: a harmonic trap runs at Verlet's discrete frequency and conserves its shadow energy") {
  // Velocity Verlet on x'' = -w^2 x from rest at A gives x_n = A cos(n theta) with cos(theta) = 1 - (w dt)^2 / 2,
  // and conserves E' = m v^2 / 2 + (1 - (w dt)^2 / 4) K x^2 / 2 exactly: a reference independent of the code.
  dem::particles<double> ps;
  const double m = 1.7, K = 0.9, A = 0.25;
  ps.add(7, {1.0 + A, -2.0, 3.0}, 0.45, m, dem::motion::free, 0, {0, 0, 0}, {0, 0, 0});
  trap tr;
  tr.K = K;
  tr.anchor_of[7] = {1.0, -2.0, 3.0};
  const double w = std::sqrt(K / m), dt = 0.05 / w;  // 125 steps per period
  dem::system<seed_l, trap> s(ps, open_box(40.0), seed_params, gelmech_test::run_settings(dt), tr);
  const double theta = std::acos(1 - 0.5 * (w * dt) * (w * dt));
  const double shadow = 1 - 0.25 * (w * dt) * (w * dt);
  const auto e0 = s.energies();
  CHECK(e0.terms == doctest::Approx(0.5 * K * A * A).epsilon(1e-14));
  const double E0 = e0.kinetic + shadow * e0.terms;
  double worst_x = 0, worst_e = 0;
  for (int k = 1; k <= 1000; ++k) {
    s.step();
    const double x = s.state().x[0] - 1.0;
    worst_x = gelmech_test::nan_max(worst_x, std::abs(x - A * std::cos(k * theta)));
    const auto e = s.energies();
    worst_e = gelmech_test::nan_max(worst_e, std::abs(e.kinetic + shadow * e.terms - E0) / E0);
    if (!(e.total() == e.kinetic + e.rotational + e.terms)) FAIL("total() leaves out the terms' energy");
  }
  CHECK(!(worst_x > 1e-12));  // round-off over 8 periods of an amplitude 0.25 at positions ~1
  CHECK(!(worst_e > 1e-11));
  // the plain energy is not conserved: it swings by (w dt)^2 / 4 of E, which the shadow energy removes
  s.run(30);
  const auto e = s.energies();
  CHECK(std::abs(e.kinetic + e.terms - E0) / E0 > 1e-5);
}

TEST_CASE("dem force terms: in the setup evaluation without noise, and before the post-force hook") {
  dem::particles<double> ps;
  ps.add(3, {0.4, 0.5, 0.6}, 0.5, 1.3, dem::motion::free, 0, {0.01, 0.02, 0.03}, {0, 0, 0});
  trap tr;
  tr.K = 0.7;
  tr.anchor_of[3] = {0.1, 0.2, 0.3};
  using terms_t = dem::terms<dem::langevin<double>, trap>;
  dem::settings<double> st = gelmech_test::run_settings(0.01);
  st.gravity = {0.0, 0.0, -0.2};
  dem::system<seed_l, terms_t> s(ps, open_box(40.0), seed_params, st,
                                 terms_t(dem::langevin<double>({1e-3, 2.0, true, 11}), tr));
  // setup (construction): gravity and the trap, no thermostat (no noise or drag before the first step)
  const auto& f = s.state().f;
  CHECK(f[0] == -0.7 * (0.4 - 0.1));
  CHECK(f[1] == -0.7 * (0.5 - 0.2));
  CHECK(f[2] == 1.3 * -0.2 - 0.7 * (0.6 - 0.3));
  // thermostat() finds the thermostat in a list; term<T>() any term
  CHECK(s.thermostat().parameters().damp == 2.0);
  CHECK(s.term<trap>().K == 0.7);
  // the hook sees the forces of every term: here f minus gravity and the trap is the thermostat's force alone,
  // whose drag part is known: f_th + (m/tau) v has the noise's size (amp sqrt(m) ~ 0.65 per component)
  double seen_noise = 0;
  s.step([&](auto& sys) {
    const auto& p = sys.state();
    for (int d = 0; d < 3; ++d) {
      const double expected = (d == 2 ? 1.3 * -0.2 : 0.0) - 0.7 * (p.x[d] - tr.anchor_of[3][d]);
      seen_noise = gelmech_test::nan_max(seen_noise, std::abs(p.f[d] - expected));
    }
  });
  CHECK(seen_noise > 1e-4);  // the thermostat's force is already in (a hook before it would see 0)
  // a later setup evaluation (as restore() does) again has no thermostat force, though the thermostat is primed
  s.run(5);
  s.setup();
  const auto& p = s.state();
  for (int d = 0; d < 3; ++d)
    CHECK(p.f[d] == (d == 2 ? 1.3 * -0.2 : 0.0) - 0.7 * (p.x[d] - tr.anchor_of[3][d]));
}

TEST_CASE("dem force terms: per-particle term data follows the spatial sort, at any thread count") {
  // 216 spheres on a lattice of spacing 2, each trapped at its own anchor (offset up to 0.2 from its site) and
  // thermostatted: no two ever touch, so the trajectory per id does not depend on the order of the arrays, and
  // a term whose rows did not follow a sort would pull particles to other particles' anchors.
  dem::particles<double> ps;
  trap tr;
  tr.K = 0.35;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::int64_t id = 100;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      for (int c = 0; c < 6; ++c) {
        const std::array<double, 3> site{2.0 * a - 5, 2.0 * b - 5, 2.0 * c - 5};
        ps.add(id, site, 0.5, 1.0 + 0.1 * u(rng), dem::motion::free, 0, {0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng)},
               {0, 0, 0});
        tr.anchor_of[id] = {site[0] + 0.2 * u(rng), site[1] + 0.2 * u(rng), site[2] + 0.2 * u(rng)};
        ++id;
      }
  // shuffle the input order so that the first sort really permutes
  std::vector<std::size_t> perm(ps.size());
  for (std::size_t k = 0; k < perm.size(); ++k) perm[k] = k;
  std::shuffle(perm.begin(), perm.end(), rng);
  ps.permute(perm);
  using terms_t = dem::terms<dem::langevin<double>, trap>;
  auto run = [&](int sort_every, int threads) {
    dem::settings<double> st = gelmech_test::run_settings(0.02, 0.05);  // a thin skin: a rebuild every few steps
    st.sort_every = sort_every;
    st.threads = threads;
    st.parallel_threshold = 1;
    dem::system<seed_l, terms_t> s(ps, open_box(40.0), seed_params, st,
                                   terms_t(dem::langevin<double>({2e-4, 3.0, true, 17}), tr));
    s.run(600);
    CHECK(s.rebuilds() > 20);
    std::map<std::int64_t, std::array<double, 3>> x;
    for (std::size_t i = 0; i < s.state().size(); ++i)
      x[s.state().id[i]] = {s.state().x[3 * i], s.state().x[3 * i + 1], s.state().x[3 * i + 2]};
    return x;
  };
  const auto plain = run(0, 1);
  const auto sorted = run(1, 1);
  const auto sorted2 = run(1, 2);
  double moved = 0;
  for (const auto& [pid, x] : plain) {
    for (int d = 0; d < 3; ++d) {
      CHECK(sorted.at(pid)[d] == x[d]);
      CHECK(sorted2.at(pid)[d] == x[d]);
      moved = gelmech_test::nan_max(moved, std::abs(x[d] - tr.anchor_of.at(pid)[d]));
    }
  }
  CHECK(moved > 0.01);  // the particles did move about their anchors
  CHECK(moved < 0.5);   // ... and stayed near them (no contact could have happened)
}
