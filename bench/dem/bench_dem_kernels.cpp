// Microbenchmarks of the DEM kernels (Google Benchmark), BM_dem_<kernel>/<N>:
//   law_seed_lanes<W>/<pairs>  the seed law's lane form on the same contacts, W per call (4 in AVX builds; in
//                              baseline x86-64 builds lanes4_avx2, the kernel's run-time AVX2 copy);
//   law_<pieces>/<pairs>    contact::law::apply on prepared pair states, one piece combination at a time, with a
//                           hand-written loop beside the laws whose pieces it reproduces: equal times = the
//                           absent (`none`) pieces and the composition cost nothing;
//   neighbor_build/<N>      cell list + half list + transpose on a dense synthetic state;
//   system_step/<N>         one full step (seed law + Langevin) of the synthetic state;
//   integrate/<N>           one step of the same spheres spread to spacing 2 D (no contacts, no thermostat): the
//                           velocity-Verlet kicks and drift, the displacement check and the empty pair and gather
//                           passes, i.e. what a step costs beyond the contacts and the noise;
//   gel_step/<N>, gel_neighbor_build/<N>   the same on the gel state, with --gel=<data file> (gelmech-gel-prep).
// Synthetic state: a simple cubic lattice of unit spheres (spacing 1, jitter +-0.004 per coordinate), periodic in
// x and y: about half the lattice bonds overlap (by up to 0.008), z ~ 3 as in the gel.
#include <benchmark/benchmark.h>

#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

#include "gel_scene.hpp"

namespace {

namespace gm = gelmech;
namespace c = gelmech::contact;
using R = double;
using vec3 = c::vec3<R>;

// ---- contact laws on prepared pair states ------------------------------------------------------------------

using hooke = c::law<c::normal::hooke<R>>;
using hooke_explicit_none = c::law<c::normal::hooke<R>, c::cohesion::none<R>, c::damping::none<R>, c::tangential::none<R>,
                                   c::rolling::none<R>>;
// The defaults are the `none` pieces: a law that names them is the very same type, so it is the same code.
static_assert(std::is_same_v<hooke, hooke_explicit_none>);
static_assert(hooke::history_size == 0 && std::is_empty_v<c::cohesion::none<R>::coeffs>);
using hooke_cohesion = c::law<c::normal::hooke<R>, c::cohesion::constant<R>>;
using hooke_cohesion_damping = c::law<c::normal::hooke<R>, c::cohesion::constant<R>, c::damping::viscous<R>>;
using hooke_cohesion_damping_tangential =
    c::law<c::normal::hooke<R>, c::cohesion::constant<R>, c::damping::viscous<R>, c::tangential::cundall_strack<R>>;
using seed = c::seed_law<R>;  // + rolling
using lammps = c::lammps_law<R>;
static_assert(sizeof(hooke::coeffs) == sizeof(R));
static_assert(sizeof(hooke_cohesion_damping::coeffs) == 4 * sizeof(R));

template <class Law>
typename Law::params params_of() {
  const gelmech_bench::gel_parameters g;
  typename Law::params p{};
  p.normal.k_n = g.k_n;
  if constexpr (Law::cohesion_type::present) p.cohesion.F0 = g.F0;
  if constexpr (Law::damping_type::present) p.damping = {g.gamma_n, g.gamma_t};
  if constexpr (Law::tangential_type::present) p.tangential = {g.k_t, g.mu};
  if constexpr (std::is_same_v<Law, seed>) p.rolling.mu_r = g.mu_r;
  if constexpr (std::is_same_v<Law, lammps>) p = gelmech_bench::lammps_params(g);
  return p;
}

/// Contacts as in the gel: unit spheres, overlap in (0, 0.01), relative velocities and spins ~ 1e-3, and springs
/// of a few 1e-3 (mostly below the Coulomb and rolling caps).
struct pair_set {
  std::vector<c::pair_state<R>> states;
  std::vector<R> history0;
};

pair_set make_pairs(std::size_t m, std::size_t history_size, std::uint64_t seed_value = 42) {
  std::mt19937_64 rng(seed_value);
  std::normal_distribution<R> g(0, 1);
  std::uniform_real_distribution<R> u(0, 1);
  pair_set p;
  p.states.resize(m);
  for (auto& s : p.states) {
    vec3 n(g(rng), g(rng), g(rng));
    n.normalize();
    s.n = n;
    s.delta = 0.01 * u(rng);
    s.r = 1 - s.delta;
    s.rsq = s.r * s.r;
    s.radius_i = s.radius_j = 0.5;
    s.m_eff = 0.5;
    s.r_eff = s.radius_i * s.radius_j / (s.radius_i + s.radius_j);  // as the kernel caches it per entry
    s.v_rel = 1e-3 * vec3(g(rng), g(rng), g(rng));
    s.omega_i = 1e-3 * vec3(g(rng), g(rng), g(rng));
    s.omega_j = 1e-3 * vec3(g(rng), g(rng), g(rng));
    s.dt = 0.05;
  }
  p.history0.resize(m * history_size);
  for (auto& h : p.history0) h = 1e-3 * g(rng);
  return p;
}

template <class Law>
void BM_law(benchmark::State& st) {
  const auto m = static_cast<std::size_t>(st.range(0));
  const auto coeffs = Law::mix(params_of<Law>());
  const pair_set p = make_pairs(m, Law::history_size);
  std::vector<R> hist = p.history0;
  for (auto _ : st) {
    if constexpr (Law::history_size > 0) {  // the springs start from the same values in every iteration
      st.PauseTiming();
      std::memcpy(hist.data(), p.history0.data(), hist.size() * sizeof(R));
      st.ResumeTiming();
    }
    vec3 f = vec3::Zero(), t = vec3::Zero();
    for (std::size_t k = 0; k < m; ++k) {
      c::force_torque<R> out;
      Law::template apply<true>(coeffs, p.states[k], hist.data() + k * Law::history_size, out);
      f += out.force;
      t += out.torque_i;
    }
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(t);
    benchmark::ClobberMemory();
  }
  st.counters["pairs/s"] = benchmark::Counter(double(m) * double(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["history"] = double(Law::history_size);
}

#if GELMECH_HAS_LANES
/// A group of W prepared contacts, aligned for the widest pack: in a baseline x86-64 build GCC gives 32-byte packs
/// 16-byte alignment, while the AVX2 copy loads them with aligned 32-byte moves.
template <int W>
struct alignas(32) lane_group {
  c::lane_state<R, W> s;
};

/// One pass of the law's lane form over the prepared groups (always inlined: compiled for its caller's target).
template <class Law, int W>
GELMECH_ALWAYS_INLINE void law_lane_pass(const typename Law::coeffs& coeffs, const lane_group<W>* groups,
                                         std::size_t ngroups, R* hist, c::lanes::pack<R, W>& f,
                                         c::lanes::pack<R, W>& t) {
  for (std::size_t b = 0; b < ngroups; ++b) {
    R* hp[W];
    for (int l = 0; l < W; ++l) hp[l] = hist + (b * W + std::size_t(l)) * Law::history_size;
    c::lane_out<R, W> out;
    Law::template apply_lanes<W>(coeffs, groups[b].s, hp, out);
    f += out.force.x + out.force.y + out.force.z;
    t += out.torque_i.x + out.torque_i.y + out.torque_i.z;
  }
}
template <class Law, int W>
void law_lane_pass_default(const typename Law::coeffs& coeffs, const lane_group<W>* groups, std::size_t ngroups,
                           R* hist, c::lanes::pack<R, W>& f, c::lanes::pack<R, W>& t) {
  law_lane_pass<Law, W>(coeffs, groups, ngroups, hist, f, t);
}
#if GELMECH_LANE_DISPATCH
/// The same compiled for AVX2 (no FMA), as the DEM kernel's run-time AVX2 pair loop.
template <class Law, int W>
__attribute__((target("avx2"))) void law_lane_pass_avx2(const typename Law::coeffs& coeffs,
                                                        const lane_group<W>* groups, std::size_t ngroups,
                                                        R* hist, c::lanes::pack<R, W>& f, c::lanes::pack<R, W>& t) {
  law_lane_pass<Law, W>(coeffs, groups, ngroups, hist, f, t);
}
#endif

/// The same contacts through the law's lane form, W per call (what the DEM kernel's pair loop does); Avx2: the
/// AVX2 copy of a baseline build (skipped on a CPU without AVX2).
template <class Law, int W, bool Avx2 = false>
void BM_law_lanes(benchmark::State& st) {
  using P = c::lanes::pack<R, W>;
#if GELMECH_LANE_DISPATCH
  if (Avx2 && !__builtin_cpu_supports("avx2")) {
    st.SkipWithError("this CPU has no AVX2");
    return;
  }
#endif
  const auto m = static_cast<std::size_t>(st.range(0)) / W * W;
  const auto coeffs = Law::mix(params_of<Law>());
  const pair_set p = make_pairs(m, Law::history_size);
  std::vector<lane_group<W>> groups(m / W);  // (alignof 32: std::allocator uses aligned new)
  for (std::size_t b = 0; b < m / W; ++b) groups[b].s = c::to_lanes<R, W>(p.states.data() + b * W);
  std::vector<R> hist = p.history0;
  for (auto _ : st) {
    st.PauseTiming();
    std::memcpy(hist.data(), p.history0.data(), hist.size() * sizeof(R));
    st.ResumeTiming();
    P f{}, t{};
#if GELMECH_LANE_DISPATCH
    if constexpr (Avx2)
      law_lane_pass_avx2<Law, W>(coeffs, groups.data(), m / W, hist.data(), f, t);
    else
#endif
      law_lane_pass_default<Law, W>(coeffs, groups.data(), m / W, hist.data(), f, t);
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(t);
    benchmark::ClobberMemory();
  }
  st.counters["pairs/s"] = benchmark::Counter(double(m) * double(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["lanes"] = W;
}
#endif

/// Hand-written Hooke: out.force = k_n delta n, nothing else. The baseline of BM_dem_law_hooke.
void BM_handwritten_hooke(benchmark::State& st) {
  const auto m = static_cast<std::size_t>(st.range(0));
  const pair_set p = make_pairs(m, 0);
  const R k_n = 1;
  for (auto _ : st) {
    vec3 f = vec3::Zero(), t = vec3::Zero();
    for (std::size_t k = 0; k < m; ++k) {
      const auto& s = p.states[k];
      c::force_torque<R> out;
      out.fn_elastic = k_n * s.delta;
      out.force = out.fn_elastic * s.n;
      f += out.force;
      t += out.torque_i;
    }
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(t);
    benchmark::ClobberMemory();
  }
  st.counters["pairs/s"] = benchmark::Counter(double(m) * double(st.iterations()), benchmark::Counter::kIsRate);
}

/// Hand-written Hooke + F0 + viscous normal damping. The baseline of BM_dem_law_hooke_cohesion_damping.
void BM_handwritten_hooke_cohesion_damping(benchmark::State& st) {
  const auto m = static_cast<std::size_t>(st.range(0));
  const pair_set p = make_pairs(m, 0);
  const gelmech_bench::gel_parameters g;
  const R k_n = g.k_n, F0 = g.F0, gamma_n = g.gamma_n;
  for (auto _ : st) {
    vec3 f = vec3::Zero(), t = vec3::Zero();
    for (std::size_t k = 0; k < m; ++k) {
      const auto& s = p.states[k];
      c::force_torque<R> out;
      out.fn_elastic = k_n * s.delta;
      out.fn_cohesion = -F0;
      out.fn_damping = -gamma_n * s.m_eff * s.v_rel.dot(s.n);
      out.force = out.fn_total() * s.n;
      f += out.force;
      t += out.torque_i;
    }
    benchmark::DoNotOptimize(f);
    benchmark::DoNotOptimize(t);
    benchmark::ClobberMemory();
  }
  st.counters["pairs/s"] = benchmark::Counter(double(m) * double(st.iterations()), benchmark::Counter::kIsRate);
}

// ---- neighbour list and full steps ------------------------------------------------------------------------

gelmech_bench::scene lattice(int nx, int ny, int nz, std::uint64_t seed_value = 7) {
  std::mt19937_64 rng(seed_value);
  std::uniform_real_distribution<R> u(-0.004, 0.004);
  gelmech_bench::scene s;
  const R m = gm::io::lammps_sphere_mass(gelmech_bench::unit_density(), R(0.5));
  std::int64_t id = 1;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        s.particles.add(id++, {R(i) + R(0.5) + u(rng), R(j) + R(0.5) + u(rng), R(k) + u(rng)}, R(0.5), m);
  s.box = gm::dem::box<R>{{0, 0, -1}, {R(nx), R(ny), R(nz)}, {true, true, false}};
  return s;
}

gelmech_bench::scene lattice_of_size(std::size_t n) {
  if (n == 4096) return lattice(16, 16, 16);
  return lattice(32, 32, int(n / 1024));
}

std::shared_ptr<gelmech_bench::scene> gel_state;  // --gel=<file>

void neighbor_build(benchmark::State& st, const gelmech_bench::scene& s) {
  gm::dem::neighbor_list<R> nl;
  const gelmech_bench::gel_parameters g;
  for (auto _ : st) {
    nl.build(s.particles, s.box, g.skin);
    benchmark::DoNotOptimize(nl.partner.data());
  }
  st.counters["particles/s"] =
      benchmark::Counter(double(s.particles.size()) * double(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["entries/particle"] = double(nl.entries()) / double(s.particles.size());
  st.counters["threads"] = gm::dem::detail::max_threads();
}

void system_step(benchmark::State& st, const gelmech_bench::scene& s, bool walls_move) {
  gelmech_bench::gel_parameters g;
  using S = gm::dem::system<seed, gelmech_bench::thermostat>;
  S sys(s.particles, s.box, gelmech_bench::seed_params(g), gelmech_bench::make_settings(g, 0),
        gelmech_bench::make_thermostat(g));
  if (walls_move) {
    sys.set_group_velocity(1, {0, 0, g.V0});
    sys.set_group_velocity(2, {0, 0, -g.V0});
  }
  const std::size_t b0 = sys.rebuilds();
  for (auto _ : st) sys.step();
  st.counters["particle-steps/s"] =
      benchmark::Counter(double(s.particles.size()) * double(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["z"] = gelmech_bench::mean_coordination(sys);
  st.counters["rebuilds/step"] = double(sys.rebuilds() - b0) / double(st.iterations());
  st.counters["threads"] = gm::dem::detail::max_threads();
}

/// The lattice with spacing 2 D (no overlaps, neighbour rows empty at skin 0.1), small random velocities.
gelmech_bench::scene dilute_lattice_of_size(std::size_t n) {
  auto s = lattice_of_size(n);
  std::mt19937_64 rng(11);
  std::normal_distribution<R> g(0, 1e-3);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      s.particles.x[3 * i + k] *= 2;
      s.particles.v[3 * i + k] = g(rng);
    }
  }
  for (int k = 0; k < 3; ++k) s.box.hi[k] = s.box.lo[k] + 2 * s.box.length(k);
  return s;
}

void BM_integrate(benchmark::State& st) {
  const auto s = dilute_lattice_of_size(std::size_t(st.range(0)));
  gelmech_bench::gel_parameters g;
  gm::dem::system<seed> sys(s.particles, s.box, gelmech_bench::seed_params(g), gelmech_bench::make_settings(g, 0));
  const std::size_t b0 = sys.rebuilds();
  for (auto _ : st) sys.step();
  st.counters["particle-steps/s"] =
      benchmark::Counter(double(s.particles.size()) * double(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["entries/particle"] = double(sys.neighbors().entries()) / double(s.particles.size());
  st.counters["rebuilds/step"] = double(sys.rebuilds() - b0) / double(st.iterations());
  st.counters["threads"] = gm::dem::detail::max_threads();
}

void BM_neighbor_build(benchmark::State& st) { neighbor_build(st, lattice_of_size(std::size_t(st.range(0)))); }
void BM_system_step(benchmark::State& st) { system_step(st, lattice_of_size(std::size_t(st.range(0))), false); }

}  // namespace

#define GELMECH_LAW_BENCH(name, Law) \
  BENCHMARK_TEMPLATE(BM_law, Law)->Name("BM_dem_law_" name)->Arg(4096)->Arg(65536)->Unit(benchmark::kMicrosecond)
GELMECH_LAW_BENCH("hooke", hooke);
GELMECH_LAW_BENCH("hooke_explicit_none", hooke_explicit_none);
BENCHMARK(BM_handwritten_hooke)->Name("BM_dem_law_handwritten_hooke")->Arg(4096)->Arg(65536)->Unit(benchmark::kMicrosecond);
GELMECH_LAW_BENCH("hooke_cohesion", hooke_cohesion);
GELMECH_LAW_BENCH("hooke_cohesion_damping", hooke_cohesion_damping);
BENCHMARK(BM_handwritten_hooke_cohesion_damping)
    ->Name("BM_dem_law_handwritten_hooke_cohesion_damping")->Arg(4096)->Arg(65536)->Unit(benchmark::kMicrosecond);
GELMECH_LAW_BENCH("hooke_cohesion_damping_tangential", hooke_cohesion_damping_tangential);
GELMECH_LAW_BENCH("seed", seed);
GELMECH_LAW_BENCH("lammps", lammps);
#if GELMECH_HAS_LANES
BENCHMARK_TEMPLATE(BM_law_lanes, seed, 2)->Name("BM_dem_law_seed_lanes2")->Arg(4096)->Arg(65536)->Unit(benchmark::kMicrosecond);
#if defined(__AVX__)
BENCHMARK_TEMPLATE(BM_law_lanes, seed, 4)->Name("BM_dem_law_seed_lanes4")->Arg(4096)->Arg(65536)->Unit(benchmark::kMicrosecond);
#elif GELMECH_LANE_DISPATCH
BENCHMARK_TEMPLATE(BM_law_lanes, seed, 4, true)->Name("BM_dem_law_seed_lanes4_avx2")->Arg(4096)->Arg(65536)->Unit(benchmark::kMicrosecond);
#endif
#endif
BENCHMARK(BM_neighbor_build)->Name("BM_dem_neighbor_build")->Arg(4096)->Arg(20480)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_system_step)->Name("BM_dem_system_step")->Arg(4096)->Arg(20480)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_integrate)->Name("BM_dem_integrate")->Arg(4096)->Arg(20480)->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  // --gel=<data file>: also benchmark the gel state (neighbour build and full steps with the walls moving)
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--gel=", 0) == 0) {
      gel_state = std::make_shared<gelmech_bench::scene>(gelmech_bench::load(a.substr(6)));
    } else {
      args.push_back(argv[i]);
    }
  }
  if (gel_state) {
    const auto n = static_cast<long>(gel_state->particles.size());
    benchmark::RegisterBenchmark("BM_dem_gel_neighbor_build", [](benchmark::State& st) { neighbor_build(st, *gel_state); })
        ->Arg(n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_dem_gel_step", [](benchmark::State& st) { system_step(st, *gel_state, true); })
        ->Arg(n)->Unit(benchmark::kMillisecond);
  }
  int nargs = static_cast<int>(args.size());
  benchmark::Initialize(&nargs, args.data());
  if (benchmark::ReportUnrecognizedArguments(nargs, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
