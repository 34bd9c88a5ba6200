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
