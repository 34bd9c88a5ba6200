// contact: physics invariants of every convention's full law over a sequence of steps with a turning contact:
// Newton's third law for the angular momentum (torques balance the moment of the contact force), covariance
// under a rotation of the frame, and the mirror symmetry of swapping the two spheres.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "contact/helpers.hpp"
#include "gelmech/contact.hpp"

using namespace gelmech::contact;
using gelmech_test::equal_pair;

namespace {

// A scripted contact: the normal turns, the overlap breathes, the spheres slide and spin; unequal radii.
template <class Real>
pair_state<Real> scripted(int k) {
  const Real a = Real(0.03) * Real(k);
  pair_state<Real> s;
  s.n = vec3<Real>(std::cos(a), std::sin(a) * Real(0.8), std::sin(a) * Real(0.6));
  s.radius_i = Real(0.5);
  s.radius_j = Real(0.35);
  s.delta = Real(0.01) + Real(0.005) * std::sin(Real(0.2) * Real(k));
  s.r = s.radius_i + s.radius_j - s.delta;
  s.rsq = s.r * s.r;
  s.m_eff = Real(0.4);
  s.r_eff = s.radius_i * s.radius_j / (s.radius_i + s.radius_j);
  s.v_rel = vec3<Real>(Real(-0.01) * std::cos(Real(0.1) * Real(k)), Real(0.05), Real(-0.02));
  s.omega_i = vec3<Real>(Real(0.1), Real(-0.05), Real(0.2) * std::sin(Real(0.05) * Real(k)));
  s.omega_j = vec3<Real>(Real(-0.03), Real(0.07), Real(0.01));
  s.dt = Real(0.02);
  return s;
}

template <class L>
typename L::params params_for() {
  using Real = typename L::real;
  typename L::params p{};
  p.normal.k_n = 1;
  if constexpr (L::cohesion_type::present) p.cohesion.F0 = Real(0.005);
  p.damping.gamma_n = Real(0.5);
  p.damping.gamma_t = Real(0.3);
  p.tangential.k_t = Real(0.8);
  p.tangential.mu = Real(0.5);
  if constexpr (std::is_same_v<typename L::rolling_type, rolling::sds<Real, lammps_convention>>) {
    p.rolling.k_R = Real(0.8);
    p.rolling.mu_R = Real(0.5);
  } else {
    p.rolling.mu_r = Real(0.5);
  }
  return p;
}

}  // namespace

TEST_CASE_TEMPLATE("contact::law: torques balance the moment of the contact force (angular momentum)", L,
                   seed_law<double>, liggghts_law<double>, lammps_law<double>, seed_law<float>) {
  using Real = typename L::real;
  const Real eps = std::numeric_limits<Real>::epsilon();
  const auto c = L::mix(params_for<L>());
  std::vector<Real> h(L::history_size, Real(0));
  int slid = 0, rolled = 0;
  for (int k = 0; k < 300; ++k) {
    const auto s = scripted<Real>(k);
    force_torque<Real> out;
    L::apply(c, s, h.data(), out);
    slid += out.sliding;
    rolled += out.rolling;
    // x_i - x_j = r n: torque_i + torque_j + r n x F = 0 when the levers are the contact radii (sum = r)
    const vec3<Real> total = out.torque_i + out.torque_j + s.r * s.n.cross(out.force);
    const Real scale = out.force.norm() + out.torque_i.norm();
    CHECK(total.norm() <= 64 * eps * scale);
  }
  CHECK(slid > 0);  // the script reaches both regimes
  CHECK(slid < 300);
  CHECK(rolled > 0);
}

TEST_CASE_TEMPLATE("contact::law: covariant under a rotation of the frame", L, seed_law<double>,
                   liggghts_law<double>, lammps_law<double>) {
  using Real = typename L::real;
  const auto Q = gelmech_test::some_rotation<Real>();
  const auto c = L::mix(params_for<L>());
  std::vector<Real> h(L::history_size, 0), hq(L::history_size, 0);
  for (int k = 0; k < 300; ++k) {
    const auto s = scripted<Real>(k);
    const auto sq = gelmech_test::rotated(s, Q);
    force_torque<Real> o, oq;
    L::apply(c, s, h.data(), o);
    L::apply(c, sq, hq.data(), oq);
    CHECK(o.sliding == oq.sliding);
    const Real tol = Real(1e-13) * (o.force.norm() + o.torque_i.norm());
    CHECK((Q * o.force - oq.force).norm() <= tol);
    CHECK((Q * o.torque_i - oq.torque_i).norm() <= tol);
    CHECK((Q * o.torque_j - oq.torque_j).norm() <= tol);
  }
}

TEST_CASE_TEMPLATE("contact::law: swapping the spheres mirrors force and torques", L, seed_law<double>,
                   liggghts_law<double>, lammps_law<double>) {
  using Real = typename L::real;
  const auto c = L::mix(params_for<L>());
  std::vector<Real> h(L::history_size, 0), hs(L::history_size, 0);
  for (int k = 0; k < 300; ++k) {
    const auto s = scripted<Real>(k);
    pair_state<Real> t = s;  // j seen as i
    t.n = -s.n;
    t.v_rel = -s.v_rel;
    std::swap(t.radius_i, t.radius_j);
    std::swap(t.omega_i, t.omega_j);
    force_torque<Real> o, ot;
    L::apply(c, s, h.data(), o);
    L::apply(c, t, hs.data(), ot);
    const Real tol = Real(1e-14) * (o.force.norm() + o.torque_i.norm());
    CHECK((o.force + ot.force).norm() <= tol);
    CHECK((o.torque_i - ot.torque_j).norm() <= tol);
    CHECK((o.torque_j - ot.torque_i).norm() <= tol);
  }
}
