// dem: the kernel's machinery: neighbour list against brute force, contacts through the periodic boundary,
// history carried across rebuilds, walls, the time-step guard, the thermostat's equipartition, and bitwise
// identical trajectories on 1 and 2 threads.
#include <doctest/doctest.h>

#include <algorithm>
#include <memory>
#include <cmath>
#include <set>
#include <string>
#include <utility>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "dem/scenes.hpp"

using namespace gelmech;
using gelmech_test::periodic_box;
using gelmech_test::random_gas;

namespace {
using seed_l = contact::seed_law<double>;
const seed_l::params seed_params{{1.0}, {0.005}, {0.5, 0.0}, {1.0, 0.5}, {0.5}};

}  // namespace

TEST_CASE("dem::neighbor_list: same pairs as brute force N^2 with periodic x-y") {
  const double L = 7.0, H = 9.0;
  auto ps = random_gas<double>(150, L, H, 11);
  // squeeze some pairs into contact and across the boundary
  ps.x[0] = 0.05;
  ps.x[3] = L - 0.3;
  ps.x[1] = ps.x[4];
  ps.x[2] = ps.x[5];
  const double skin = 0.35;
  dem::system<seed_l> sys(ps, periodic_box(L, H), seed_params, gelmech_test::run_settings(0.02, skin));
  const auto& p = sys.state();
  const auto& nl = sys.neighbors();
  std::set<std::pair<std::int64_t, std::int64_t>> listed;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (auto e = nl.offsets[i]; e < nl.offsets[i + 1]; ++e) {
      const auto key = std::make_pair(p.id[i], p.id[nl.partner[e]]);
      CHECK(key.first < key.second);  // oriented by id
      CHECK(listed.insert(key).second);  // each pair once
    }
  std::set<std::pair<std::int64_t, std::int64_t>> brute;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < p.size(); ++j) {
      if (p.id[i] >= p.id[j]) continue;
      if (p.mode[i] != dem::motion::free && p.mode[j] != dem::motion::free) continue;
      double r2 = 0;
      for (int d = 0; d < 3; ++d) {
        double dx = p.x[3 * i + d] - p.x[3 * j + d];
        if (d < 2) dx -= L * std::round(dx / L);
        r2 += dx * dx;
      }
      const double rc = p.radius[i] + p.radius[j] + skin;
      if (r2 < rc * rc) brute.insert({p.id[i], p.id[j]});
    }
  CHECK(listed == brute);
  CHECK(brute.count({1, 2}) == 1);  // the pair across the boundary
  // transpose: every entry appears once, under its partner
  std::size_t n_t = 0;
  for (std::size_t j = 0; j < p.size(); ++j)
    for (auto k = nl.t_offsets[j]; k < nl.t_offsets[j + 1]; ++k) {
      CHECK(nl.partner[nl.t_entry[k]] == j);
      CHECK(nl.t_pos[nl.t_entry[k]] == k);  // the inverse map the force gather writes through
      ++n_t;
    }
  CHECK(n_t == nl.entries());
}

TEST_CASE("dem::system: a contact through the periodic boundary equals the same contact inside the box") {
  auto make = [](double x1, double x2) {
    dem::particles<double> ps;
    ps.add(1, {x1, 2.0, 2.0}, 0.5, 1.0, dem::motion::free, 0, {-0.05, 0.02, 0}, {0, 0, 0.1});
    ps.add(2, {x2, 2.3, 2.0}, 0.5, 1.0, dem::motion::free, 0, {0.05, 0, 0.01});
    return ps;
  };
  const double L = 6.0;
  dem::box<double> b{{0, 0, 0}, {L, L, 4}, {true, true, false}};
  dem::system<seed_l> across(make(0.2, L - 0.75), b, seed_params, gelmech_test::run_settings());
  dem::system<seed_l> inside(make(3.2, 3.0 - 0.75), b, seed_params, gelmech_test::run_settings());
  for (int k = 0; k < 40; ++k) {  // still in contact (a collision lasts ~110 steps)
    across.step();
    inside.step();
  }
  const auto& a = across.state();
  const auto& c = inside.state();
  CHECK(across.contact_numbers() == std::vector<int>{1, 1});
  for (std::int64_t id : {1, 2}) {
    const auto ia = across.index_of(id), ic = inside.index_of(id);
    for (int k = 0; k < 3; ++k) {
      CHECK(a.f[3 * ia + k] == doctest::Approx(c.f[3 * ic + k]).epsilon(1e-9).scale(1e-6));
      CHECK(a.torque[3 * ia + k] == doctest::Approx(c.torque[3 * ic + k]).epsilon(1e-9).scale(1e-6));
      CHECK(a.v[3 * ia + k] == doctest::Approx(c.v[3 * ic + k]).epsilon(1e-9));
    }
    // positions differ by the 3.0 shift along x (modulo L)
    const double d = c.unwrapped(ic, 0, b) - a.unwrapped(ia, 0, b) - 3.0;
    CHECK(std::abs(d - L * std::round(d / L)) < 1e-12);
  }
  CHECK(std::abs(a.f[3 * across.index_of(1)]) > 1e-4);  // they did touch
}

TEST_CASE("dem::system: contact history survives neighbour rebuilds and spatial sorting") {
  // Same scene, skin 0.05 (many rebuilds, sorted every rebuild) vs skin 1.2 (few rebuilds, never sorted):
  // the contacts and their histories are the same, only the summation order of forces differs.
  const double L = 8.0, H = 8.0;
  auto ps = random_gas<double>(120, L, H, 5, 0.6);
  auto small = gelmech_test::run_settings(0.02, 0.05);
  small.sort_every = 1;
  auto large = gelmech_test::run_settings(0.02, 1.2);
  dem::system<seed_l> a(ps, periodic_box(L, H), seed_params, small);
  dem::system<seed_l> b(ps, periodic_box(L, H), seed_params, large);
  a.run(1000);
  b.run(1000);
  CHECK(a.rebuilds() > 5 * b.rebuilds());
  double maxdx = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto ia = a.index_of(ps.id[i]), ib = b.index_of(ps.id[i]);
    for (int k = 0; k < 3; ++k)
      maxdx = gelmech_test::nan_max(maxdx, std::abs(a.state().unwrapped(ia, k, a.domain()) - b.state().unwrapped(ib, k, b.domain())));
  }
  CHECK(maxdx < 1e-9);  // rounding-level differences amplified by ~1000 steps of collisions
  int contacts = 0;
  for (int z : a.contact_numbers()) contacts += z;
  CHECK(contacts > 20);
}

TEST_CASE("dem::system: frozen and prescribed wall particles, wall forces balance the network's") {
  const double L = 6.0, H = 6.0;
  auto ps = random_gas<double>(60, L, H, 3, 0.3);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.group[i] == 2) {
      ps.mode[i] = dem::motion::prescribed;
      ps.v[3 * i + 2] = -0.01;  // the top wall closes at V0 = 0.01
    }
  dem::system<seed_l> sys(ps, periodic_box(L, H + 1), seed_params, gelmech_test::run_settings());
  const auto z0_top = sys.state().x[3 * sys.index_of(ps.id.back())];
  sys.run(500);
  const auto& p = sys.state();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.group[i] == 1) CHECK(p.x[3 * i + 2] == 0.0);
    if (p.group[i] == 2) CHECK(p.x[3 * i + 2] == doctest::Approx(H - 500 * 0.02 * 0.01).epsilon(1e-13));
  }
  (void)z0_top;
  // no gravity, no thermostat: the forces on all particles sum to zero (Newton's third law)
  const auto fn = sys.group_force(0), fb = sys.group_force(1), ft = sys.group_force(2);
  for (int k = 0; k < 3; ++k) CHECK(std::abs(fn[k] + fb[k] + ft[k]) < 1e-14);
}

TEST_CASE("dem::system: an unsafe time step fails with a clear error") {
  const auto ps = random_gas<double>(10, 6.0, 6.0, 1);
  try {
    dem::system<seed_l> sys(ps, periodic_box(6.0, 6.0), seed_params, gelmech_test::run_settings(0.5));
    FAIL("no exception");
  } catch (const gelmech::invalid_argument& e) {
    const std::string m = e.what();
    CHECK(m.find("gelmech::dem::system: dt = 0.5 exceeds the safe limit") == 0);
    CHECK(m.find("tangential mode") != std::string::npos);
  }
  CHECK_THROWS_WITH_AS(dem::system<seed_l>(ps, periodic_box(6.0, 6.0), seed_params, gelmech_test::run_settings(-0.1)),
                       "gelmech::dem::system: dt = -0.1 must be finite and > 0", gelmech::invalid_argument);
  auto dup = ps;
  dup.id[3] = dup.id[4];
  CHECK_THROWS_AS(dem::system<seed_l>(dup, periodic_box(6.0, 6.0), seed_params, gelmech_test::run_settings()),
                  gelmech::invalid_argument);
  CHECK_THROWS_AS(dem::system<seed_l>(ps, periodic_box(1.5, 6.0), seed_params, gelmech_test::run_settings()),
                  gelmech::invalid_argument);  // box shorter than two cutoffs
  // A finite position 2^31 periods or more outside a periodic box: an error naming the particle, not an
  // overflowing image count (found by fuzzing the checkpoint reader).
  auto far = ps;
  far.x[3 * 2] = 4.46109e213;
  const std::string far_message = "particle id " + std::to_string(far.id[2]) +
                                  " at 4.46109e+213 along axis 0 is more than 2^31 periods outside the box";
  CHECK_THROWS_WITH_AS(dem::system<seed_l>(far, periodic_box(6.0, 6.0), seed_params, gelmech_test::run_settings()),
                       doctest::Contains(far_message.c_str()), gelmech::runtime_error);
  far.x[3 * 2] = 6.0 * 1e6;  // far, but an image count a run can hold: wrapped
  CHECK_NOTHROW(dem::system<seed_l>(far, periodic_box(6.0, 6.0), seed_params, gelmech_test::run_settings()));
}

TEST_CASE("dem::langevin: equipartition of translation and rotation, uniform and Gaussian noise") {
  for (auto noise : {dem::noise_kind::uniform, dem::noise_kind::gaussian}) {
    dem::particles<double> ps;
    for (int i = 0; i < 200; ++i) ps.add(i, {3.0 * (i % 10), 3.0 * ((i / 10) % 10), 3.0 * (i / 100)}, 0.5, 1.0);
    using L = contact::law<contact::normal::hooke<double>>;
    const double kT = 1e-4;
    dem::langevin<double> th({kT, 5.0, true, 99, noise});
    dem::box<double> b{{0, 0, -5}, {30, 30, 10}, {true, true, false}};
    dem::system<L, dem::langevin<double>> sys(ps, b, {{1.0}}, gelmech_test::run_settings(0.02, 0.2), th);
    sys.run(2000);  // 8 damping times
    double ek = 0, er = 0;
    const int samples = 200;
    for (int k = 0; k < samples; ++k) {
      sys.run(25);  // one damping time between samples: nearly independent
      const auto e = sys.energies();
      ek += e.kinetic;
      er += e.rotational;
    }
    ek /= samples * 200.0;
    er /= samples * 200.0;
    // 200 particles x 200 samples x 3 dof = 1.2e5 nearly independent squares: relative sd of the mean ~
    // sqrt(2/1.2e5) = 0.4 %; Verlet's O(dt/tau) bias is 0.2 %. 2 % covers both with margin.
    CHECK(ek == doctest::Approx(1.5 * kT).epsilon(0.02));
    CHECK(er == doctest::Approx(1.5 * kT).epsilon(0.02));
  }
}

TEST_CASE("dem::system: bitwise identical trajectories on 1 and 2 threads (Brownian gel)") {
#if defined(_OPENMP)
  const double L = 10.0, H = 10.0;
  auto ps = random_gas<double>(300, L, H, 8, 0.05);
  using S = dem::system<seed_l, dem::langevin<double>>;
  const dem::langevin<double> th({(0.6 * 0.01) * (0.6 * 0.01), 100.0, true, 4711});
  auto run = [&](int threads) {
    auto st = gelmech_test::run_settings(0.05, 0.2);
    st.sort_every = 3;
    st.threads = threads;
    st.parallel_threshold = 0;  // parallel loops even for this small scene
    S sys(ps, periodic_box(L, H), seed_params, st, th);
    sys.run(1500);
    return sys.state();
  };
  const auto one = run(1), two = run(2);
  CHECK(one.id == two.id);
  CHECK(one.x == two.x);
  CHECK(one.v == two.v);
  CHECK(one.omega == two.omega);
  CHECK(one.f == two.f);
  CHECK(one.torque == two.torque);
#else
  WARN_MESSAGE(false, "built without OpenMP: the thread-count test checks nothing");
#endif
}

TEST_CASE("dem::system: the pair loop's lane form gives bitwise the one-contact-per-call trajectory") {
  // A Brownian gas with attraction at a high noise: contacts form, slide, roll to their caps and open again, in
  // the bulk and through the periodic boundary, across rebuilds and spatial sorts.
  using S = dem::system<seed_l, dem::langevin<double>>;
  static_assert(S::uses_lanes || !GELMECH_HAS_LANES, "the seed law has a lane form");
  const double L = 10.0, H = 10.0;
  auto ps = random_gas<double>(300, L, H, 8, 0.05);
  const dem::langevin<double> th({(0.6 * 0.02) * (0.6 * 0.02), 50.0, true, 99});
  auto run = [&](bool lanes, int threads, bool dispatch = true) {
    auto st = gelmech_test::run_settings(0.05, 0.2);
    st.sort_every = 3;
    st.threads = threads;
    st.parallel_threshold = 0;
    st.contact_lanes = lanes;
    st.lane_dispatch = dispatch;
    auto sys = std::make_unique<S>(ps, periodic_box(L, H), seed_params, st, th);
    sys->run(2000);
    return sys;
  };
  const auto scalar = run(false, 1);
  CHECK(scalar->lanes_in_use() == 1);
  const auto& a = scalar->state();
  const auto ra = scalar->contact_records();
  CHECK(ra.size() > 100);  // a scene with contacts to compare
  auto check_same = [&](const S& other) {
    const auto& b = other.state();
    CHECK(a.x == b.x);
    CHECK(a.v == b.v);
    CHECK(a.omega == b.omega);
    CHECK(a.f == b.f);
    CHECK(a.torque == b.torque);
    const auto rb = other.contact_records();
    REQUIRE(ra.size() == rb.size());
    bool same_histories = true;
    for (std::size_t k = 0; k < ra.size(); ++k)
      same_histories = same_histories && ra[k].id_i == rb[k].id_i && ra[k].id_j == rb[k].id_j &&
                       ra[k].history == rb[k].history;
    CHECK(same_histories);
  };
  SUBCASE("the build target's lanes") {
    const auto lanes = run(true, 1, false);
    CHECK(lanes->lanes_in_use() == S::lane_width);
    check_same(*lanes);
  }
  SUBCASE("the lanes chosen at run time (AVX2 on a CPU that has it, in a baseline x86-64 build)") {
    const auto lanes = run(true, 1, true);
    MESSAGE("lanes in use: " << lanes->lanes_in_use());
#if GELMECH_LANE_DISPATCH
    // a baseline x86-64 build: the AVX2 loop exactly when the CPU has AVX2
    CHECK(lanes->lanes_in_use() == (__builtin_cpu_supports("avx2") ? S::dispatch_lane_width : S::lane_width));
#else
    CHECK(lanes->lanes_in_use() == S::lane_width);
#endif
    check_same(*lanes);
  }
#if defined(_OPENMP)
  SUBCASE("two threads") {
    const auto lanes2 = run(true, 2);
    CHECK(lanes2->state().x == a.x);
    CHECK(lanes2->state().omega == a.omega);
  }
#endif
}

TEST_CASE("dem::system: LIGGGHTS' stale history survives separation and a checkpoint (contact_distance_factor 1)") {
  // A sphere bounces on a frozen one (gravity, lateral velocity, spin, every coefficient distinct). With LIGGGHTS'
  // default factor 1.0 the separated pair keeps its tangential and rolling history (docs/engines.md 4.31; the
  // engine comparison is tests/engines rattle_cdf1 and cluster_cdf1): while apart it is still a contact record, and a
  // run restored without that record differs from one restored with it. With the factor 1.05 (a "close" band the
  // separating pair passes through) the history is zeroed and no record remains.
  using lig_l = contact::liggghts_law<double>;
  lig_l::params lp{};
  lp.normal.k_n = 1.3;
  lp.damping = {0.37, 0.23};
  lp.tangential = {0.55, 0.31};
  lp.rolling.mu_r = 0.17;
  dem::particles<double> ps;
  ps.add(1, {0.05, 0.02, 0.999}, 0.6, 1.5, dem::motion::free, 0, {0.02, 0.01, -0.06}, {0.1, -0.2, 0.15});
  ps.add(2, {0, 0, 0}, 0.4, 0.6, dem::motion::frozen, 0, {0, 0, 0}, {0, 0, 0});
  auto make = [&](const dem::particles<double>& p, double factor, int threads) {
    dem::settings<double> st = gelmech_test::run_settings(0.02, 0.5, {0, 0, -0.05});
    st.contact_distance_factor = factor;
    st.threads = threads;
    return std::make_unique<dem::system<lig_l>>(p, gelmech_test::open_box(20.0), lp, st);
  };
  auto touching = [](const auto& s) {
    const auto& q = s.state();
    const std::size_t a = s.index_of(1), b = s.index_of(2);
    double r2 = 0;
    for (int d = 0; d < 3; ++d) r2 += (q.x[3 * a + d] - q.x[3 * b + d]) * (q.x[3 * a + d] - q.x[3 * b + d]);
    return r2 < 1.0;
  };
  auto stale = make(ps, 1.0, 1), banded = make(ps, 1.05, 1);
  bool touched = false;
  std::uint64_t apart_at = 0;
  for (int k = 0; k < 400 && apart_at == 0; ++k) {
    stale->step();
    banded->step();
    touched = touched || touching(*stale);
    if (touched && !touching(*stale) && !touching(*banded)) apart_at = stale->step_count();
  }
  REQUIRE(apart_at > 0);  // it bounced off
  for (int k = 0; k < 5; ++k) {  // a few steps into the flight
    stale->step();
    banded->step();
  }
  REQUIRE(!touching(*stale));
  REQUIRE(stale->rebuilds() == 1);  // no rebuild since the contact (skin 0.5): the stale history is in the list
  const auto records = stale->contact_records();
  REQUIRE(records.size() == 1);
  double h = 0;
  for (double v : records[0].history) h = gelmech_test::nan_max(h, std::abs(v));
  CHECK(h > 1e-4);                               // the springs were loaded when the contact opened
  CHECK(banded->contact_records().empty());      // zeroed in the band
  auto resumed = [&](const std::vector<decltype(stale)::element_type::contact_record>& r, int threads) {
    auto s = make(stale->state(), 1.0, threads);
    s->restore(stale->step_count(), r);
    s->run(300);
    std::vector<double> x(s->state().x.begin(), s->state().x.end());
    return x;
  };
  const auto with = resumed(records, 1);
  CHECK(resumed(records, 2) == with);
  CHECK(!(resumed({}, 1) == with));  // the stale history matters at the next contact

  // the factor is LIGGGHTS' only, and >= 1
  dem::settings<double> st = gelmech_test::run_settings(0.02, 0.5, {0, 0, 0});
  st.contact_distance_factor = 1.05;
  CHECK_THROWS_WITH_AS(dem::system<seed_l>(ps, gelmech_test::open_box(20.0), seed_params, st),
                       doctest::Contains("contact_distance_factor"), gelmech::invalid_argument);
  st.contact_distance_factor = 0.9;
  CHECK_THROWS_WITH_AS(dem::system<lig_l>(ps, gelmech_test::open_box(20.0), lp, st),
                       doctest::Contains("contact_distance_factor"), gelmech::invalid_argument);
}

TEST_CASE("dem::system: forces between wall particles are computed when settings::wall_pairs says so") {
  // Two overlapping frozen spheres (R 0.6 and 0.4, centres 0.9 apart: overlap 0.1) and a free one far away. The seed
  // convention skips their pair (it moves nothing), the engines' conventions compute it (the engines dump it):
  // k_n delta - F0 along the line of centres, equal and opposite.
  dem::particles<double> ps;
  ps.add(1, {0, 0, 0}, 0.6, 1.2, dem::motion::frozen, 0, {0, 0, 0}, {0, 0, 0});
  ps.add(2, {0.9, 0, 0}, 0.4, 0.7, dem::motion::frozen, 0, {0, 0, 0}, {0, 0, 0});
  ps.add(3, {5, 5, 5}, 0.5, 1.0, dem::motion::free, 0, {0, 0, 0}, {0, 0, 0});
  auto fx = [&](dem::wall_pairs mode) {
    dem::settings<double> st = gelmech_test::run_settings(0.02, 0.2, {0, 0, 0});
    st.wall_pairs = mode;
    dem::system<seed_l> s(ps, gelmech_test::open_box(20.0), seed_params, st);
    const auto& q = s.state();
    return std::array<double, 2>{q.f[3 * s.index_of(1)], q.f[3 * s.index_of(2)]};
  };
  const double k_n = 1.0, F0 = 0.005, expected = k_n * (1.0 - 0.9) - F0;  // on 2, along +x (rounding of 1 - 0.9)
  for (auto mode : {dem::wall_pairs::convention, dem::wall_pairs::skip}) {
    const auto f = fx(mode);
    CHECK(f[0] == 0.0);
    CHECK(f[1] == 0.0);
  }
  const auto f = fx(dem::wall_pairs::compute);
  CHECK(!(std::abs(f[1] - expected) > 1e-15));
  CHECK(f[0] == -f[1]);
  using lmp_l = contact::lammps_law<double>;
  lmp_l::params lp{};
  lp.normal.k_n = 1.3;
  lp.damping = {0.37, 0.23};
  lp.tangential = {0.55, 0.31};
  lp.rolling = {0.83, 0.071, 0.17};
  dem::system<lmp_l> e(ps, gelmech_test::open_box(20.0), lp, gelmech_test::run_settings(0.02, 0.2, {0, 0, 0}));
  CHECK(e.computes_wall_pairs());
  CHECK(!(std::abs(e.state().f[3 * e.index_of(2)] - 1.3 * (1.0 - 0.9)) > 1e-15));
}

TEST_CASE("dem::system: LAMMPS' pair-table attraction is refused for spheres of several sizes") {
  // The table attracts every pair closer than its cutoff (1 here), touching or not: two spheres of radii 0.4 would
  // attract 0.2 apart, two of 0.6 not at all while overlapping by 0.1. contact::lammps_law attracts the pairs in
  // contact, which is LAMMPS only for radius cutoff/2: other radii are refused with the reason; F0 = 0 passes.
  using lmp_l = contact::lammps_law<double>;
  lmp_l::params lp{};
  lp.normal.k_n = 1.3;
  lp.cohesion.F0 = 0.005;
  lp.damping = {0.37, 0.23};
  lp.tangential = {0.55, 0.31};
  lp.rolling = {0.83, 0.071, 0.17};
  dem::particles<double> two_sizes, equal;
  two_sizes.add(1, {0, 0, 0}, 0.4, 0.6, dem::motion::free, 0, {0, 0, 0}, {0, 0, 0});
  two_sizes.add(2, {3, 0, 0}, 0.6, 1.4, dem::motion::free, 0, {0, 0, 0}, {0, 0, 0});
  equal.add(1, {0, 0, 0}, 0.5, 1.0, dem::motion::free, 0, {0, 0, 0}, {0, 0, 0});
  equal.add(2, {3, 0, 0}, 0.5, 1.0, dem::motion::free, 0, {0, 0, 0}, {0, 0, 0});
  const auto st = gelmech_test::run_settings(0.02, 0.2, {0, 0, 0});
  CHECK_THROWS_WITH_AS(dem::system<lmp_l>(two_sizes, gelmech_test::open_box(20.0), lp, st),
                       doctest::Contains("radii here range from 0.4 to 0.6"), gelmech::invalid_argument);
  CHECK_NOTHROW(dem::system<lmp_l>(equal, gelmech_test::open_box(20.0), lp, st));
  lp.cohesion.F0 = 0;
  CHECK_NOTHROW(dem::system<lmp_l>(two_sizes, gelmech_test::open_box(20.0), lp, st));
}

TEST_CASE("dem::system: a Hertz collision has the analytic maximum overlap and duration") {
  // Two equal spheres (R 0.5, m 1.3: R_eff = 0.25, m_eff = 0.65) meet head-on at v = 0.2 through F = k sqrt(R_eff d) d
  // alone (no damping, no friction). Energy: m_eff v^2/2 = 2/5 k sqrt(R_eff) d_max^(5/2); duration
  // t_c = 2 (2/5) B(2/5, 1/2) d_max / v = 2.9432... d_max / v (the quarter period integral of 1/sqrt(1 - x^(5/2))).
  using hertz_l = contact::law<contact::normal::hertz<double>>;
  const double k = 2.9, R = 0.5, m = 1.3, v = 0.2, R_eff = R / 2, m_eff = m / 2;
  const double d_max = std::pow(5 * m_eff * v * v / (4 * k * std::sqrt(R_eff)), 0.4);
  const double t_c = 2 * 0.4 * std::tgamma(0.4) * std::sqrt(M_PI) / std::tgamma(0.9) * d_max / v;
  dem::particles<double> ps;
  ps.add(1, {-0.55, 0, 0}, R, m, dem::motion::free, 0, {v / 2, 0, 0}, {0, 0, 0});
  ps.add(2, {0.55, 0, 0}, R, m, dem::motion::free, 0, {-v / 2, 0, 0}, {0, 0, 0});
  const double dt = t_c / 2000;
  dem::settings<double> st = gelmech_test::run_settings(dt, 0.1, {0, 0, 0});
  // the guard linearises Hertz at an overlap: 0 (zero stiffness) is refused, naming the settings key
  CHECK_THROWS_WITH_AS(dem::system<hertz_l>(ps, gelmech_test::open_box(20.0), {{k}}, st),
                       "gelmech::dem::system: time_step_overlap = 0 gives the normal stiffness 0.000000, which must be "
                       "> 0: set it to the largest overlap the scene reaches",
                       gelmech::invalid_argument);
  st.time_step_overlap = -0.01;
  CHECK_THROWS_WITH_AS(dem::system<hertz_l>(ps, gelmech_test::open_box(20.0), {{k}}, st),
                       "gelmech::dem::system: time_step_overlap = -0.01 must be finite and >= 0",
                       gelmech::invalid_argument);
  st.time_step_overlap = d_max;
  dem::system<hertz_l> s(ps, gelmech_test::open_box(20.0), {{k}}, st);
  double seen_max = 0;
  std::size_t contact_steps = 0;
  for (int n = 0; n < 6000; ++n) {
    s.step();
    const auto& q = s.state();
    const double gap = std::abs(q.x[3 * s.index_of(2)] - q.x[3 * s.index_of(1)]) - 2 * R;
    if (gap < 0) ++contact_steps;
    seen_max = gelmech_test::nan_max(seen_max, -gap);
  }
  // Verlet's error in the turning point, and the sampling of the peak at whole steps, are O((pi dt / t_c)^2) of
  // d_max: 2.5e-6 with 2000 steps per contact; 1e-5 leaves a margin of 4
  CHECK(!(std::abs(seen_max - d_max) > 1e-5 * d_max));
  // the duration counted in whole steps: within one step
  CHECK(!(std::abs(double(contact_steps) * dt - t_c) > 1.5 * dt));
  // elastic: the spheres leave at the speed they came (Verlet is time-reversible; 1e-9 relative)
  const auto& q = s.state();
  CHECK(!(std::abs(q.v[3 * s.index_of(2)] - v / 2) > 1e-9 * v));
}
