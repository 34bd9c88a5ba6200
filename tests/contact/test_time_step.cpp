// contact: the critical time step against the analytic frequencies of each pair mode.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "gelmech/contact.hpp"

using namespace gelmech::contact;

TEST_CASE("contact::critical_time_step: normal mode 2 sqrt(m_eff/k_n), damped 2/(w (zeta + sqrt(1+zeta^2)))") {
  using L = law<normal::hooke<double>>;
  const auto c = L::mix({{2.0}});
  const auto r = critical_time_step<L>(c, {{0.5, 1.0}});
  CHECK(r.mode == "normal");
  CHECK(r.omega_max == doctest::Approx(std::sqrt(2.0 / 0.5)).epsilon(1e-12));
  CHECK(r.dt_critical == doctest::Approx(2 * std::sqrt(0.5 / 2.0)).epsilon(1e-12));
  using LD = law<normal::hooke<double>, cohesion::none<double>, damping::viscous<double>>;
  const auto cd = LD::mix({{1.0}, {}, {0.5}});
  const auto rd = critical_time_step<LD>(cd, {{0.5, 1.0}});
  const double w = std::sqrt(2.0), zeta = 0.5 / (2 * w);
  CHECK(rd.zeta == doctest::Approx(zeta).epsilon(1e-12));
  CHECK(rd.dt_critical == doctest::Approx(2 / (w * (zeta + std::sqrt(1 + zeta * zeta)))).epsilon(1e-12));
  // a sphere against a much heavier one: m_eff -> m
  const auto rh = critical_time_step<L>(c, {{0.5, 1.0}, {0.5, 1e12}});
  CHECK(rh.omega_max == doctest::Approx(std::sqrt(2.0 / 0.5)).epsilon(1e-12));  // the light pair decides
}

TEST_CASE("contact::critical_time_step: sliding mode of solid spheres has w^2 = 3.5 k_t / m_eff") {
  // The slip of the contact points moves both by translation (1/m_eff) and rotation (R^2/I = 2.5/m each).
  using L = law<normal::hooke<double>, cohesion::none<double>, damping::none<double>,
                tangential::cundall_strack<double>>;
  const auto c = L::mix({{1.0}, {}, {}, {1.0, 0.5}});
  const auto r = critical_time_step<L>(c, {{0.5, 1.0}});
  CHECK(r.mode == "tangential");
  CHECK(r.omega_max == doctest::Approx(std::sqrt(3.5 * 1.0 / 0.5)).epsilon(1e-12));
}

TEST_CASE("contact::critical_time_step: rolling spring alone has w^2 = k_r (1/I_i + 1/I_j)") {
  using L = law<normal::hooke<double>, cohesion::none<double>, damping::none<double>, tangential::none<double>,
                rolling::sds<double>>;
  const auto c = L::mix({{1e-6}, {}, {}, {}, {1e4, 0.0, 1.0}});  // soft normal spring: rolling dominates
  const auto r = critical_time_step<L>(c, {{0.5, 1.0}});
  const double reff = 0.25, I = 0.4 * 0.25;
  CHECK(r.mode == "rolling");
  CHECK(r.omega_max == doctest::Approx(std::sqrt(1e4 * reff * reff * (2 / I))).epsilon(1e-10));
}

TEST_CASE("contact::critical_time_step: the seed's law and bad input") {
  using L = seed_law<double>;
  const auto c = L::mix({{1.0}, {0.005}, {0.75, 0.0}, {1.0, 0.5}, {0.5}});
  const auto r = critical_time_step<L>(c, {{0.5, 1.0}});
  CHECK(r.dt_critical > 0.05 * 4);  // the LAMMPS gel scene's dt = 0.05 is safe by a factor > 4
  CHECK(r.dt_recommended == doctest::Approx(0.25 * r.dt_critical));
  CHECK_THROWS_AS(critical_time_step<L>(c, {}), gelmech::invalid_argument);
  CHECK_THROWS_WITH_AS(critical_time_step<L>(c, {{-0.5, 1.0}}),
                       "gelmech::contact::critical_time_step: radius = -0.5 must be finite and > 0",
                       gelmech::invalid_argument);
}

namespace {
/// A stiffening normal spring F = k delta^(3/2) (Hertz's exponent), written against contact/slots.hpp in this
/// test only: the critical time step must ask it for its tangent stiffness 1.5 k sqrt(delta) at the given overlap.
template <class Real>
struct power_normal {
  using real = Real;
  static constexpr std::size_t history_size = 0;
  static constexpr bool present = true;
  static constexpr bool lanes_supported = false;
  struct params {
    Real k;
  };
  struct coeffs {
    Real k;
  };
  static coeffs mix(const params& p) { return {p.k}; }
  static void apply(const coeffs& c, const pair_state<Real>& s, force_torque<Real>& out) noexcept {
    out.fn_elastic = c.k * s.delta * std::sqrt(s.delta);
  }
  static Real energy(const coeffs& c, Real delta) noexcept { return Real(0.4) * c.k * delta * delta * std::sqrt(delta); }
  static Real stiffness(const coeffs& c, Real delta) noexcept { return Real(1.5) * c.k * std::sqrt(delta); }
};
}  // namespace

TEST_CASE("contact::critical_time_step: asks the law, so a new normal piece gets its own time step") {
  using L = law<power_normal<double>>;
  static_assert(!L::lanes_supported);  // declared scalar: the kernel reports it (system::uses_lanes)
  const auto c = L::mix({{2.0}});
  // delta = 0.01: k_lin = 1.5 * 2 * 0.1 = 0.3, m_eff = 0.5 -> w = sqrt(0.6), dt_c = 2 / w.
  const auto r = critical_time_step<L>(c, {{0.5, 1.0}}, 0.25, 0.01);
  CHECK(r.mode == "normal");
  CHECK(r.omega_max == doctest::Approx(std::sqrt(0.6)).epsilon(1e-12));
  CHECK(r.dt_critical == doctest::Approx(2 / std::sqrt(0.6)).epsilon(1e-12));
  // At zero overlap a Hertz-like spring has no stiffness: say so instead of returning an infinite step.
  CHECK_THROWS_WITH_AS(critical_time_step<L>(c, {{0.5, 1.0}}),
                       "gelmech::contact::critical_time_step: overlap = 0 gives the normal stiffness 0.000000, which "
                       "must be > 0: give the largest overlap the scene reaches",
                       gelmech::invalid_argument);
  CHECK_THROWS_WITH_AS(critical_time_step<L>(c, {{0.5, 1.0}}, 0.25, -0.01),
                       "gelmech::contact::critical_time_step: overlap = -0.01 must be finite and >= 0",
                       gelmech::invalid_argument);
}

TEST_CASE("contact::law: answers the time step's questions from its pieces (distinct coefficients)") {
  using L = law<normal::hooke<double>, cohesion::constant<double>, damping::viscous<double>,
                tangential::cundall_strack<double>, rolling::epsd2<double>>;
  const auto c = L::mix({{1.3}, {0.005}, {0.7, 0.3}, {0.9, 0.5}, {0.4}});
  CHECK(L::normal_stiffness(c, 0.02) == 1.3);
  CHECK(L::tangential_stiffness(c) == 0.9);
  CHECK(L::damping(c).normal == 0.7);
  CHECK(L::damping(c).tangential == 0.3);
  pair_state<double> s{};
  s.r_eff = 0.3;
  // epsd2 in the seed convention: k_r = k_t (2 R_eff)^2, with k_t taken from the tangential piece
  CHECK(L::rolling_stiffness(c, s) == doctest::Approx(0.9 * 0.6 * 0.6).epsilon(1e-15));
  using F = law<normal::hooke<double>>;
  const auto cf = F::mix({{1.3}});
  CHECK(F::tangential_stiffness(cf) == 0.0);
  CHECK(F::rolling_stiffness(cf, s) == 0.0);
  CHECK(F::damping(cf).normal == 0.0);
  CHECK(F::damping(cf).tangential == 0.0);
}

TEST_CASE("contact::critical_time_step: the sliding mode's damping is gamma_t's, zeta = gamma_t m_eff w / (2 k_t)") {
  // gamma_n = 0.7 and gamma_t = 0.3 differ, so reading one for the other changes zeta. The sliding mode
  // (w^2 = 3.5 k_t/m_eff = 7) is stiffer than the normal one (w^2 = k_n/m_eff = 2) and decides.
  using L = law<normal::hooke<double>, cohesion::none<double>, damping::viscous<double>,
                tangential::cundall_strack<double>>;
  const auto c = L::mix({{1.0}, {}, {0.7, 0.3}, {1.0, 0.5}});
  const auto r = critical_time_step<L>(c, {{0.5, 1.0}});
  const double w = std::sqrt(7.0), zeta = 0.3 * 0.5 * w / 2;
  CHECK(r.mode == "tangential");
  CHECK(r.omega_max == doctest::Approx(w).epsilon(1e-12));
  CHECK(r.zeta == doctest::Approx(zeta).epsilon(1e-12));
  CHECK(r.dt_critical == doctest::Approx(2 / (w * (zeta + std::sqrt(1 + zeta * zeta)))).epsilon(1e-12));
}
