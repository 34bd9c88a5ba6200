// contact: each piece against its defining formula, the caps of each convention, and the proof that absent
// pieces cost nothing (history size and coefficient storage).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "contact/helpers.hpp"
#include "gelmech/contact.hpp"

using namespace gelmech::contact;
using gelmech_test::equal_pair;

namespace {
template <class Real>
using hooke_only = law<normal::hooke<Real>>;
template <class Real>
using hooke_friction = law<normal::hooke<Real>, cohesion::none<Real>, damping::none<Real>,
                           tangential::cundall_strack<Real, seed_convention>>;
}  // namespace

// ---- absent pieces cost nothing ------------------------------------------------------------------------------
static_assert(hooke_only<double>::history_size == 0);
static_assert(hooke_friction<double>::history_size == 3);
static_assert(seed_law<double>::history_size == 6);
static_assert(liggghts_law<double>::history_size == 6);
static_assert(lammps_law<double>::history_size == 6);
static_assert(sizeof(hooke_only<double>::coeffs) == sizeof(double));
static_assert(sizeof(hooke_only<float>::coeffs) == sizeof(float));
static_assert(sizeof(hooke_friction<double>::coeffs) == 3 * sizeof(double));
static_assert(sizeof(seed_law<double>::coeffs) == (1 + 1 + 2 + 2 + 2) * sizeof(double));

TEST_CASE_TEMPLATE("contact::hooke: repulsion k_n delta along n, attraction F0 and damping add", Real, float, double) {
  const Real eps = std::numeric_limits<Real>::epsilon();
  using L = law<normal::hooke<Real>, cohesion::constant<Real>, damping::viscous<Real>>;
  typename L::params p;
  p.normal.k_n = Real(2);
  p.cohesion.F0 = Real(0.005);
  p.damping.gamma_n = Real(0.5);
  const auto c = L::mix(p);
  const auto s = equal_pair<Real>(Real(0.01), vec3<Real>(Real(-0.3), Real(0.1), 0));
  force_torque<Real> out;
  Real hist[1] = {};
  L::apply(c, s, hist, out);
  CHECK(out.fn_elastic == doctest::Approx(Real(0.02)).epsilon(2 * eps));
  CHECK(out.fn_cohesion == Real(-0.005));
  // -gamma_n m_eff v_n with v_n = (v_i - v_j).n = -0.3 (approaching): +0.075, repulsive.
  CHECK(out.fn_damping == doctest::Approx(Real(0.075)).epsilon(4 * eps));
  CHECK(out.force[0] == doctest::Approx(Real(0.02 - 0.005 + 0.075)).epsilon(8 * eps));
  CHECK(out.force[1] == 0);
  CHECK(out.torque_i.norm() == 0);
  // equilibrium overlap of the attractive pair: k_n delta = F0
  const auto s_eq = equal_pair<Real>(Real(0.005) / Real(2));
  L::apply(c, s_eq, hist, out);
  CHECK(std::abs(out.fn_total()) <= 4 * eps * Real(0.005));
}

TEST_CASE("contact::pieces: invalid parameters name the piece, parameter and value") {
  using L = seed_law<double>;
  L::params p{{1.0}, {0.005}, {0.5, 0.0}, {1.0, 0.5}, {0.5}};
  CHECK_NOTHROW(L::mix(p));
  auto msg = [](L::params q) {
    try {
      L::mix(q);
    } catch (const gelmech::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("<none>");
  };
  L::params q = p;
  q.normal.k_n = -1;
  CHECK(msg(q) == "gelmech::contact::normal::hooke: k_n = -1 must be finite and > 0");
  q = p;
  q.tangential.mu = -0.5;
  CHECK(msg(q) == "gelmech::contact::tangential::cundall_strack: mu = -0.5 must be finite and >= 0");
  q = p;
  q.cohesion.F0 = std::numeric_limits<double>::quiet_NaN();
  CHECK(msg(q).find("gelmech::contact::cohesion::constant: F0 = nan") == 0);
  q = p;
  q.rolling.mu_r = -1;
  CHECK(msg(q) == "gelmech::contact::rolling::epsd2: mu_r = -1 must be finite and >= 0");
  q = p;
  q.damping.gamma_n = -0.1;
  CHECK(msg(q) == "gelmech::contact::damping::viscous: gamma_n = -0.1 must be finite and >= 0");
}

TEST_CASE_TEMPLATE("contact::cundall_strack: sticking spring is -k_t sum(v_t dt)", Real, float, double) {
  const Real eps = std::numeric_limits<Real>::epsilon();
  using L = hooke_friction<Real>;
  const auto c = L::mix({{Real(1)}, {}, {}, {Real(1), Real(0.5)}, {}});
  Real h[3] = {};
  force_torque<Real> out;
  const auto s = equal_pair<Real>(Real(0.02), vec3<Real>(0, Real(0.01), 0));
  for (int k = 0; k < 5; ++k) L::apply(c, s, h, out);
  // 5 steps of v_t dt = 0.01 * 0.02 along y: s = 1e-3, F_t = -1e-3 (below the cap 0.5 * 0.02 = 0.01)
  CHECK(h[1] == doctest::Approx(Real(1e-3)).epsilon(16 * eps));
  CHECK(out.force[1] == doctest::Approx(Real(-1e-3)).epsilon(16 * eps));
  CHECK_FALSE(out.sliding);
  // torque on each sphere: -(R - delta/2) n x F_t = -(0.49) (x cross -1e-3 y) = +4.9e-4 z
  CHECK(out.torque_i[2] == doctest::Approx(Real(4.9e-4)).epsilon(32 * eps));
  CHECK(out.torque_j[2] == doctest::Approx(Real(4.9e-4)).epsilon(32 * eps));
  // Update = false: same force, history untouched
  Real h2[3] = {h[0], h[1], h[2]};
  force_torque<Real> out2;
  L::template apply<false>(c, s, h2, out2);
  CHECK(h2[1] == h[1]);
  CHECK(out2.force[1] == doctest::Approx(Real(-1e-3)).epsilon(16 * eps));
}

TEST_CASE_TEMPLATE("contact::cundall_strack: the cap of each convention", Real, float, double) {
  const Real eps = std::numeric_limits<Real>::epsilon();
  const Real kn = 1, kt = 1, mu = Real(0.5), F0 = Real(0.005), gn = Real(0.5), delta = Real(0.02);
  const vec3<Real> v(Real(-0.04), Real(0.3), 0);  // approaching (damping repulsive) and sliding fast
  const auto s = equal_pair<Real>(delta, v);
  const Real fd = -gn * Real(0.5) * v[0];  // +0.01

  SUBCASE("seed: mu k_n delta, damping and F0 excluded") {
    const auto c = seed_law<Real>::mix({{kn}, {F0}, {gn, 0}, {kt, mu}, {Real(0.5)}});
    Real h[6] = {};
    force_torque<Real> out;
    for (int k = 0; k < 200; ++k) seed_law<Real>::apply(c, s, h, out);
    CHECK(out.sliding);
    const Real ft = std::hypot(out.force[1], out.force[2]);
    CHECK(ft == doctest::Approx(mu * kn * delta).epsilon(16 * eps));
  }
  SUBCASE("liggghts: mu |k_n delta - gamma_n m_eff v_n|, spring only while sliding") {
    const auto c = liggghts_law<Real>::mix({{kn}, {}, {gn, gn}, {kt, mu}, {Real(0.5)}});
    Real h[6] = {};
    force_torque<Real> out;
    for (int k = 0; k < 200; ++k) liggghts_law<Real>::apply(c, s, h, out);
    CHECK(out.sliding);
    CHECK(std::hypot(out.force[1], out.force[2]) == doctest::Approx(mu * (kn * delta + fd)).epsilon(16 * eps));
    CHECK(kt * std::hypot(h[1], h[2]) == doctest::Approx(mu * (kn * delta + fd)).epsilon(16 * eps));
  }
  SUBCASE("lammps: mu |k_n delta - gamma_n m_eff v_n| with damping inside the capped force") {
    const auto c = lammps_law<Real>::mix({{kn}, {F0}, {gn, gn}, {kt, mu}, {Real(1), 0, Real(0.5)}});
    Real h[6] = {};
    force_torque<Real> out;
    for (int k = 0; k < 200; ++k) lammps_law<Real>::apply(c, s, h, out);
    CHECK(out.sliding);
    CHECK(std::hypot(out.force[1], out.force[2]) == doctest::Approx(mu * (kn * delta + fd)).epsilon(16 * eps));
    // the stored spring is what makes -k_t s - gamma_t m_eff v_t equal the capped force
    const Real ht = -(out.force[1] + gn * Real(0.5) * v[1]) / kt;
    CHECK(h[1] == doctest::Approx(ht).epsilon(64 * eps));
  }
}

TEST_CASE_TEMPLATE("contact::epsd2: stiffness and cap of the seed and LIGGGHTS conventions", Real, float, double) {
  const Real eps = std::numeric_limits<Real>::epsilon();
  const Real kt = Real(1), mu_r = Real(0.5), delta = Real(0.02), dt = Real(0.02);
  const vec3<Real> wi(0, 0, Real(0.1)), wj(0, 0, Real(-0.1));  // counter-rotation about z: pure rolling
  const auto s = equal_pair<Real>(delta, vec3<Real>::Zero(), wi, wj, dt);
  SUBCASE("seed: k_r = k_t D^2/4, cap mu_r (D/2) k_n delta (Eq. 3-4)") {
    using R = rolling::epsd2<Real, seed_convention>;
    const auto c = R::mix({mu_r}, kt);
    CHECK(R::stiffness(c, s) == doctest::Approx(kt * Real(0.25)).epsilon(4 * eps));  // D = 1
    Real m[3] = {};
    force_torque<Real> out;
    R::apply(c, s, delta, m, out);  // one step: M = k_r (w_i - w_j) dt = 0.25 * 0.2 * 0.02 = 1e-3 along z
    CHECK(m[2] == doctest::Approx(Real(1e-3)).epsilon(8 * eps));
    CHECK(out.torque_i[2] == doctest::Approx(Real(-1e-3)).epsilon(8 * eps));
    CHECK(out.torque_j[2] == doctest::Approx(Real(1e-3)).epsilon(8 * eps));
    for (int k = 0; k < 100; ++k) R::apply(c, s, delta, m, out);
    CHECK(out.rolling);
    CHECK(m[2] == doctest::Approx(mu_r * Real(0.5) * delta).epsilon(8 * eps));  // mu_r (D/2) F_N^e = 5e-3
  }
  SUBCASE("liggghts: k_r = k_t R_eff^2, cap mu_r R_eff |F_n|") {
    using R = rolling::epsd2<Real, liggghts_convention>;
    const auto c = R::mix({mu_r}, kt);
    CHECK(R::stiffness(c, s) == doctest::Approx(kt * Real(0.0625)).epsilon(4 * eps));
    Real m[3] = {};
    force_torque<Real> out;
    for (int k = 0; k < 100; ++k) R::apply(c, s, delta, m, out);
    CHECK(out.rolling);
    CHECK(m[2] == doctest::Approx(mu_r * Real(0.25) * delta).epsilon(8 * eps));
  }
  SUBCASE("torsion about the normal is not resisted") {
    using R = rolling::epsd2<Real, seed_convention>;
    const auto c = R::mix({mu_r}, kt);
    const auto st = equal_pair<Real>(delta, vec3<Real>::Zero(), vec3<Real>(Real(0.3), 0, 0), vec3<Real>::Zero(), dt);
    Real m[3] = {};
    force_torque<Real> out;
    R::apply(c, st, delta, m, out);
    CHECK(out.torque_i.norm() == 0);
  }
}

TEST_CASE_TEMPLATE("contact::sds: k_R = 4 k_t, mu_R = 2 mu_r reproduces the seed's epsd2 on equal spheres", Real,
                   float, double) {
  // Two formulations (torque history vs displacement history, cross products vs projection) of one law, equal
  // for a fixed normal. (When the normal turns they carry their histories differently, which agrees only to
  // first order in the turn per step: rotating theta or rotating theta x n.)
  const Real eps = std::numeric_limits<Real>::epsilon();
  const Real kt = 1, mu_r = Real(0.5), delta = Real(0.02);
  using E = rolling::epsd2<Real, seed_convention>;
  using S = rolling::sds<Real, seed_convention>;
  const auto ce = E::mix({mu_r}, kt);
  const auto cs = S::mix({4 * kt, 0, 2 * mu_r}, kt);
  Real me[3] = {}, ms[3] = {};
  for (int k = 0; k < 80; ++k) {
    // a slowly turning normal and a varying relative rotation
    const Real a = Real(0.01) * Real(k);
    auto s = equal_pair<Real>(delta, vec3<Real>::Zero(), vec3<Real>(Real(0.02), Real(0.05) * std::cos(a), Real(0.03)),
                              vec3<Real>(0, Real(-0.04), Real(0.01) * std::sin(a)));
    force_torque<Real> oe, os;
    E::apply(ce, s, kt * delta, me, oe);
    S::apply(cs, s, kt * delta, ms, os);
    CHECK(oe.rolling == os.rolling);
    for (int d = 0; d < 3; ++d) {
      CHECK(os.torque_i[d] == doctest::Approx(oe.torque_i[d]).epsilon(256 * eps).scale(Real(1e-3)));
      CHECK(os.torque_j[d] == doctest::Approx(oe.torque_j[d]).epsilon(256 * eps).scale(Real(1e-3)));
    }
  }
}

TEST_CASE_TEMPLATE("contact::damping: restitution and collision time invert each other", Real, float, double) {
  const Real eps = std::numeric_limits<Real>::epsilon();
  for (Real e : {Real(0.05), Real(0.5), Real(0.9), Real(0.999999)}) {
    const Real g = damping::gamma_n_for_restitution(e, Real(1), Real(0.5));
    CHECK(damping::restitution(Real(1), g, Real(0.5)) == doctest::Approx(e).epsilon(32 * eps));
  }
  CHECK(damping::gamma_n_for_restitution(Real(1), Real(1), Real(0.5)) == 0);
  // undamped: t_c = pi sqrt(m_eff/k_n)
  CHECK(damping::collision_time(Real(1), Real(0), Real(0.5)) ==
        doctest::Approx(Real(3.141592653589793) * std::sqrt(Real(0.5))).epsilon(4 * eps));
  const Real kn = damping::k_n_for_collision(Real(2.26), Real(0.569), Real(0.5));
  const Real g = damping::gamma_n_for_restitution(Real(0.569), kn, Real(0.5));
  CHECK(damping::collision_time(kn, g, Real(0.5)) == doctest::Approx(Real(2.26)).epsilon(32 * eps));
  CHECK_THROWS_AS(damping::collision_time(Real(1), Real(3), Real(0.5)), gelmech::invalid_argument);
  CHECK_THROWS_AS(damping::gamma_n_for_restitution(Real(1.5), Real(1), Real(0.5)), gelmech::invalid_argument);
}
