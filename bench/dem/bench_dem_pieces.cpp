// What each piece of a scene's model costs in the DEM kernel (issue 10 §4, "model only what a scene requires";
// docs/performance.md): ns per particle-step of dem::system on the same gel state for a ladder of contact laws,
// each adding one piece, and of thermostats, each adding one, BM_dem_pieces_<rung>/<N>:
//   hooke                        normal Hooke only                                 (no thermostat: dem::no_thermostat)
//   hooke_damping                + viscous damping (gamma_n)
//   hooke_damping_F0             + constant cohesion F0
//   hooke_damping_F0_friction    + Cundall-Strack (k_t, mu; gamma_t): the protocol's law without rolling
//   seed                         + epsd2 rolling (mu_r): contact::seed_law, the protocol's law
//   seed_mu_r0                   the seed law with mu_r = 0: rolling present, coefficient zero (cf. _friction)
//   seed_mu0_mu_r0               mu = mu_r = 0: friction and rolling present, zero (cf. hooke_damping_F0)
//   seed_gamma_t0                gamma_t = 0, the protocol's choice (tangential damping present, zero)
//   seed_drag                    + dem::drag (the thermostat of non-Brownian scenes and their holds)
//   seed_langevin_kT0            + dem::langevin at kT = 0 (the holds of Brownian scenes: drag, no noise drawn)
//   seed_langevin                + dem::langevin at the seed's kT (Philox noise): the full seed model, bench_dem_gel's
//   protocol_hold                the protocol's hold of a Brownian scene: gamma_t = 0, langevin at kT = 0, damp 10
// Every iteration copies one prepared system (untimed) and runs steps_per_iteration (10) steps of it with the walls
// closing at +-V0, so every rung runs the same state with the same contacts, whatever its law does to the state:
// without cohesion the gel's contacts (overlap F0/k_n) spring open within a collision time, t_c ~ 2 t ~ 40 steps
// (at 100 steps per iteration Hooke alone ended at z = 0.1 from 3.0; at 10 steps every rung ends within 0.2 % of
// the start's z, counter z_end). No rung rebuilds its neighbour list within the 10 steps (counter rebuilds/step):
// the numbers are the pair loop, the thermostat and the integration.
// The gel state: --gel=<LAMMPS data file> of gelmech-gel-prep, e.g. -N 3000 -L 15 (docs/performance.md).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "gel_scene.hpp"

namespace {

namespace gm = gelmech;
namespace c = gelmech::contact;
namespace dem = gelmech::dem;
using R = double;

// ---- the laws of the ladder ------------------------------------------------------------------------------------

using hooke = c::law<c::normal::hooke<R>>;
using hooke_damping = c::law<c::normal::hooke<R>, c::cohesion::none<R>, c::damping::viscous<R>>;
using hooke_damping_F0 = c::law<c::normal::hooke<R>, c::cohesion::constant<R>, c::damping::viscous<R>>;
using hooke_damping_F0_friction = c::law<c::normal::hooke<R>, c::cohesion::constant<R>, c::damping::viscous<R>,
                                         c::tangential::cundall_strack<R, c::seed_convention>>;
using seed = c::seed_law<R>;
// The last rung is the seed law itself, and the rung before it the seed law without its rolling piece.
static_assert(std::is_same_v<seed, c::law<c::normal::hooke<R>, c::cohesion::constant<R>, c::damping::viscous<R>,
                                          c::tangential::cundall_strack<R, c::seed_convention>,
                                          c::rolling::epsd2<R, c::seed_convention>>>);

// The premise of each rung, compiled: an absent piece stores no history per contact and no coefficients, and no
// thermostat is an empty type (the kernel compiles no thermostat code for it: `if constexpr (present)`).
template <class Law, class Th = dem::no_thermostat>
using sys_t = dem::system<Law, Th>;
static_assert(sys_t<hooke>::history_size == 0 && sys_t<hooke_damping>::history_size == 0 &&
              sys_t<hooke_damping_F0>::history_size == 0);
static_assert(sys_t<hooke_damping_F0_friction>::history_size == 3 && sys_t<seed>::history_size == 6);
static_assert(sizeof(hooke::coeffs) == 1 * sizeof(R) && sizeof(hooke_damping::coeffs) == 3 * sizeof(R) &&
              sizeof(hooke_damping_F0::coeffs) == 4 * sizeof(R) &&
              sizeof(hooke_damping_F0_friction::coeffs) == 6 * sizeof(R) && sizeof(seed::coeffs) == 8 * sizeof(R));
static_assert(std::is_empty_v<dem::no_thermostat> && !dem::no_thermostat::present);
// Every rung runs the lane form of the pair loop (no rung is slower for having fallen back to one contact per call).
static_assert(!GELMECH_HAS_LANES || (sys_t<hooke>::uses_lanes && sys_t<hooke_damping>::uses_lanes &&
                                     sys_t<hooke_damping_F0>::uses_lanes &&
                                     sys_t<hooke_damping_F0_friction>::uses_lanes && sys_t<seed>::uses_lanes));

/// The gel's coefficients (gel_scene.hpp) for the pieces a law has, with the knobs the "present but zero" rungs
/// turn to zero.
struct knobs {
  R mu = -1, mu_r = -1, gamma_t = -1;  // < 0: the gel's value
};
template <class Law>
typename Law::params params_of(const gelmech_bench::gel_parameters& g, knobs k = {}) {
  typename Law::params p{};
  p.normal.k_n = g.k_n;
  if constexpr (Law::cohesion_type::present) p.cohesion.F0 = g.F0;
  if constexpr (Law::damping_type::present) p.damping = {g.gamma_n, k.gamma_t >= 0 ? k.gamma_t : g.gamma_t};
  if constexpr (Law::tangential_type::present) p.tangential = {g.k_t, k.mu >= 0 ? k.mu : g.mu};
  if constexpr (Law::rolling_type::present) p.rolling.mu_r = k.mu_r >= 0 ? k.mu_r : g.mu_r;
  return p;
}

// ---- the benchmark ---------------------------------------------------------------------------------------------

std::shared_ptr<gelmech_bench::scene> gel_state;  // --gel=<file>
std::size_t steps_per_iteration = 10;             // --steps=<n>
double wall_speed = 0;                            // the walls' speed in the data file

template <class Law, class Thermostat>
void BM_pieces(benchmark::State& st, typename Law::params lp, Thermostat th, bool noise) {
  const gelmech_bench::scene& s = *gel_state;
  gelmech_bench::gel_parameters g;
  using S = dem::system<Law, Thermostat>;
  S proto(s.particles, s.box, lp, gelmech_bench::make_settings(g, 0), th);
  proto.set_group_velocity(1, {0, 0, wall_speed});
  proto.set_group_velocity(2, {0, 0, -wall_speed});
  const double n = double(s.particles.size());
  std::size_t contacts = 0;
  for (int z : proto.contact_numbers()) contacts += std::size_t(z);
  std::unique_ptr<S> sys;
  std::size_t rebuilds = 0;
  for (auto _ : st) {
    st.PauseTiming();
    sys = std::make_unique<S>(proto);  // the same state every iteration (the copy and the old one's release untimed)
    st.ResumeTiming();
    sys->run(steps_per_iteration);
    st.PauseTiming();
    rebuilds += sys->rebuilds() - proto.rebuilds();
    st.ResumeTiming();
  }
  const double psteps = n * double(steps_per_iteration) * double(st.iterations());
  st.counters["particle-steps/s"] = benchmark::Counter(psteps, benchmark::Counter::kIsRate);
  st.counters["s/particle-step"] =
      benchmark::Counter(psteps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  st.counters["contacts/particle"] = double(contacts) / 2 / n;  // at the start of every iteration
  st.counters["z"] = gelmech_bench::mean_coordination(proto);   // free particles' mean coordination, walls included
  st.counters["z_end"] = sys ? gelmech_bench::mean_coordination(*sys) : 0.0;
  st.counters["history"] = double(Law::history_size);            // Reals per list entry
  st.counters["lanes"] = proto.lanes_in_use();
  st.counters["noise"] = noise ? 1 : 0;                          // Philox draws per free particle and step
  st.counters["rebuilds/step"] = double(rebuilds) / (double(steps_per_iteration) * double(st.iterations()));
  st.counters["threads"] = gm::dem::detail::max_threads();
}

template <class Law, class Thermostat>
void add(const std::string& rung, typename Law::params lp, Thermostat th, bool noise = false) {
  benchmark::RegisterBenchmark(("BM_dem_pieces_" + rung).c_str(),
                               [lp, th, noise](benchmark::State& st) { BM_pieces<Law, Thermostat>(st, lp, th, noise); })
      ->Arg(static_cast<long>(gel_state->particles.size()))
      ->Unit(benchmark::kMillisecond);
}

void register_all() {
  const gelmech_bench::gel_parameters g;
  const dem::no_thermostat none;
  add<hooke>("hooke", params_of<hooke>(g), none);
  add<hooke_damping>("hooke_damping", params_of<hooke_damping>(g), none);
  add<hooke_damping_F0>("hooke_damping_F0", params_of<hooke_damping_F0>(g), none);
  add<hooke_damping_F0_friction>("hooke_damping_F0_friction", params_of<hooke_damping_F0_friction>(g), none);
  add<seed>("seed", params_of<seed>(g), none);
  add<seed>("seed_mu_r0", params_of<seed>(g, {-1, 0, -1}), none);
  add<seed>("seed_mu0_mu_r0", params_of<seed>(g, {0, 0, -1}), none);
  add<seed>("seed_gamma_t0", params_of<seed>(g, {-1, -1, 0}), none);
  add<seed>("seed_drag", params_of<seed>(g), dem::drag<R>({g.damp, true}));
  add<seed>("seed_langevin_kT0", params_of<seed>(g), dem::langevin<R>({0.0, g.damp, true, g.seed}));
  add<seed>("seed_langevin", params_of<seed>(g), gelmech_bench::make_thermostat(g), true);
  // the protocol's defaults: gamma_t = 0 (consolidation.hpp law_params), test_damp = 10 (scene.hpp)
  add<seed>("protocol_hold", params_of<seed>(g, {-1, -1, 0}), dem::langevin<R>({0.0, 10.0, true, g.seed}));
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--gel=", 0) == 0) {
      gel_state = std::make_shared<gelmech_bench::scene>(gelmech_bench::load(a.substr(6)));
    } else if (a.rfind("--steps=", 0) == 0) {
      steps_per_iteration = std::stoul(a.substr(8));
    } else {
      args.push_back(argv[i]);
    }
  }
  if (!gel_state) {
    std::fprintf(stderr,
                 "bench_dem_pieces: needs --gel=<data file> [--steps=<steps per iteration, 10>], a gel state of "
                 "gelmech-gel-prep, e.g.\n  build/bench/dem/gelmech-gel-prep -N 3000 -L 15 --threads 1 -o "
                 "build/bench/dem/data/n3000.data\n");
    return 1;
  }
  for (std::size_t i = 0; i < gel_state->particles.size() && wall_speed == 0; ++i)
    if (gel_state->particles.group[i] == 1) wall_speed = gel_state->particles.v[3 * i + 2];
  register_all();
  int nargs = static_cast<int>(args.size());
  benchmark::Initialize(&nargs, args.data());
  if (benchmark::ReportUnrecognizedArguments(nargs, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
