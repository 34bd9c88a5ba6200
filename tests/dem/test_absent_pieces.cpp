// dem: a piece absent at compile time and the same piece present with a zero coefficient give the same trajectory
// (issue 10 §4, "model only what a scene requires"): a scene without rolling resistance may compile the law
// without it (no rolling history, no rolling code; bench/dem/bench_dem_pieces.cpp measures what that saves) and
// get what the full law gives at mu_r = 0. Likewise without friction at mu = mu_r = 0.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <array>
#include <memory>
#include <type_traits>

#include "dem/scenes.hpp"

using namespace gelmech;
using gelmech_test::periodic_box;
using gelmech_test::random_gas;

namespace {

using R = double;
using seed_l = contact::seed_law<R>;
using no_rolling_l = contact::law<contact::normal::hooke<R>, contact::cohesion::constant<R>, contact::damping::viscous<R>,
                                  contact::tangential::cundall_strack<R, contact::seed_convention>>;
using frictionless_l = contact::law<contact::normal::hooke<R>, contact::cohesion::constant<R>, contact::damping::viscous<R>>;
using thermo = dem::langevin<R>;

// The premise, compiled: the absent piece's history is not stored (per contact and in a checkpoint record).
static_assert(dem::system<seed_l, thermo>::history_size == 6);
static_assert(dem::system<no_rolling_l, thermo>::history_size == 3);
static_assert(dem::system<frictionless_l, thermo>::history_size == 0);
static_assert(sizeof(dem::system<no_rolling_l, thermo>::contact_record) ==
              sizeof(dem::system<seed_l, thermo>::contact_record) - 3 * sizeof(R));
static_assert(std::tuple_size_v<decltype(dem::system<frictionless_l, thermo>::contact_record::history)> == 0);
// (Its record is still 24 bytes, not the 16 of the two ids: the two empty std::array members take a byte each.)
static_assert(sizeof(dem::system<frictionless_l, thermo>::contact_record) <= 3 * sizeof(std::int64_t));
// ... and the protocol's law without rolling is this type.
static_assert(std::is_same_v<typename no_rolling_l::rolling_type, contact::rolling::none<R>>);

// The lanes test's scene: a Brownian gas with attraction at a high noise, so contacts form, slide, roll to their
// caps and open again, in the bulk and through the periodic boundary, across rebuilds and spatial sorts.
template <class Law>
std::unique_ptr<dem::system<Law, thermo>> run(const typename Law::params& p, std::size_t steps = 2000) {
  const double L = 10.0, H = 10.0;
  const auto ps = random_gas<R>(300, L, H, 8, 0.05);
  const thermo th({(0.6 * 0.02) * (0.6 * 0.02), 50.0, true, 99});
  dem::settings<R> st;
  st.dt = 0.05;
  st.skin = 0.2;
  st.sort_every = 3;
  auto sys = std::make_unique<dem::system<Law, thermo>>(ps, periodic_box(L, H), p, st, th);
  sys->run(steps);
  return sys;
}

using gelmech_test::check_same_trajectory;

}  // namespace

TEST_CASE("dem::pieces: the seed law at mu_r = 0 gives the trajectory of the law without rolling") {
  seed_l::params full{{1.0}, {0.005}, {0.5, 0.3}, {1.0, 0.5}, {0.0}};
  no_rolling_l::params none{{1.0}, {0.005}, {0.5, 0.3}, {1.0, 0.5}};
  const auto a = run<seed_l>(full);
  const auto b = run<no_rolling_l>(none);
  const auto ra = a->contact_records();
  REQUIRE(ra.size() > 100);  // a scene with contacts
  check_same_trajectory(*a, *b);
  // The rolling spring of mu_r = 0 is capped to zero at every step (its history rotates and grows by k_r dt w_roll,
  // then the cap m_crit = mu_r lever F_n = 0 scales it back to zero): it stores nothing but zeros.
  double most = 0;
  for (const auto& r : ra)
    for (std::size_t h = 3; h < 6; ++h) most = std::max(most, std::abs(r.history[h]));
  CHECK(most == 0.0);
  // The tangential springs are the same, value for value.
  const auto rb = b->contact_records();
  REQUIRE(ra.size() == rb.size());
  bool same = true;
  for (std::size_t k = 0; k < ra.size(); ++k)
    for (std::size_t h = 0; h < 3; ++h) same = same && ra[k].history[h] == rb[k].history[h];
  CHECK(same);
  // And the comparison can tell: at the seed's mu_r = 0.5 the trajectory differs.
  full.rolling.mu_r = 0.5;
  const auto c = run<seed_l>(full);
  CHECK(c->state().omega != b->state().omega);
}

TEST_CASE("dem::pieces: the seed law at mu = mu_r = 0 gives the trajectory of the frictionless law") {
  // gamma_t > 0: at mu = 0 the spring is rewritten to -gamma_t m_eff v_t / k_t every step (the capped force is
  // zero), so the friction piece's history is not zero, but its force and torques are.
  seed_l::params full{{1.0}, {0.005}, {0.5, 0.3}, {1.0, 0.0}, {0.0}};
  frictionless_l::params none{{1.0}, {0.005}, {0.5, 0.3}};
  const auto a = run<seed_l>(full);
  const auto b = run<frictionless_l>(none);
  REQUIRE(a->contact_records().size() > 100);
  check_same_trajectory(*a, *b);
  full.tangential.mu = 0.5;
  const auto c = run<seed_l>(full);
  CHECK(c->state().x != b->state().x);
}
