// dem: conservation laws and symmetries of whole trajectories: momentum and angular momentum (Newton's third law
// for forces and torques), energy without damping, and invariance under a rotation of the scene.
#include <doctest/doctest.h>

#include <cmath>
#include <type_traits>
#include <vector>

#include <Eigen/Geometry>

#include "dem/scenes.hpp"

using namespace gelmech;
using gelmech_test::random_gas;

namespace {

// A dense cluster in an open box: 5 x 5 x 5 jittered lattice with spacing 0.97 (overlapping), random motion.
dem::particles<double> cluster(std::uint64_t seed, double vscale) {
  auto gas = random_gas<double>(1, 5.0, 5.0, seed, 0.0, false);  // only for the rng style; replaced below
  dem::particles<double> ps;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::int64_t id = 1;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b)
      for (int c = 0; c < 5; ++c) {
        const std::array<double, 3> x{0.97 * a + 0.01 * u(rng), 0.97 * b + 0.01 * u(rng), 0.97 * c + 0.01 * u(rng)};
        const std::array<double, 3> v{vscale * u(rng), vscale * u(rng), vscale * u(rng)};
        const std::array<double, 3> w{vscale * u(rng), vscale * u(rng), vscale * u(rng)};
        ps.add(id++, x, 0.5, 1.0, dem::motion::free, 0, v, w);
      }
  return ps;
}

template <class Sys>
std::array<double, 6> momenta(const Sys& sys) {
  const auto& p = sys.state();
  std::array<double, 6> m{};
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double* x = &p.x[3 * i];
    const double* v = &p.v[3 * i];
    const double* w = &p.omega[3 * i];
    const double mass = p.mass[i], inertia = 0.4 * mass * p.radius[i] * p.radius[i];
    for (int k = 0; k < 3; ++k) m[k] += mass * v[k];
    m[3] += mass * (x[1] * v[2] - x[2] * v[1]) + inertia * w[0];
    m[4] += mass * (x[2] * v[0] - x[0] * v[2]) + inertia * w[1];
    m[5] += mass * (x[0] * v[1] - x[1] * v[0]) + inertia * w[2];
  }
  return m;
}

}  // namespace

TEST_CASE_TEMPLATE("dem::invariants: momentum and angular momentum are conserved", L, contact::seed_law<double>,
                   contact::liggghts_law<double>, contact::lammps_law<double>) {
  typename L::params lp{};
  lp.normal.k_n = 1;
  if constexpr (L::cohesion_type::present) lp.cohesion.F0 = 0.005;
  lp.damping.gamma_n = 0.5;
  lp.damping.gamma_t = 0.25;
  lp.tangential.k_t = 1;
  lp.tangential.mu = 0.5;
  if constexpr (std::is_same_v<typename L::rolling_type, contact::rolling::sds<double, contact::lammps_convention>>) {
    lp.rolling.k_R = 1;
    lp.rolling.mu_R = 0.5;
  } else {
    lp.rolling.mu_r = 0.5;
  }
  dem::settings<double> st;
  st.dt = 0.02;
  st.skin = 0.2;
  dem::system<L> sys(cluster(3, 0.2), gelmech_test::open_box<double>(), lp, st);
  // the seed law runs the lane pair loop where the compiler has lanes; the engines' conventions one contact per
  // call (they have no lane form)
  if (std::is_same_v<L, contact::seed_law<double>>)
    CHECK(sys.lanes_in_use() >= (GELMECH_HAS_LANES ? 2 : 1));
  else
    CHECK(sys.lanes_in_use() == 1);
  const auto m0 = momenta(sys);
  long contacts = 0;  // contacts summed over samples: the test must exercise the contact forces
  for (int k = 0; k < 20; ++k) {
    sys.run(100);
    for (int c : sys.contact_numbers()) contacts += c;
  }
  const auto m1 = momenta(sys);
  // Forces cancel pair by pair and torques balance the moment of the pair force (levers sum to r), so only
  // rounding changes P and L: measured ~1e-15 and ~1e-13 after 2000 steps; bounds 1e-12 and 1e-11.
  for (int k = 0; k < 3; ++k) CHECK(std::abs(m1[k] - m0[k]) < 1e-12);
  for (int k = 3; k < 6; ++k) CHECK(std::abs(m1[k] - m0[k]) < 1e-11);
  CHECK(contacts > 200);
}

TEST_CASE("dem::invariants: energy is conserved without damping (drift bound per 1e5 steps)") {
  // Hooke only: the force is continuous, so velocity Verlet's energy error stays bounded (no secular drift).
  using L = contact::law<contact::normal::hooke<double>>;
  const double Lbox = 6.0, H = 6.0;
  auto ps = random_gas<double>(60, Lbox, H, 21, 0.4, false);
  dem::box<double> b{{0, 0, 0}, {Lbox, Lbox, H}, {true, true, true}};
  dem::settings<double> st;
  st.dt = 0.02;
  st.skin = 0.2;
  dem::system<L> sys(ps, b, {{1.0}}, st);
  const double e0 = sys.energies().total();
  double emax = 0;
  for (int k = 0; k < 100; ++k) {
    sys.run(1000);
    emax = std::max(emax, std::abs(sys.energies().total() - e0));
  }
  // Measured max |dE|/E over 1e5 steps: 6.9e-4, 1.5e-4, 3.5e-5 at dt = 0.04, 0.02, 0.01 (O(dt^2): the kink of
  // the Hooke force at delta = 0 leaves a small error per collision, random in sign). Bound at dt = 0.02: 3e-4.
  CHECK(emax / e0 < 3e-4);
  const double e_end = sys.energies().total();
  MESSAGE("Hooke gas: max |dE|/E over 1e5 steps = " << emax / e0 << ", final " << (e_end - e0) / e0);
}

TEST_CASE("dem::invariants: a bonded cluster with the seed's springs conserves energy at O(dt^2)") {
  // 125 spheres bonded by F0 = 0.02 (600 contacts that never open), no damping, mu and mu_r large: every force
  // is elastic (normal, tangential and rolling springs, constant attraction with potential -F0 delta), so
  // kinetic + rotational + elastic + cohesive energy is conserved up to Verlet's O(dt^2) error (and the rotation
  // of the spring histories with the contacts, of the same order).
  using L = contact::seed_law<double>;
  const L::params lp{{1.0}, {0.02}, {0.0, 0.0}, {1.0, 50.0}, {50.0}};
  auto deviation = [&](double dt) {
    dem::particles<double> ps;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    std::int64_t id = 1;
    for (int a = 0; a < 5; ++a)
      for (int b = 0; b < 5; ++b)
        for (int c = 0; c < 5; ++c)
          ps.add(id++, {0.985 * a + 0.002 * u(rng), 0.985 * b + 0.002 * u(rng), 0.985 * c + 0.002 * u(rng)}, 0.5, 1.0,
                 dem::motion::free, 0, {0.002 * u(rng), 0.002 * u(rng), 0.002 * u(rng)},
                 {0.004 * u(rng), 0.004 * u(rng), 0.004 * u(rng)});
    dem::settings<double> st;
    st.dt = dt;
    st.skin = 0.2;
    dem::system<L> sys(ps, gelmech_test::open_box<double>(), lp, st);
    const auto e0 = sys.energies();
    const double scale = e0.kinetic + e0.rotational + e0.elastic();
    double emax = 0;
    const long n = std::lround(1000 / dt);
    for (int k = 0; k < 50; ++k) {
      sys.run(static_cast<std::size_t>(n / 50));
      emax = std::max(emax, std::abs(sys.energies().total() - e0.total()));
    }
    int z = 0;
    for (int c : sys.contact_numbers()) z += c;
    CHECK(z == 600);  // all bonds held
    return emax / scale;
  };
  const double d40 = deviation(0.04), d20 = deviation(0.02);
  MESSAGE("bonded seed-law cluster: max |dE| / (E_kin + E_el) over t = 1000: " << d40 << " (dt 0.04), " << d20
                                                                             << " (dt 0.02)");
  CHECK(d20 < 1.5e-5);                                    // measured 5.3e-6 over t = 2000
  CHECK(d40 / d20 == doctest::Approx(4.0).epsilon(0.25));  // second order
}

TEST_CASE("dem::invariants: velocity Verlet is time reversible for a conservative law") {
  // Hooke only (no damping, no history): run forward, reverse all velocities, run as long again: the particles
  // retrace their paths. Velocity Verlet is symmetric, so only rounding (amplified by the collisions) remains.
  using L = contact::law<contact::normal::hooke<double>>;
  auto ps = random_gas<double>(60, 6.0, 6.0, 17, 0.3, false);
  dem::box<double> b{{0, 0, 0}, {6.0, 6.0, 6.0}, {true, true, true}};
  dem::settings<double> st;
  st.dt = 0.01;
  st.skin = 0.2;
  dem::system<L> sys(ps, b, {{1.0}}, st);
  long contacts = 0;  // the run must contain collisions for the test to mean anything
  for (int k = 0; k < 100; ++k) {
    sys.run(20);
    for (int c : sys.contact_numbers()) contacts += c;
  }
  CHECK(contacts > 50);
  auto& q = sys.state_mut();
  for (auto& v : q.v) v = -v;
  sys.setup();  // forces of the reversed state (positions unchanged)
  sys.run(2000);
  double err = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto k = sys.index_of(ps.id[i]);
    for (int d = 0; d < 3; ++d) err = std::max(err, std::abs(sys.state().unwrapped(k, d, b) - ps.x[3 * i + d]));
  }
  CHECK(err < 1e-9);  // measured ~1e-13
  MESSAGE("time reversal: max position error after 2000 + 2000 steps = " << err);
}

TEST_CASE("dem::invariants: a rotated scene gives the rotated trajectory") {
  using L = contact::seed_law<double>;
  const L::params lp{{1.0}, {0.005}, {0.5, 0.2}, {1.0, 0.5}, {0.5}};
  const auto ps = cluster(9, 0.2);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(1.1, Eigen::Vector3d(0.3, -1.0, 0.4).normalized()).toRotationMatrix();
  auto rps = ps;
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (auto* a : {&rps.x, &rps.v, &rps.omega}) {
      const auto& src = (a == &rps.x) ? ps.x : (a == &rps.v) ? ps.v : ps.omega;
      const Eigen::Vector3d r = Q * Eigen::Vector3d(src[3 * i], src[3 * i + 1], src[3 * i + 2]);
      for (int k = 0; k < 3; ++k) (*a)[3 * i + k] = r[k];
    }
  dem::settings<double> st;
  st.dt = 0.02;
  st.skin = 0.2;
  dem::system<L> a(ps, gelmech_test::open_box<double>(), lp, st);
  dem::system<L> b(rps, gelmech_test::open_box<double>(), lp, st);
  a.run(300);
  b.run(300);
  double err = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const auto ia = a.index_of(ps.id[i]), ib = b.index_of(ps.id[i]);
    const Eigen::Vector3d xa = Q * Eigen::Vector3d(&a.state().x[3 * ia]);
    const Eigen::Vector3d wa = Q * Eigen::Vector3d(&a.state().omega[3 * ia]);
    err = std::max(err, (xa - Eigen::Vector3d(&b.state().x[3 * ib])).norm());
    err = std::max(err, (wa - Eigen::Vector3d(&b.state().omega[3 * ib])).norm());
  }
  CHECK(err < 1e-10);  // rounding (1e-16) grown by 300 steps of a dense, sliding cluster
}
