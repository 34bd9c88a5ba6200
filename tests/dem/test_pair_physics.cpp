// dem: two-body physics against analytic results: restitution and contact time of a damped Hookean collision,
// the resting overlap F0/k_n of an attractive pair, the onset of sliding and of rolling at their caps.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <vector>

#include "dem/scenes.hpp"

using namespace gelmech;

namespace {

template <class Real>
using damped_hooke = contact::law<contact::normal::hooke<Real>, contact::cohesion::none<Real>, contact::damping::viscous<Real>>;

struct collision_result {
  double e, t_contact;
};

// Head-on collision of two unit spheres closing at 0.2; returns restitution and contact duration. The gap is
// chosen so that the contact starts mid-step for every dt used (onset at t = 1.00037).
template <class Real>
collision_result head_on(Real dt, Real gamma_n) {
  dem::particles<Real> ps;
  ps.add(1, {0, 0, 0}, Real(0.5), Real(1), dem::motion::free, 0, {Real(0.1), 0, 0});
  ps.add(2, {Real(1.200074), 0, 0}, Real(0.5), Real(1), dem::motion::free, 0, {Real(-0.1), 0, 0});
  typename damped_hooke<Real>::params lp{};
  lp.normal.k_n = 1;
  lp.damping.gamma_n = gamma_n;
  dem::settings<Real> st;
  st.dt = dt;
  st.skin = Real(0.3);
  dem::system<damped_hooke<Real>> sys(ps, gelmech_test::open_box<Real>(), lp, st);
  const std::size_t a = sys.index_of(1), b = sys.index_of(2);
  std::size_t in_contact = 0;
  const auto steps = static_cast<std::size_t>(std::lround(8.0 / double(dt)));
  for (std::size_t k = 0; k < steps; ++k) {
    sys.step();
    const auto& p = sys.state();
    if (p.x[3 * b] - p.x[3 * a] < Real(1)) ++in_contact;
  }
  const auto& p = sys.state();
  return {double(p.v[3 * b] - p.v[3 * a]) / 0.2, double(in_contact) * double(dt)};
}

}  // namespace

TEST_CASE("dem::pair: restitution and contact time converge to the analytic e(k_n, gamma_n)") {
  // m_eff delta'' + gamma_n m_eff delta' + k_n delta = 0 ends when delta returns to 0: e = exp(-gamma_n t_c/2).
  const double gn = 0.5;
  const double e_exact = contact::damping::restitution(1.0, gn, 0.5);
  const double tc_exact = contact::damping::collision_time(1.0, gn, 0.5);
  // The damping force jumps at contact onset (by gamma_n m_eff v0) and at separation (by gamma_n m_eff e v0);
  // a step resolves each jump only to within dt, which changes the relative velocity by up to gamma_n v0 dt and
  // gamma_n e v0 dt: |e - e_exact| <= gamma_n (1 + e) dt. (Hooke's force is continuous: the elastic limit is
  // second order, below.)
  for (double dt : {0.004, 0.002, 0.001, 0.0005, 0.00025}) {
    const auto r = head_on<double>(dt, gn);
    CAPTURE(dt);
    CHECK(std::abs(r.e - e_exact) <= gn * (1 + e_exact) * dt);
    CHECK(std::abs(r.t_contact - tc_exact) <= 2 * dt);  // contact time counted in whole steps
  }
  const auto rf = head_on<float>(0.001f, 0.5f);
  CHECK(std::abs(rf.e - e_exact) <= gn * (1 + e_exact) * 0.001 + 1e-5);  // float: + position rounding
  // elastic limit: Verlet's error for a continuous force is O(dt^2); C = 0.2 bounds the measured 0.16, 0.07
  for (double dt : {0.004, 0.002}) CHECK(std::abs(head_on<double>(dt, 0.0).e - 1.0) <= 0.2 * dt * dt);
}

TEST_CASE("dem::pair: an attractive damped pair settles at delta = F0/k_n") {
  using L = contact::law<contact::normal::hooke<double>, contact::cohesion::constant<double>,
                         contact::damping::viscous<double>>;
  for (double F0 : {0.005, 0.025}) {
    dem::particles<double> ps;
    ps.add(1, {0, 0, 0}, 0.5, 1.0);
    ps.add(2, {0.9999, 0, 0}, 0.5, 1.0);  // just touching: the attraction pulls them together
    L::params lp{{1.0}, {F0}, {0.5}};
    dem::settings<double> st;
    st.dt = 0.02;
    dem::system<L> sys(ps, gelmech_test::open_box<double>(), lp, st);
    sys.run(5000);
    const auto& p = sys.state();
    const double delta = 1.0 - (p.x[3 * sys.index_of(2)] - p.x[3 * sys.index_of(1)]);
    CHECK(delta == doctest::Approx(F0).epsilon(1e-10));  // critically damped decay: e^-50 left of the transient
    CHECK(std::abs(p.v[0]) < 1e-12);
  }
}

namespace {

// A free sphere i touching a frozen sphere j, loaded by a central force P towards j, a force T tangential to the
// contact (in the x-z plane, perpendicular to the current normal) and a torque tau about y. If the contact
// holds, nothing moves; if it slides or rolls, i orbits j. Returns |v_i| and |omega_i| after the run.
template <class L>
std::array<double, 2> loaded_on_wall(const typename L::params& lp, double P, double T, double tau) {
  dem::particles<double> ps;
  ps.add(1, {0, 0, 0}, 0.5, 1.0, dem::motion::frozen, 1);
  ps.add(2, {0, 0, 0.999}, 0.5, 1.0);
  dem::settings<double> st;
  st.dt = 0.02;
  dem::system<L> sys(ps, gelmech_test::open_box<double>(), lp, st);
  const std::size_t i = sys.index_of(2), j = sys.index_of(1);
  auto load = [&](auto& s) {
    auto& q = s.state_mut();
    double n[3], r = 0;
    for (int k = 0; k < 3; ++k) {
      n[k] = q.x[3 * i + k] - q.x[3 * j + k];
      r += n[k] * n[k];
    }
    r = std::sqrt(r);
    for (double& c : n) c /= r;
    const double t[3] = {n[2], 0, -n[0]};  // tangent in the x-z plane
    for (int k = 0; k < 3; ++k) q.f[3 * i + k] += -P * n[k] + T * t[k];
    q.torque[3 * i + 1] += tau;
  };
  sys.run(10000, load);  // the loads are constant; damping removes the transient
  const auto& q = sys.state();
  return {std::hypot(q.v[3 * i], q.v[3 * i + 2]), std::abs(q.omega[3 * i + 1])};
}

}  // namespace

TEST_CASE("dem::pair: sliding starts at mu k_n delta = mu (P + F0) in the seed convention") {
  using L = contact::seed_law<double>;
  const double mu = 0.5, F0 = 0.005, P = 0.01;
  // large rolling resistance keeps the sphere from rolling, so the friction alone holds T
  const L::params lp{{1.0}, {F0}, {0.5, 0.5}, {1.0, mu}, {50.0}};
  const double cap = mu * (P + F0);  // statics: k_n delta = P + F0
  const auto stick = loaded_on_wall<L>(lp, P, 0.97 * cap, 0.0);
  const auto slide = loaded_on_wall<L>(lp, P, 1.03 * cap, 0.0);
  // the seed has no rolling damping: the start-up transient keeps ringing in the rolling mode at ~1e-5
  CHECK(stick[0] < 1e-4);
  // sliding: the net tangential force 0.03 cap accelerates the unit mass round j for the whole run
  CHECK(slide[0] > 0.5 * 0.03 * cap * 10000 * 0.02);
}

TEST_CASE("dem::pair: rolling starts at mu_r (D/2) k_n delta in the seed convention") {
  using L = contact::seed_law<double>;
  const double mu_r = 0.5, F0 = 0.005, P = 0.01;
  const L::params lp{{1.0}, {F0}, {0.5, 0.5}, {1.0, 5.0}, {mu_r}};  // high mu: no sliding
  const double cap = mu_r * 0.5 * (P + F0);                          // lever D/2 = 2 R_eff = 0.5
  const auto hold = loaded_on_wall<L>(lp, P, 0.0, 0.97 * cap);
  const auto roll = loaded_on_wall<L>(lp, P, 0.0, 1.03 * cap);
  CHECK(hold[1] < 1e-4);  // undamped rolling mode rings at ~1e-6
  CHECK(roll[1] > 1e-3);  // rolling round j, spinning up under the excess torque
}
