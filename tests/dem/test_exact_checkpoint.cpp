// dem::system::exact_checkpoint() / restore_exactly(): a run interrupted anywhere and continued from its exact state
// is the uninterrupted run bit for bit (positions, velocities, spins, forces, torques, contact histories) in the
// three conventions (seed law with its lane loop, LIGGGHTS' stale histories, LAMMPS' two-sided periodic
// histories), with a Brownian thermostat, a moving wall, spatial sorting and rebuilds after the interruption, and
// at another thread count; the engines' restore() (a setup evaluation) is not, which shows the comparison can fail.
// A state restored under another skin is refused.
#include <doctest/doctest.h>

#include <cstdint>
#include <memory>

#include "dem/scenes.hpp"

using namespace gelmech;

namespace {

template <class L>
typename L::params distinct_params() {
  typename L::params lp{};
  lp.normal.k_n = 1.1;
  if constexpr (L::cohesion_type::present) lp.cohesion.F0 = 0.004;
  lp.damping.gamma_n = 0.45;
  lp.damping.gamma_t = 0.2;
  lp.tangential.k_t = 0.7;
  lp.tangential.mu = 0.55;
  if constexpr (std::is_same_v<typename L::rolling_type, contact::rolling::sds<double, contact::lammps_convention>>) {
    lp.rolling.k_R = 0.35;
    lp.rolling.mu_R = 0.25;
  } else {
    lp.rolling.mu_r = 0.3;
  }
  return lp;
}

// 48 spheres between two wall layers in a periodic 5 x 5 box; the top layer closes at constant speed, so the gas is
// squeezed into contacts that last (the attraction) while the list is rebuilt and sorted every second build.
dem::particles<double> squeezed_gas() {
  auto ps = gelmech_test::random_gas<double>(48, 5.0, 6.0, 4242, 0.3);
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.group[i] == 2) ps.mode[i] = dem::motion::prescribed;
  return ps;
}

template <class L>
using sys_t = dem::system<L, dem::langevin<double>>;

template <class L>
std::unique_ptr<sys_t<L>> make_system(const dem::particles<double>& ps, int threads, double skin = 0.08) {
  dem::settings<double> st = gelmech_test::run_settings(0.02, skin);
  st.sort_every = 2;
  st.threads = threads;
  st.parallel_threshold = 1;
  auto s = std::make_unique<sys_t<L>>(ps, gelmech_test::periodic_box(5.0, 6.0), distinct_params<L>(), st,
                                      dem::langevin<double>({2e-3, 6.0, true, 77}));
  return s;
}

}  // namespace

TEST_CASE_TEMPLATE("dem::system: restore_exactly continues the uninterrupted run bit for bit", L,
                   contact::seed_law<double>, contact::liggghts_law<double>, contact::lammps_law<double>) {
  const auto ps = squeezed_gas();
  auto ref = make_system<L>(ps, 1);
  ref->set_group_velocity(2, {0, 0, -0.01});
  auto cut = make_system<L>(ps, 1);
  cut->set_group_velocity(2, {0, 0, -0.01});
  cut->run(700);
  ref->run(700);
  const auto saved = cut->exact_checkpoint();
  const std::size_t builds_at_cut = cut->rebuilds();
  CHECK(!(saved.x_build == saved.state.x));  // interrupted between two builds, not at one
  std::size_t contacts = 0;
  for (auto a : saved.active) contacts += a != 0;
  CHECK(contacts > 10);  // measured 17-20 open contacts (and stale ones) at the cut

  for (int threads : {1, 2}) {
    CAPTURE(threads);
    auto resumed = make_system<L>(saved.state, threads);
    resumed->restore_exactly(saved);
    // before any step, the contacts report the forces of the interrupted run's last evaluation
    std::vector<double> fa, fb;
    auto forces_of = [](const auto& s, std::vector<double>& out) {
      s.for_each_contact([&](std::size_t, std::size_t, const auto&, const auto& f, const double*) {
        for (int d = 0; d < 3; ++d) out.push_back(f[d]);
      });
    };
    forces_of(*cut, fa);
    forces_of(*resumed, fb);
    CHECK(fa.size() > 30);
    CHECK(fa == fb);
    resumed->run(600);
    if (threads == 1) ref->run(600);
    CHECK(ref->rebuilds() > builds_at_cut + 2);  // the continuation rebuilds and sorts
    CHECK(resumed->rebuilds() == ref->rebuilds());
    gelmech_test::check_same_trajectory(*ref, *resumed);
    const auto a = ref->contact_records(), b = resumed->contact_records();
    REQUIRE(a.size() == b.size());
    bool same = true;
    for (std::size_t k = 0; k < a.size(); ++k)
      same = same && a[k].id_i == b[k].id_i && a[k].id_j == b[k].id_j && a[k].history == b[k].history;
    CHECK(same);
  }
  // the engines' restore (a setup evaluation from the contact records) is close to, not equal to, the same run
  {
    auto setup = make_system<L>(saved.state, 1);
    setup->restore(saved.step, cut->contact_records());
    setup->run(600);
    CHECK(!(setup->state().x == ref->state().x));
  }
  // a state is its list's: under another skin the rebuilt list differs and is refused
  {
    auto other = make_system<L>(saved.state, 1, 0.12);
    CHECK_THROWS_WITH_AS(other->restore_exactly(saved), doctest::Contains("neighbour list rebuilt"),
                         gelmech::runtime_error);
  }
  // and a state of other particles names what it needs
  {
    auto other = make_system<L>(ps, 1);
    REQUIRE(!(other->state().id == saved.state.id));  // the sorts reordered the particles
    CHECK_THROWS_WITH_AS(other->restore_exactly(saved), doctest::Contains("construct it from s.state"),
                         gelmech::invalid_argument);
    auto bad = saved;
    bad.x_build.pop_back();
    auto same = make_system<L>(saved.state, 1);
    CHECK_THROWS_WITH_AS(same->restore_exactly(bad), doctest::Contains("x_build.size()"), gelmech::invalid_argument);
  }
}
