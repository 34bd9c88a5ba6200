// The DEM kernel: velocity Verlet with rotation (LAMMPS/LIGGGHTS `nve/sphere`, I = 0.4 m R^2) for spheres that
// interact through a compile-time contact law, with a Verlet neighbour list, contact history carried across
// rebuilds, periodic x-y, particle walls (frozen or prescribed-velocity particles), compile-time force terms
// (gravity, a thermostat, user fields: dem/force_terms.hpp) and OpenMP. Every loop is over rows or particles that are independent, and each particle's force is
// summed in a fixed order (its own row, then its transposed row), so results are bitwise the same at any thread
// count. No allocation per step (only at neighbour rebuilds).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "gelmech/contact/lanes.hpp"
#include "gelmech/contact/law.hpp"
#include "gelmech/contact/time_step.hpp"
#include "gelmech/contact/type_table.hpp"
#include "gelmech/core/assert.hpp"
#include "gelmech/core/error.hpp"
#include "gelmech/dem/box.hpp"
#include "gelmech/dem/detail/omp.hpp"
#include "gelmech/dem/force_terms.hpp"
#include "gelmech/dem/langevin.hpp"
#include "gelmech/dem/neighbor_list.hpp"
#include "gelmech/dem/particles.hpp"

// Run-time choice of 32-byte lanes (AVX2) in builds for baseline x86-64 (GCC/Clang): the pair loop is compiled
// twice, for the baseline and for AVX2 (without FMA), and system picks by CPU. Off when the target has AVX
// already (its lane_width is 32 bytes), when GELMECH_CONTACT_LANES fixes the width, or with
// GELMECH_NO_LANE_DISPATCH.
#if GELMECH_HAS_LANES && (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && !defined(__AVX__) && \
    !defined(GELMECH_CONTACT_LANES) && !defined(GELMECH_NO_LANE_DISPATCH)
#define GELMECH_LANE_DISPATCH 1
#else
#define GELMECH_LANE_DISPATCH 0
#endif

// The lane pair loop handles 32-byte packs in baseline builds (the AVX2 loop chosen at run time): GCC's -Wpsabi
// notes how such packs would be passed without AVX; they never cross a call (all lane code is always inlined).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace gelmech::dem {

/// Whether pairs of two wall particles (frozen or prescribed) are evaluated: they move no particle, but the
/// engines compute them, so the forces reported on overlapping wall particles include them.
enum class wall_pairs {
  convention,  ///< as the law's convention says (its `wall_pair_forces`: the engines' yes, the seed's no)
  skip,        ///< never (the cheaper choice when wall particles' forces are not read individually)
  compute,     ///< always
};

/// Run settings. Units: reduced (D, m, k_n) or any consistent system.
/// The most OpenMP threads a system accepts (far above any node; a thread count beyond it is a mistake, and
/// libgomp's per-thread stacks would exhaust memory long before).
inline constexpr int thread_limit = 1024;

template <class Real>
struct settings {
  Real dt = 0;                       ///< time step [t]; must not exceed max_dt_fraction x the critical step
  Real skin = Real(0.1);             ///< neighbour skin [D]; lists are rebuilt when a particle moved > skin/2
  std::array<Real, 3> gravity{};     ///< acceleration on free particles [D/t^2] (the system's first force term)
  int sort_every = 0;                ///< spatially sort the particle arrays every this many rebuilds (0: never).
                                     ///< Sorting reorders state(): look particles up with index_of(id).
  Real max_dt_fraction = Real(0.5);  ///< allowed dt / critical dt (z contacts raise the top frequency ~sqrt(z/2))
  int threads = 0;                   ///< OpenMP threads (0: the OpenMP default, e.g. OMP_NUM_THREADS), <= thread_limit
  std::size_t parallel_threshold = 4096;  ///< fewer particles than this run serially (fork/join would dominate)
  bool contact_lanes = true;  ///< evaluate lane_width contacts per law call when the law has a lane form (bitwise
                              ///< the same results; false: one contact per call, e.g. to measure the difference)
  bool lane_dispatch = true;  ///< in baseline x86-64 builds, use 32-byte lanes (AVX2) on CPUs that have them
                              ///< (bitwise the same results; see system::lanes_in_use())
  /// LIGGGHTS' `neigh_modify contact_distance_factor` (laws in its convention only; 1 = LIGGGHTS' default): an
  /// open pair's history is zeroed while the pair is closer than this times R_i + R_j, kept (stale) beyond, and a
  /// rebuild carries it for pairs within that distance (contact::liggghts_convention::stale_history).
  Real contact_distance_factor = Real(1);
  /// The overlap at which the time-step guard linearises the normal force [D]: any for a Hookean law; for a
  /// stiffening one (Hertz) the largest overlap the scene reaches (0 there is refused: zero stiffness).
  Real time_step_overlap = Real(0);
  /// Forces between two wall particles (frozen or prescribed): see dem::wall_pairs.
  dem::wall_pairs wall_pairs = dem::wall_pairs::convention;
};

/// Post-force hook that does nothing (the default of step()).
struct no_extra_forces {
  template <class System>
  void operator()(System&) const noexcept {}
};

/// Tag of system's constructor from mixed coefficients (system(premixed, particles, box, coeffs, settings)).
struct premixed_t {
  explicit premixed_t() = default;
};
inline constexpr premixed_t premixed{};
/// Tag of system's constructor from per-type-pair coefficients (system(by_type, particles, box, table, settings)):
/// a tag, so that a braced Law::params argument of the other constructors stays unambiguous.
struct by_type_t {
  explicit by_type_t() = default;
};
inline constexpr by_type_t by_type{};

/// Law: a contact::law<...>. Terms: the force terms (dem/force_terms.hpp) besides settings::gravity, one term
/// (e.g. a thermostat, langevin or drag) or dem::terms<A, B, ...>; no_thermostat for none.
template <class Law, class Terms = no_thermostat>
class system {
 public:
  using law_type = Law;
  using real = typename Law::real;
  using Real = real;
  using vec3 = contact::vec3<Real>;
  /// The force terms in the order they are added: gravity<Real> (from settings::gravity), then Terms'.
  using term_tuple = detail::term_tuple<Real, Terms>;
  static_assert(detail::term_checks<term_tuple>::template check<Real>());
  static constexpr bool sphere_factors = detail::any_uses_sphere_factors<term_tuple>::value;
  static constexpr std::size_t history_size = Law::history_size;
  /// LAMMPS mode: pairs through the periodic boundary evaluated from both sides (see lammps_convention).
  static constexpr bool two_sided = Law::convention::two_sided_periodic_pairs && (Law::history_size > 0);
  /// LIGGGHTS mode: an open contact may keep its history (settings::contact_distance_factor). Such an entry has
  /// active_ = 2 (1: in contact at the last evaluation, 0: no history).
  static constexpr bool stale_history = Law::convention::stale_history && (Law::history_size > 0);
  /// Contacts evaluated per law call (the lane form, contact/lanes.hpp): GELMECH_CONTACT_LANES if defined, else
  /// one vector register of Reals, at most 32 bytes (SSE2: 2 doubles; AVX: 4; AVX-512 too: 8 lanes measured
  /// slower than 4 on the gel bench, docs/performance.md). Results do not depend on it.
#if GELMECH_HAS_LANES
#ifdef GELMECH_CONTACT_LANES
  static constexpr int lane_width = GELMECH_CONTACT_LANES;
#elif defined(__AVX__)
  static constexpr int lane_width = static_cast<int>(32 / sizeof(Real));
#else
  static constexpr int lane_width = static_cast<int>(16 / sizeof(Real));
#endif
  /// Whether the kernel uses the law's lane form (every piece has one; not in LAMMPS' two-sided mode).
  static constexpr bool uses_lanes = Law::lanes_supported && !two_sided && !stale_history && lane_width > 1;
  /// The lane width of the AVX2 pair loop chosen at run time (GELMECH_LANE_DISPATCH), else lane_width.
  static constexpr int dispatch_lane_width = GELMECH_LANE_DISPATCH ? static_cast<int>(32 / sizeof(Real)) : lane_width;
#else
  static constexpr int lane_width = 1;
  static constexpr bool uses_lanes = false;
  static constexpr int dispatch_lane_width = 1;
#endif

  system(particles<Real> ps, const box<Real>& b, const typename Law::params& law_params, const settings<Real>& s,
         Terms terms = Terms{})
      : system(premixed, std::move(ps), b, Law::mix(law_params), s, std::move(terms)) {}

  /// The same from coefficients the caller mixed already (Law::mix(params), which validated them): a driver that
  /// needs them before the system (e.g. for its time step) mixes once. `dem::premixed` selects this constructor.
  system(premixed_t, particles<Real> ps, const box<Real>& b, const typename Law::coeffs& law_coeffs,
         const settings<Real>& s, Terms terms = Terms{})
      : system(by_type, std::move(ps), b, contact::type_table<Law>::of_coeffs(law_coeffs), s, std::move(terms)) {}

  /// Several materials (`dem::by_type` selects this constructor): the contact of particles of types a and b
  /// (particles::type) has the coefficients materials(a, b). Throws gelmech::invalid_argument for an incomplete
  /// table or a particle whose type is not a row of it. With more than one type the pair loop runs one contact per
  /// law call (lanes_in_use() is 1).
  system(by_type_t, particles<Real> ps, const box<Real>& b, const contact::type_table<Law>& materials,
         const settings<Real>& s, Terms terms = Terms{})
      : p_(std::move(ps)),
        box_(b),
        set_(s),
        table_(materials),
        coeffs_(materials(0, 0)),
        typed_(materials.types() > 1),
        terms_(detail::make_term_tuple<Real>(s.gravity, std::move(terms))) {
    constexpr const char* where = "gelmech::dem::system";
    table_.require_complete(where);
    if (p_.type.size() != p_.size())
      throw_invalid_argument(where, "particles.type.size()", p_.type.size(),
                             ("must equal the number of particles " + std::to_string(p_.size())).c_str());
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (p_.type[i] < 0 || p_.type[i] >= table_.types()) {
        const std::string name = "type of particle id " + std::to_string(p_.id[i]);
        const std::string req = "must lie in [0, " + std::to_string(table_.types() - 1) +
                                "]: the law's type_table has " + std::to_string(table_.types()) +
                                (table_.types() == 1 ? " type" : " types");
        throw_invalid_argument(where, name.c_str(), p_.type[i], req.c_str());
      }
    box_.validate(where);
    require_positive(where, "dt", set_.dt);
    require_nonnegative(where, "skin", set_.skin);
    require_positive(where, "max_dt_fraction", set_.max_dt_fraction);
    for (int k = 0; k < 3; ++k) require_finite(where, "gravity", set_.gravity[k]);
    if (!(set_.contact_distance_factor >= 1) || !std::isfinite(set_.contact_distance_factor))
      throw_invalid_argument(where, "contact_distance_factor", set_.contact_distance_factor, "must be finite and >= 1");
    if (!Law::convention::stale_history && set_.contact_distance_factor != 1)
      throw_invalid_argument(where, "contact_distance_factor", set_.contact_distance_factor,
                             (std::string("is LIGGGHTS' history rule; the law's convention (") + Law::convention::name +
                              ") zeroes a contact's history when it opens: leave it at 1")
                                 .c_str());
    check_ids();
    if (p_.size() > 0) {
      const auto [lo, hi] = std::minmax_element(p_.radius.begin(), p_.radius.end());
      for (int a = 0; a < table_.types(); ++a)
        for (int c = a; c < table_.types(); ++c) Law::check_radii(table_(a, c), *lo, *hi);
    }
    check_time_step();
    if (set_.threads < 0 || set_.threads > thread_limit)
      throw_invalid_argument(where, "threads", set_.threads,
                             ("must lie in [0, " + std::to_string(thread_limit) + "]").c_str());
    nt_ = set_.threads > 0 ? set_.threads : detail::max_threads();
    par_ = p_.size() >= set_.parallel_threshold && nt_ > 1;
#if GELMECH_LANE_DISPATCH
    if constexpr (uses_lanes) avx2_lanes_ = set_.lane_dispatch && __builtin_cpu_supports("avx2");
#endif
    precompute_integration_factors();
    x0_ = p_.x;
    step0_.assign(p_.size(), 0);
    rebuild();
    setup();
  }

  // ---- running --------------------------------------------------------------------------------------------

  /// The forces of the current state without advancing any history (the engines' step-0 setup; the
  /// constructor calls it). Call it again with the run's post-force hook before the first step if the hook
  /// changes forces that matter for the first half kick.
  template <class Extra = no_extra_forces>
  void setup(Extra&& extra = Extra{}) {
    compute_forces<false, false>(extra);
  }

  /// One velocity-Verlet step. `extra(system&)`, a post-force hook, runs after the forces (contacts, then the
  /// force terms) and before the second half kick: for what a force term cannot be, e.g. a wall that moves with
  /// the force on it, or FIRE's velocity mixing (it costs a separate pass for the kick).
  template <class Extra = no_extra_forces>
  void step(Extra&& extra = Extra{}) {
    ++step_;
    initial_integrate();
    if (max_displacement2_ > Real(0.25) * set_.skin * set_.skin) rebuild();
    if constexpr (std::is_same_v<std::decay_t<Extra>, no_extra_forces>) {
      compute_forces<true, true>(extra);  // the second half kick fused into the gather pass
    } else {
      compute_forces<true, false>(extra);
      final_integrate();
    }
  }

  template <class Extra = no_extra_forces>
  void run(std::size_t nsteps, Extra&& extra = Extra{}) {
    for (std::size_t k = 0; k < nsteps; ++k) step(extra);
  }

  // ---- state ----------------------------------------------------------------------------------------------

  const particles<Real>& state() const noexcept { return p_; }
  /// Mutable access (e.g. to change a wall's velocity); positions changed by more than skin/2 need rebuild().
  particles<Real>& state_mut() noexcept { return p_; }
  const box<Real>& domain() const noexcept { return box_; }
  const settings<Real>& config() const noexcept { return set_; }
  /// The coefficients of the law (of type pair (0, 0) when there are several materials).
  const typename Law::coeffs& coeffs() const noexcept { return coeffs_; }
  /// The per-type-pair coefficients (one type unless the system was built from a type_table).
  const contact::type_table<Law>& materials() const noexcept { return table_; }
  /// The coefficients of the contact of particles i and j (indices).
  const typename Law::coeffs& coeffs(std::size_t i, std::size_t j) const noexcept {
    return typed_ ? table_(p_.type[i], p_.type[j]) : coeffs_;
  }
  /// The first force term that is a thermostat (is_thermostat: langevin, drag).
  auto& thermostat() noexcept {
    constexpr std::size_t k = detail::first_thermostat<term_tuple>();
    static_assert(k < std::tuple_size_v<term_tuple>, "this system has no thermostat among its force terms");
    return std::get<k>(terms_);
  }
  /// The force term of type T (unique in the list), e.g. to change a field between runs.
  template <class T>
  T& term() noexcept {
    return std::get<T>(terms_);
  }
  template <class T>
  const T& term() const noexcept {
    return std::get<T>(terms_);
  }
  std::uint64_t step_count() const noexcept { return step_; }
  Real time() const noexcept { return Real(step_) * set_.dt; }
  const neighbor_list<Real>& neighbors() const noexcept { return nl_; }
  std::size_t rebuilds() const noexcept { return nl_.builds; }
  /// Contacts per law call in the pair loop of step(): 1 (scalar), lane_width, or dispatch_lane_width when the
  /// AVX2 loop was chosen at run time. The trajectory does not depend on it.
  int lanes_in_use() const noexcept {
    if (!uses_lanes || !set_.contact_lanes || typed_) return 1;
    return avx2_lanes_ ? dispatch_lane_width : lane_width;
  }

  /// Index of the particle with user id `pid` (arrays are reordered by spatial sorting). Throws if absent.
  std::size_t index_of(std::int64_t pid) const {
    const auto it = index_.find(pid);
    if (it == index_.end()) throw_invalid_argument("gelmech::dem::system::index_of", "id", pid, "is not a particle");
    return it->second;
  }

  /// The critical time step of this law for these particles.
  contact::time_step_limit<Real> time_step_limit() const {
    if (typed_) return contact::critical_time_step<Law>(table_, species(), Real(0.25), set_.time_step_overlap);
    return contact::critical_time_step<Law>(coeffs_, species(), Real(0.25), set_.time_step_overlap);
  }

  /// Sets the velocity of all prescribed particles of a group (e.g. stop or reverse a wall).
  void set_group_velocity(std::int32_t grp, const std::array<Real, 3>& vel) {
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (p_.group[i] == grp && p_.mode[i] == motion::prescribed) {
        for (int k = 0; k < 3; ++k) {
          p_.v[3 * i + k] = vel[k];
          x0_[3 * i + k] = p_.x[3 * i + k];
        }
        step0_[i] = step_;
      }
  }

  /// Whether pairs of two wall particles are evaluated (settings::wall_pairs, resolved against the convention).
  bool computes_wall_pairs() const noexcept {
    return set_.wall_pairs == dem::wall_pairs::compute ||
           (set_.wall_pairs == dem::wall_pairs::convention && Law::convention::wall_pair_forces);
  }

  /// Forces the neighbour list to be rebuilt now (after moving particles by hand).
  void rebuild() {
    wrap_positions();
    if (set_.sort_every > 0 && nl_.builds > 0 && nl_.builds % static_cast<std::size_t>(set_.sort_every) == 0)
      sort_spatially();
    std::swap(nl_, old_nl_);  // the previous list (rows by the previous order) is kept for the transfer
    history_.swap(old_history_);
    history_j_.swap(old_history_j_);
    active_.swap(old_active_);
    nl_.builds = old_nl_.builds;
    nl_.build(p_, box_, set_.skin, nt_, par_, computes_wall_pairs());
    const std::size_t e = nl_.entries();
    history_.assign(e * history_size, Real(0));
    if constexpr (two_sided) history_j_.assign(e * history_size, Real(0));
    active_.assign(e, 0);
    jbuf_.assign(e * 6, Real(0));
    if constexpr (uses_lanes) size_lane_scratch();
    cache_pair_constants();
    transfer_history();
    old_ids_ = p_.id;
    x_build_ = p_.x;
    max_displacement2_ = 0;
  }

  // ---- observers ------------------------------------------------------------------------------------------

  /// Visits every contact (overlap > 0): f(i, j, const pair_state&, const force_torque-like force on i,
  /// const Real* history). The force is the one of the last step; the state is recomputed from positions.
  template <class F>
  void for_each_contact(F&& f) const {
    for (std::size_t i = 0; i < p_.size(); ++i)
      for (std::uint32_t e = nl_.offsets[i]; e < nl_.offsets[i + 1]; ++e) {
        if (!active_[e]) continue;
        const std::size_t j = nl_.partner[e];
        contact::pair_state<Real> s;
        if (!geometry(make_view(), i, j, nl_.shift[e], e, s)) continue;
        const Real* jb = jbuf_.data() + 6 * std::size_t(nl_.t_pos[e]);
        const vec3 force(-jb[0], -jb[1], -jb[2]);
        f(i, j, s, force, history_.data() + e * history_size);
      }
  }

  /// Number of contacts per particle (overlap > 0).
  std::vector<int> contact_numbers() const {
    std::vector<int> z(p_.size(), 0);
    for_each_contact([&](std::size_t i, std::size_t j, const auto&, const auto&, const Real*) {
      ++z[i];
      ++z[j];
    });
    return z;
  }

  /// Sum of the forces on the particles of a group (e.g. a wall layer) [k_n D].
  std::array<Real, 3> group_force(std::int32_t grp) const {
    std::array<Real, 3> s{};
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (p_.group[i] == grp)
        for (int k = 0; k < 3; ++k) s[k] += p_.f[3 * i + k];
    return s;
  }

  struct energy_report {
    Real kinetic = 0, rotational = 0, normal = 0, tangential = 0, rolling = 0, cohesion = 0, gravity = 0;
    Real terms = 0;  ///< potential energy of the force terms other than settings::gravity (those that have one)
    Real elastic() const noexcept { return normal + tangential + rolling; }
    Real total() const noexcept { return kinetic + rotational + elastic() + cohesion + gravity + terms; }
  };

  /// Kinetic (free particles), elastic (per spring), cohesive, gravitational (relative to z = 0) and the other
  /// force terms' potential energies.
  energy_report energies() const {
    energy_report r;
    for (std::size_t i = 0; i < p_.size(); ++i) {
      if (p_.mode[i] != motion::free) continue;
      const Real m = p_.mass[i];
      const Real inertia = Real(0.4) * m * p_.radius[i] * p_.radius[i];
      Real v2 = 0, w2 = 0;
      for (int k = 0; k < 3; ++k) {
        v2 += p_.v[3 * i + k] * p_.v[3 * i + k];
        w2 += p_.omega[3 * i + k] * p_.omega[3 * i + k];
      }
      r.kinetic += Real(0.5) * m * v2;
      r.rotational += Real(0.5) * inertia * w2;
    }
    r.gravity = std::get<0>(terms_).energy(p_, box_);
    std::apply(
        [&](const auto&, const auto&... t) {
          [[maybe_unused]] auto add = [&](const auto& term) {
            if constexpr (detail::has_energy<std::decay_t<decltype(term)>, Real>::value) r.terms += term.energy(p_, box_);
          };
          (add(t), ...);
        },
        terms_);
    for_each_contact([&](std::size_t i, std::size_t j, const auto& s, const auto&, const Real* h) {
      const auto e = Law::energy(coeffs(i, j), s, h);
      r.normal += e.normal;
      r.tangential += e.tangential;
      r.rolling += e.rolling;
      r.cohesion += e.cohesion;
    });
    return r;
  }

  // ---- checkpoints ----------------------------------------------------------------------------------------

  /// One contact's history keyed by its particles' ids (id_i < id_j, as the list orients pairs). In LAMMPS mode a
  /// pair through the periodic boundary carries the partner side's history too.
  struct contact_record {
    std::int64_t id_i = 0, id_j = 0;
    std::array<Real, history_size> history{};
    std::array<Real, two_sided ? history_size : 0> history_j{};
  };

  /// The histories of all contacts open at the last force evaluation, and in LIGGGHTS' convention also the stale
  /// ones (with step_count() and state(), the whole run state: the neighbour list is derived data).
  std::vector<contact_record> contact_records() const {
    std::vector<contact_record> out;
    for (std::size_t i = 0; i < p_.size(); ++i)
      for (std::uint32_t e = nl_.offsets[i]; e < nl_.offsets[i + 1]; ++e) {
        if (!active_[e]) continue;
        contact_record r;
        r.id_i = p_.id[i];
        r.id_j = p_.id[nl_.partner[e]];
        for (std::size_t h = 0; h < history_size; ++h) r.history[h] = history_[e * history_size + h];
        if constexpr (two_sided) {
          if (nl_.shift[e] != no_shift)
            for (std::size_t h = 0; h < history_size; ++h) r.history_j[h] = history_j_[e * history_size + h];
        }
        out.push_back(r);
      }
    return out;
  }

  /// Everything a run needs besides its particles to continue bitwise: the step count (which keys the thermostat
  /// noise), the contact records and each force term's own records (terms with records()/restore(); the others,
  /// gravity and the thermostats, are derived from the particles and the step).
  struct checkpoint_state {
    std::uint64_t step = 0;
    std::vector<contact_record> contacts;
    typename detail::term_records<term_tuple>::type terms;
  };
  /// The run state of this step (with state(): the whole run).
  checkpoint_state checkpoint() const {
    checkpoint_state c;
    c.step = step_;
    c.contacts = contact_records();
    save_terms(c.terms, std::make_index_sequence<std::tuple_size_v<term_tuple>>{});
    return c;
  }
  /// Continues from checkpoint() on a system constructed from the saved particles: every term's records, then
  /// restore(step, contacts) (whose setup evaluation computes the forces from the restored histories).
  void restore(const checkpoint_state& c) {
    restore_terms(c.terms, std::make_index_sequence<std::tuple_size_v<term_tuple>>{});
    restore(c.step, c.contacts);
  }

  /// Continues a saved run: a system constructed from the saved particles (positions, velocities, spins,
  /// images) takes the saved step count (which keys the thermostat noise) and contact histories, and re-derives
  /// its forces from that state (the engines' setup at the start of a run). Prescribed particles continue from
  /// their current positions. Throws gelmech::invalid_argument for a record whose particles are not neighbours.
  void restore(std::uint64_t step, const std::vector<contact_record>& records) {
    constexpr const char* where = "gelmech::dem::system::restore";
    step_ = step;
    for (std::size_t i = 0; i < p_.size(); ++i) {
      for (int k = 0; k < 3; ++k) x0_[3 * i + k] = p_.x[3 * i + k];
      step0_[i] = step;
    }
    std::fill(history_.begin(), history_.end(), Real(0));
    if constexpr (two_sided) std::fill(history_j_.begin(), history_j_.end(), Real(0));
    std::fill(active_.begin(), active_.end(), std::uint8_t(0));
    for (const auto& r : records) {
      const std::size_t a = index_of(r.id_i), b = index_of(r.id_j);
      std::size_t found = nl_.entries();
      for (std::uint32_t e = nl_.offsets[a]; e < nl_.offsets[a + 1] && found == nl_.entries(); ++e)
        if (nl_.partner[e] == b) found = e;
      for (std::uint32_t e = nl_.offsets[b]; e < nl_.offsets[b + 1] && found == nl_.entries(); ++e)
        if (nl_.partner[e] == a) found = e;
      if (found == nl_.entries())
        throw_invalid_argument(where, "contact record id_j", r.id_j,
                               ("is not a neighbour of particle " + std::to_string(r.id_i)).c_str());
      active_[found] = 1;
      for (std::size_t h = 0; h < history_size; ++h) history_[found * history_size + h] = r.history[h];
      if constexpr (two_sided)
        for (std::size_t h = 0; h < history_size; ++h) history_j_[found * history_size + h] = r.history_j[h];
    }
    setup();
  }

  /// The whole state of the run at this step, from which restore_exactly() continues bit for bit: the particles as
  /// they are (positions not wrapped since the last neighbour-list build, forces of the last evaluation), the
  /// prescribed particles' reference positions, the positions of the last build and the build count (they decide
  /// the next rebuild and sort), and the per-entry contact state: histories,
  /// contact flags and partner-side forces. checkpoint()/restore() instead re-derive the list and the forces (the
  /// engines' setup): the same physics, not the same bits. An exact state is larger (every list entry, not only
  /// the contacts) and belongs to this build of the list: it is for resuming a run of the same settings.
  struct exact_state {
    particles<Real> state;
    std::uint64_t step = 0;
    std::vector<Real> x0;              ///< prescribed particles: position at step0
    std::vector<std::uint64_t> step0;
    std::vector<Real> x_build;         ///< positions at the last build
    std::uint64_t builds = 0;
    std::vector<Real> history, history_j;  ///< entries x history_size (history_j: LAMMPS mode only, else empty)
    std::vector<std::uint8_t> active;      ///< entries
    std::vector<Real> partner_forces;      ///< entries x 6, in the list's transpose order (the forces
                                           ///< for_each_contact reports before the next step)
    std::uint64_t list_fingerprint = 0;    ///< of the list's rows, partners and shifts (checked at restore)
    typename detail::term_records<term_tuple>::type terms;
  };
  exact_state exact_checkpoint() const {
    exact_state s;
    s.state = p_;
    s.step = step_;
    s.x0 = x0_;
    s.step0 = step0_;
    s.x_build = x_build_;
    s.builds = nl_.builds;
    s.history = history_;
    if constexpr (two_sided) s.history_j = history_j_;
    s.active = active_;
    s.partner_forces = jbuf_;
    s.list_fingerprint = list_fingerprint();
    save_terms(s.terms, std::make_index_sequence<std::tuple_size_v<term_tuple>>{});
    return s;
  }
  /// Continues exactly from exact_checkpoint() on a system constructed from s.state with the same box, law and
  /// settings (the thread count may differ): no setup evaluation, the list rebuilt from the saved build positions
  /// (and checked against the saved one), everything else copied. Throws gelmech::invalid_argument for a state of
  /// other particles or of another size, gelmech::runtime_error when the rebuilt list differs (other skin, box or
  /// wall_pairs setting).
  void restore_exactly(const exact_state& s) {
    constexpr const char* where = "gelmech::dem::system::restore_exactly";
    const std::size_t n = p_.size();
    if (s.state.id != p_.id)
      throw_invalid_argument(where, "state", s.state.size(),
                             "must hold the particles of this system in its order (construct it from s.state)");
    auto require_size = [&](const char* name, std::size_t got, std::size_t want) {
      if (got != want)
        throw_invalid_argument(where, name, got, ("must be " + std::to_string(want)).c_str());
    };
    require_size("x0.size()", s.x0.size(), 3 * n);
    require_size("step0.size()", s.step0.size(), n);
    require_size("x_build.size()", s.x_build.size(), 3 * n);
    if (s.builds == 0) throw_invalid_argument(where, "builds", s.builds, "must be >= 1 (a system builds its list)");
    p_ = s.state;
    std::vector<Real> x = std::move(p_.x);
    p_.x = s.x_build;
    nl_.builds = static_cast<std::size_t>(s.builds - 1);
    nl_.build(p_, box_, set_.skin, nt_, par_, computes_wall_pairs());
    p_.x = std::move(x);
    if (list_fingerprint() != s.list_fingerprint)
      throw runtime_error(std::string(where) +
                          ": the neighbour list rebuilt from the saved build positions differs from the saved one "
                          "(another skin, box or wall_pairs setting than the run that saved it)");
    const std::size_t e = nl_.entries();
    require_size("history.size()", s.history.size(), e * history_size);
    require_size("history_j.size()", s.history_j.size(), two_sided ? e * history_size : 0);
    require_size("active.size()", s.active.size(), e);
    require_size("partner_forces.size()", s.partner_forces.size(), 6 * e);
    step_ = s.step;
    x0_ = s.x0;
    step0_ = s.step0;
    x_build_ = s.x_build;
    max_displacement2_ = 0;  // derived: the next step's first half recomputes it from x_build before it is read
    history_ = s.history;
    if constexpr (two_sided) history_j_ = s.history_j;
    active_ = s.active;
    jbuf_ = s.partner_forces;
    old_nl_ = neighbor_list<Real>{};
    old_history_.clear();
    old_history_j_.clear();
    old_active_.clear();
    old_ids_ = p_.id;
    if constexpr (uses_lanes) size_lane_scratch();
    cache_pair_constants();
    restore_terms(s.terms, std::make_index_sequence<std::tuple_size_v<term_tuple>>{});
  }

 private:
  // FNV-1a over the list's rows, partners and shifts: a rebuilt list is the saved one.
  std::uint64_t list_fingerprint() const noexcept {
    std::uint64_t h = 1469598103934665603ull;
    auto mix = [&](const void* data, std::size_t bytes) {
      const auto* b = static_cast<const unsigned char*>(data);
      for (std::size_t k = 0; k < bytes; ++k) h = (h ^ b[k]) * 1099511628211ull;
    };
    mix(nl_.offsets.data(), nl_.offsets.size() * sizeof(std::uint32_t));
    mix(nl_.partner.data(), nl_.partner.size() * sizeof(std::uint32_t));
    mix(nl_.shift.data(), nl_.shift.size());
    return h;
  }

  particles<Real> p_;
  box<Real> box_;
  settings<Real> set_;
  contact::type_table<Law> table_;
  typename Law::coeffs coeffs_;  // table_(0, 0): the one material's, read by the pair loops unless typed_
  bool typed_ = false;           // more than one material: the loops read table_ at pair_type_[entry]
  term_tuple terms_;
  neighbor_list<Real> nl_;
  std::vector<Real> history_;       // entries x history_size
  std::vector<std::uint8_t> active_;  // entry in contact at the last force evaluation
  std::vector<Real> pair_meff_, pair_reff_;  // per entry: m_eff and R_eff
  std::vector<std::uint32_t> pair_type_;     // per entry: table_.index(type_i, type_j) (typed_ only)
  std::vector<Real> jbuf_;          // entries x 6: force and torque on the partner (second particle), stored in
                                    // transpose order (slot nl_.t_pos[e]) so that the gather reads it sequentially
  std::vector<Real> x_build_;       // positions at the last build
  neighbor_list<Real> old_nl_;       // the list before the last rebuild, for the history transfer
  std::vector<Real> old_history_;
  std::vector<std::uint8_t> old_active_;
  std::vector<std::int64_t> old_ids_;  // ids in the order of old_nl_
  std::vector<Real> dtfm_, dtirot_;  // per-particle half-kick factors, see precompute_integration_factors()
  std::vector<Real> inertia_, sqrt_mass_, sqrt_inertia_;  // for terms that use them (the thermostats)
  std::vector<Real> x0_;             // prescribed particles: position at step0_ (x = x0 + v (step - step0) dt)
  std::vector<std::uint64_t> step0_;
  std::vector<Real> history_j_;      // two-sided periodic pairs: the partner side's history (LAMMPS mode)
  // Lane form: per thread, the contacts of one block of rows and a history the padding lanes write to. Sized at
  // rebuilds.
  static constexpr std::size_t lane_block_rows = 64;
  struct lane_scratch {
    std::vector<std::uint32_t> entry, row;  // the block's contacts: entry and row, in entry order
    std::vector<Real> dx, dy, dz;           // and their separation vectors (the listing pass's, reused by the law)
    std::array<Real, history_size + 1> dummy{};
    std::size_t cap = 0;
  };
  std::vector<lane_scratch> lane_scratch_;
  bool avx2_lanes_ = false;  // the AVX2 pair loop was chosen (GELMECH_LANE_DISPATCH)
  std::vector<Real> old_history_j_;
  std::unordered_map<std::int64_t, std::size_t> index_;
  std::array<std::array<Real, 3>, 27> shift_table_{};
  Real max_displacement2_ = 0;
  int nt_ = 1;        // OpenMP threads of this system
  bool par_ = false;  // run the loops in parallel
  std::uint64_t step_ = 0;

  template <std::size_t... I>
  void save_terms(typename detail::term_records<term_tuple>::type& r, std::index_sequence<I...>) const {
    [[maybe_unused]] auto one = [&](auto& out, const auto& term) {
      if constexpr (detail::has_records<std::decay_t<decltype(term)>>::value) out = term.records();
    };
    (one(std::get<I>(r), std::get<I>(terms_)), ...);
  }
  template <std::size_t... I>
  void restore_terms(const typename detail::term_records<term_tuple>::type& r, std::index_sequence<I...>) {
    [[maybe_unused]] auto one = [&](const auto& in, auto& term) {
      if constexpr (detail::has_records<std::decay_t<decltype(term)>>::value) term.restore(in);
    };
    (one(std::get<I>(r), std::get<I>(terms_)), ...);
  }

  void check_ids() {
    index_.clear();
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (!index_.emplace(p_.id[i], i).second)
        throw_invalid_argument("gelmech::dem::system", "id", p_.id[i], "is not unique");
  }

  std::vector<contact::sphere_species<Real>> species() const {
    // Polydisperse sets: the first 32 species of each material bound the analysis cost.
    constexpr std::size_t cap = 32;
    std::vector<contact::sphere_species<Real>> sp;
    std::vector<std::size_t> of_type(std::size_t(table_.types()), 0);
    std::size_t full = 0;
    for (std::size_t i = 0; i < p_.size() && full < of_type.size(); ++i) {
      const contact::sphere_species<Real> s{p_.radius[i], p_.mass[i], p_.type[i]};
      if (of_type[std::size_t(s.type)] >= cap) continue;
      const bool seen = std::any_of(sp.begin(), sp.end(), [&](const auto& t) {
        return t.radius == s.radius && t.mass == s.mass && t.type == s.type;
      });
      if (seen) continue;
      sp.push_back(s);
      if (++of_type[std::size_t(s.type)] == cap) ++full;
    }
    if (sp.empty()) sp.push_back({Real(0.5), Real(1)});
    return sp;
  }

  void check_time_step() {
    if (p_.size() == 0) return;
    constexpr const char* where = "gelmech::dem::system";
    require_nonnegative(where, "time_step_overlap", set_.time_step_overlap);
    // the guard's overlap is the settings key time_step_overlap here (critical_time_step calls it `overlap`)
    using S = contact::sphere_species<Real>;
    const auto sp = species();
    const char* advice = "set it to the largest overlap the scene reaches";
    if (typed_)
      contact::detail::require_stiff_at<Law>(
          [&](const S& a, const S& b) -> const typename Law::coeffs& { return table_(a.type, b.type); }, sp,
          set_.time_step_overlap, where, "time_step_overlap", advice);
    else
      contact::detail::require_stiff_at<Law>([&](const S&, const S&) -> const typename Law::coeffs& { return coeffs_; },
                                             sp, set_.time_step_overlap, where, "time_step_overlap", advice);
    const contact::time_step_limit<Real> lim = time_step_limit();
    const Real allowed = set_.max_dt_fraction * lim.dt_critical;
    if (set_.dt > allowed) {
      throw_invalid_argument("gelmech::dem::system", "dt", set_.dt,
                             ("exceeds the safe limit " + gelmech::detail::format_value(allowed) + " = " +
                              gelmech::detail::format_value(set_.max_dt_fraction) + " x the critical step " +
                              gelmech::detail::format_value(lim.dt_critical) + " of the " + lim.mode + " mode")
                                 .c_str());
    }
  }

  // nve/sphere: v += dt/(2m) f ; omega += dt/(2 * 0.4 m R^2) torque. Factors formed as LAMMPS does:
  // dtf = 0.5 dt, dtfm = dtf / m, dtirotate = (dtf / 0.4) / (R^2 m).
  void precompute_integration_factors() {
    const std::size_t n = p_.size();
    dtfm_.resize(n);
    dtirot_.resize(n);
    const Real dtf = Real(0.5) * set_.dt;
    const Real dtfrot = dtf / Real(0.4);
    for (std::size_t i = 0; i < n; ++i) {
      dtfm_[i] = dtf / p_.mass[i];
      dtirot_[i] = dtfrot / (p_.radius[i] * p_.radius[i] * p_.mass[i]);
    }
    if constexpr (sphere_factors) {
      inertia_.resize(n);
      sqrt_mass_.resize(n);
      sqrt_inertia_.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        inertia_[i] = Real(0.4) * p_.mass[i] * p_.radius[i] * p_.radius[i];
        sqrt_mass_[i] = std::sqrt(p_.mass[i]);
        sqrt_inertia_[i] = std::sqrt(inertia_[i]);
      }
    }
    for_each_term([&](auto& t) {
      if constexpr (detail::has_bind<std::decay_t<decltype(t)>, Real>::value) t.bind(p_);
    });
    for (int c = 0; c < 27; ++c) {
      const int s[3] = {c % 3 - 1, (c / 3) % 3 - 1, c / 9 - 1};
      for (int d = 0; d < 3; ++d) shift_table_[c][d] = Real(s[d]) * box_.length(d);
    }
  }

  void wrap_positions() {
    for (int d = 0; d < 3; ++d) {
      if (!box_.periodic[d]) continue;
      const Real lo = box_.lo[d], len = box_.length(d);
      for (std::size_t i = 0; i < p_.size(); ++i) {
        Real& x = p_.x[3 * i + d];
        if (x < lo || x >= box_.hi[d]) {
          const Real k = std::floor((x - lo) / len);
          // An image count beyond 32 bits is no motion a run makes (a blow-up, or a corrupt input state): an
          // error naming the particle, not an undefined conversion (found by fuzzing the checkpoint reader).
          if (!(std::abs(k) < Real(2147483647)))
            throw runtime_error("gelmech::dem::system: particle id " + std::to_string(p_.id[i]) + " at " +
                                gelmech::detail::format_value(x) + " along axis " + std::to_string(d) +
                                " is more than 2^31 periods outside the box (the run blew up, or a corrupt state)");
          const Real before = x;
          x -= k * len;
          if (x >= box_.hi[d]) x -= len;  // rounding at the upper edge
          if (x < lo) x = lo;
          p_.image[3 * i + d] += static_cast<std::int32_t>(k);
          if (p_.mode[i] == motion::prescribed) x0_[3 * i + d] -= before - x;
        }
      }
    }
  }

  // Reorders all per-particle arrays by neighbour-list cell (the previous build's bins), for memory locality.
  void sort_spatially() {
    const std::size_t n = p_.size();
    const auto& cells = nl_.cell_of();
    if (cells.size() != n) return;
    std::vector<std::size_t> perm(n);
    for (std::size_t i = 0; i < n; ++i) perm[i] = i;
    std::stable_sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) { return cells[a] < cells[b]; });
    p_.permute(perm);  // the particles' own arrays, then the system's per-particle caches
    permute_rows(dtfm_, perm, 1);
    permute_rows(dtirot_, perm, 1);
    permute_rows(x0_, perm, 3);
    permute_rows(step0_, perm, 1);
    if constexpr (sphere_factors) {
      permute_rows(inertia_, perm, 1);
      permute_rows(sqrt_mass_, perm, 1);
      permute_rows(sqrt_inertia_, perm, 1);
    }
    for_each_term([&](auto& t) {
      if constexpr (detail::has_permute<std::decay_t<decltype(t)>>::value) t.permute(perm);
    });
    for (std::size_t i = 0; i < n; ++i) index_[p_.id[i]] = i;
  }

  // Carries each contact's history from the old list to the new one by pair identity (ids): pairs are oriented
  // by id in both, so the history is copied unchanged. Old entries are looked up in the row of the smaller-id
  // particle, which is short (its neighbours within the skin).
  void transfer_history() {
    if (old_nl_.entries() == 0) return;
    const neighbor_list<Real>& old_nl = old_nl_;
    // old index of each id
    std::unordered_map<std::int64_t, std::uint32_t> old_index;
    old_index.reserve(old_ids_.size());
    for (std::size_t k = 0; k < old_ids_.size(); ++k) old_index.emplace(old_ids_[k], static_cast<std::uint32_t>(k));
    const std::size_t n = p_.size();
    [[maybe_unused]] const view q = make_view();
    GELMECH_OMP(omp parallel for schedule(static) num_threads(nt_) if (par_))
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const auto it = old_index.find(p_.id[i]);
      if (it == old_index.end()) continue;
      const std::uint32_t oi = it->second;
      for (std::uint32_t e = nl_.offsets[i]; e < nl_.offsets[i + 1]; ++e) {
        const std::int64_t pj = p_.id[nl_.partner[e]];
        for (std::uint32_t oe = old_nl.offsets[oi]; oe < old_nl.offsets[oi + 1]; ++oe) {
          if (old_ids_[old_nl.partner[oe]] != pj) continue;
          bool carry = old_active_[oe] != 0;
          if constexpr (stale_history) {
            // LIGGGHTS: only for a pair within contact_distance_factor (R_i + R_j) at the build (docs 3.7)
            const Real radsum = (q.rad[i] + q.rad[nl_.partner[e]]) * set_.contact_distance_factor;
            carry = carry && pair_rsq(q, i, nl_.partner[e], nl_.shift[e]) < radsum * radsum;
          }
          if (carry) {
            active_[e] = old_active_[oe];  // its partner-side buffer is refilled by the next force evaluation
            for (std::size_t h = 0; h < history_size; ++h)
              history_[e * history_size + h] = old_history_[oe * history_size + h];
            if constexpr (two_sided) {
              // LAMMPS' newton-off transfer: a pair that becomes periodic hands its partner side the negated
              // history (all values, the rolling one included: its sign bug); a periodic pair keeps both sides;
              // a pair that stops being periodic keeps the lower-id side's.
              const bool was_periodic = old_nl.shift[oe] != no_shift;
              if (nl_.shift[e] != no_shift)
                for (std::size_t h = 0; h < history_size; ++h)
                  history_j_[e * history_size + h] = was_periodic ? old_history_j_[oe * history_size + h]
                                                                  : -old_history_[oe * history_size + h];
            }
          }
          break;
        }
      }
    }
  }

  // Raw pointers to the particle arrays, taken once per kernel: the compiler cannot otherwise prove that stores
  // to forces do not move the vectors' data pointers, and reloads them for every access.
  struct view {
    const Real* x;
    const Real* v;
    const Real* w;
    const Real* rad;
    const Real* mass;
  };
  view make_view() const noexcept { return {p_.x.data(), p_.v.data(), p_.omega.data(), p_.radius.data(), p_.mass.data()}; }

  // Contact geometry of entry (i, j, shift); false when the spheres do not overlap.
  // Pair constants cached per entry at each rebuild: m_eff and R_eff need a division each, and masses and radii
  // do not change between rebuilds (the engines form the same expressions every step: identical values).
  void cache_pair_constants() {
    const std::size_t e_n = nl_.entries();
    pair_meff_.resize(e_n);
    pair_reff_.resize(e_n);
    for (std::size_t i = 0; i < p_.size(); ++i)
      for (std::uint32_t e = nl_.offsets[i]; e < nl_.offsets[i + 1]; ++e) {
        const std::size_t j = nl_.partner[e];
        const Real mi = p_.mass[i], mj = p_.mass[j], ri = p_.radius[i], rj = p_.radius[j];
        pair_meff_[e] = mi * mj / (mi + mj);
        pair_reff_[e] = ri * rj / (ri + rj);
      }
    if (typed_) {
      pair_type_.resize(e_n);
      for (std::size_t i = 0; i < p_.size(); ++i)
        for (std::uint32_t e = nl_.offsets[i]; e < nl_.offsets[i + 1]; ++e)
          pair_type_[e] = static_cast<std::uint32_t>(table_.index(p_.type[i], p_.type[nl_.partner[e]]));
    }
  }
  // x_i - (x_j + shift): the separation of entry (i, j, shift), in the engines' operation order.
  std::array<Real, 3> separation(const view& q, std::size_t i, std::size_t j, std::uint8_t shift) const noexcept {
    const Real* xi = q.x + 3 * i;
    const Real* xj = q.x + 3 * j;
    const auto& sh = shift_table_[shift];
    return {xi[0] - (xj[0] + sh[0]), xi[1] - (xj[1] + sh[1]), xi[2] - (xj[2] + sh[2])};
  }
  Real pair_rsq(const view& q, std::size_t i, std::size_t j, std::uint8_t shift) const noexcept {
    const auto [dx, dy, dz] = separation(q, i, j, shift);
    return dx * dx + dy * dy + dz * dz;
  }

  bool geometry(const view& q, std::size_t i, std::size_t j, std::uint8_t shift, std::size_t e,
                contact::pair_state<Real>& s) const noexcept {
    const auto [dx, dy, dz] = separation(q, i, j, shift);
    const Real rsq = dx * dx + dy * dy + dz * dz;
    const Real radsum = q.rad[i] + q.rad[j];
    if (rsq >= radsum * radsum) return false;
    const Real r = std::sqrt(rsq);
    const Real rinv = 1 / r;
    s.n = vec3(dx * rinv, dy * rinv, dz * rinv);
    s.rsq = rsq;
    s.r = r;
    s.delta = radsum - r;
    s.radius_i = q.rad[i];
    s.radius_j = q.rad[j];
    s.m_eff = pair_meff_[e];
    s.r_eff = pair_reff_[e];
    const Real* vi = q.v + 3 * i;
    const Real* vj = q.v + 3 * j;
    s.v_rel = vec3(vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]);
    s.omega_i = vec3(q.w[3 * i], q.w[3 * i + 1], q.w[3 * i + 2]);
    s.omega_j = vec3(q.w[3 * j], q.w[3 * j + 1], q.w[3 * j + 2]);
    s.dt = set_.dt;
    return true;
  }

  void initial_integrate() {
    const std::size_t n = p_.size();
    const Real dt = set_.dt;
    const std::uint64_t step = step_;
    // raw pointers, as in compute_forces: with the vectors GCC reloads five data pointers per particle
    Real* const X = p_.x.data();
    Real* const V = p_.v.data();
    Real* const W = p_.omega.data();
    const Real* const F = p_.f.data();
    const Real* const T = p_.torque.data();
    const Real* const XB = x_build_.data();
    const Real* const X0 = x0_.data();
    const Real* const dtfm_p = dtfm_.data();
    const Real* const dtirot_p = dtirot_.data();
    const std::uint64_t* const step0 = step0_.data();
    const motion* const mode = p_.mode.data();
    Real maxd2 = 0;
    GELMECH_OMP(omp parallel for schedule(static) reduction(max : maxd2) num_threads(nt_) if (par_))
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      Real* x = X + 3 * i;
      Real* v = V + 3 * i;
      if (mode[i] == motion::free) {
        const Real dtfm = dtfm_p[i];
        const Real dtirot = dtirot_p[i];
        for (int k = 0; k < 3; ++k) {
          v[k] += dtfm * F[3 * i + k];
          x[k] += dt * v[k];
          W[3 * i + k] += dtirot * T[3 * i + k];
        }
      } else if (mode[i] == motion::prescribed) {
        // absolute, as LAMMPS' fix move: no accumulation of rounding over long runs
        const Real elapsed = Real(step - step0[i]) * dt;
        for (int k = 0; k < 3; ++k) x[k] = X0[3 * i + k] + v[k] * elapsed;
      }
      Real d2 = 0;
      for (int k = 0; k < 3; ++k) {
        const Real d = x[k] - XB[3 * i + k];
        d2 += d * d;
      }
      maxd2 = std::max(maxd2, d2);
    }
    max_displacement2_ = maxd2;
  }

  void final_integrate() {
    const std::size_t n = p_.size();
    GELMECH_OMP(omp parallel for schedule(static) num_threads(nt_) if (par_))
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (p_.mode[i] != motion::free) continue;
      const Real dtfm = dtfm_[i];
      const Real dtirot = dtirot_[i];
      for (int k = 0; k < 3; ++k) {
        p_.v[3 * i + k] += dtfm * p_.f[3 * i + k];
        p_.omega[3 * i + k] += dtirot * p_.torque[3 * i + k];
      }
    }
  }

  // Contact forces (rows in parallel), then per particle: gather the partner side, gravity, user forces and
  // the thermostat. Update = false is the engines' setup evaluation (history not advanced).
  template <bool Update, bool FinalKick, class Extra>
  void compute_forces(Extra& extra) {
    const std::size_t n = p_.size();
    const view q = make_view();
    Real* const F = p_.f.data();
    Real* const T = p_.torque.data();
    Real* const hist0 = history_.data();
    Real* const jbuf = jbuf_.data();
    std::uint8_t* const active = active_.data();
    const std::uint32_t* const offsets = nl_.offsets.data();
    const std::uint32_t* const partner = nl_.partner.data();
    const std::uint8_t* const shift = nl_.shift.data();
    const std::uint32_t* const t_pos = nl_.t_pos.data();
    const bool typed = typed_;
    const std::uint32_t* const ptype = pair_type_.data();
    bool rows_done = false;
    if constexpr (Update && uses_lanes) {
      if (set_.contact_lanes && !typed_) {
        contact_rows_lanes();
        rows_done = true;
      }
    }
    if (!rows_done) {
    GELMECH_OMP(omp parallel for schedule(static) num_threads(nt_) if (par_))
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      vec3 fi = vec3::Zero(), ti = vec3::Zero();
      for (std::uint32_t e = offsets[i]; e < offsets[i + 1]; ++e) {
        const std::size_t j = partner[e];
        contact::pair_state<Real> s;
        Real* hist = hist0 + std::size_t(e) * history_size;
        Real* jb = jbuf + 6 * std::size_t(t_pos[e]);  // scattered stores here, sequential loads in the gather
        if (!geometry(q, i, j, shift[e], e, s)) {
          if constexpr (stale_history) {
            if (active[e]) separate<Update>(q, i, j, shift[e], e);
          } else {
            if (active[e]) open_contact<Update>(e);
          }
          continue;
        }
        contact::force_torque<Real> out;
        const typename Law::coeffs& c = typed ? table_.at_index(ptype[e]) : coeffs_;
        Law::template apply<Update>(c, s, hist, out);
        active[e] = 1;
        fi += out.force;
        ti += out.torque_i;
        if constexpr (two_sided) {
          if (shift[e] != no_shift) {  // the partner evaluates its own copy of the pair
            Real* hist_j = history_j_.data() + std::size_t(e) * history_size;
            contact::pair_state<Real> sj;
            if (geometry(q, j, i, static_cast<std::uint8_t>(26 - shift[e]), e, sj)) {
              contact::force_torque<Real> oj;
              Law::template apply<Update>(c, sj, hist_j, oj);
              for (int k = 0; k < 3; ++k) {
                jb[k] = oj.force[k];
                jb[3 + k] = oj.torque_i[k];
              }
            } else {
              for (std::size_t h = 0; h < history_size; ++h) hist_j[h] = 0;
              for (int k = 0; k < 6; ++k) jb[k] = 0;
            }
            continue;
          }
        }
        for (int k = 0; k < 3; ++k) {
          jb[k] = -out.force[k];
          jb[3 + k] = out.torque_j[k];
        }
      }
      for (int k = 0; k < 3; ++k) {
        F[3 * i + k] = fi[k];
        T[3 * i + k] = ti[k];
      }
    }
    }  // scalar rows
    // Per particle: the partner-side contributions in transposed-list order, then the force terms (gravity, the
    // thermostat, ...) in their order, and the fused final kick.
    for_each_term([&](auto& t) {
      if constexpr (detail::has_begin_step<std::decay_t<decltype(t)>, Real>::value) t.begin_step(set_.dt, step_);
    });
    const std::uint32_t* const t_offsets = nl_.t_offsets.data();
    const motion* const mode = p_.mode.data();
    // raw pointers for the per-particle updates (members would be reloaded through `this` in the loop)
    Real* const V = p_.v.data();
    Real* const Wv = p_.omega.data();
    const Real* const dtfm_p = dtfm_.data();
    const Real* const dtirot_p = dtirot_.data();
    // what the terms see; firstprivate: a copy per thread, whose fields the loop keeps in registers (a shared
    // struct is read through a pointer, and its fields were reloaded for every particle: 10 % more instructions)
    term_view<Real> tv{q.x, q.v, q.w, q.rad, q.mass, p_.id.data(), inertia_.data(), sqrt_mass_.data(),
                       sqrt_inertia_.data(), set_.dt, step_, p_.type.data()};
    GELMECH_OMP(omp parallel for schedule(static) num_threads(nt_) if (par_) firstprivate(tv))
    for (std::ptrdiff_t ii = 0; ii < static_cast<std::ptrdiff_t>(n); ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      Real* f = F + 3 * i;
      Real* t = T + 3 * i;
      // Accumulated in registers (the compiler cannot keep f and t there: they might alias jbuf), in the same
      // order as before: own row first, then the transposed entries in entry order.
      Real acc[6] = {f[0], f[1], f[2], t[0], t[1], t[2]};
      for (std::uint32_t k = t_offsets[i]; k < t_offsets[i + 1]; ++k) {
        const Real* jb = jbuf + 6 * std::size_t(k);
        for (int d = 0; d < 6; ++d) acc[d] += jb[d];
      }
      // The terms and the final kick also work on the registers, and f and t are stored once: reading them back
      // right after storing them element by element stalled on store forwarding.
      if (mode[i] == motion::free) {
        std::apply([&](auto&... term) { (term.template add<Update>(tv, i, acc, acc + 3), ...); }, terms_);
        if constexpr (FinalKick) {
          Real* v = V + 3 * i;
          Real* w = Wv + 3 * i;
          const Real dtfm = dtfm_p[i], dtirot = dtirot_p[i];
          for (int d = 0; d < 3; ++d) {
            v[d] += dtfm * acc[d];
            w[d] += dtirot * acc[3 + d];
          }
        }
      }
      for (int d = 0; d < 3; ++d) {
        f[d] = acc[d];
        t[d] = acc[3 + d];
      }
    }
    static_assert(!FinalKick || std::is_same_v<std::decay_t<Extra>, no_extra_forces>,
                  "the final kick is fused only when no post-force hook comes after the gather");
    extra(*this);
  }

  template <class F>
  void for_each_term(F&& f) {
    std::apply([&](auto&... t) { (f(t), ...); }, terms_);
  }

  // Entry e was in contact and is not any more: its history (only when the step advances it) and its
  // partner-side forces are reset (both pair-loop paths).
  template <bool Update>
  void open_contact(std::uint32_t e) noexcept {
    if constexpr (Update) {
      Real* hist = history_.data() + std::size_t(e) * history_size;
      for (std::size_t h = 0; h < history_size; ++h) hist[h] = 0;
      if constexpr (two_sided) {
        if (nl_.shift[e] != no_shift)
          for (std::size_t h = 0; h < history_size; ++h) history_j_[std::size_t(e) * history_size + h] = 0;
      }
    }
    clear_partner_forces(e);
    active_[e] = 0;
  }

  // The partner-side force and torque entry e left in jbuf_ (the gather adds them to its partner).
  void clear_partner_forces(std::uint32_t e) noexcept {
    Real* jb = jbuf_.data() + 6 * std::size_t(nl_.t_pos[e]);
    for (int d = 0; d < 6; ++d) jb[d] = 0;
  }

  // LIGGGHTS' rule for entry e (in contact at the last evaluation, or holding a stale history) that does not touch
  // now: its partner-side forces are reset; advancing steps zero its history while the pair is within
  // contact_distance_factor (R_i + R_j) (surfacesClose; docs/engines.md 4.2, 4.31) and keep it beyond (stale).
  template <bool Update>
  void separate(const view& q, std::size_t i, std::size_t j, std::uint8_t shift, std::uint32_t e) noexcept {
    if (active_[e] == 1) clear_partner_forces(e);
    if constexpr (Update) {
      const Real radsum = q.rad[i] + q.rad[j], c = set_.contact_distance_factor;
      if (pair_rsq(q, i, j, shift) < (c * c) * radsum * radsum) {
        Real* hist = history_.data() + std::size_t(e) * history_size;
        for (std::size_t h = 0; h < history_size; ++h) hist[h] = 0;
        active_[e] = 0;
        return;
      }
    }
    active_[e] = 2;
  }

  void size_lane_scratch() {
    const std::size_t n = p_.size();
    std::size_t most = 0;
    for (std::size_t i0 = 0; i0 < n; i0 += lane_block_rows) {
      const std::size_t i1 = std::min(n, i0 + lane_block_rows);
      most = std::max<std::size_t>(most, nl_.offsets[i1] - nl_.offsets[i0]);
    }
    const std::size_t w = static_cast<std::size_t>(std::max(lane_width, dispatch_lane_width));
    const std::size_t cap = (most + w - 1) / w * w;
    lane_scratch_.resize(static_cast<std::size_t>(std::max(nt_, 1)));
    for (auto& sc : lane_scratch_) {
      if (sc.cap >= cap) continue;
      sc.cap = cap;
      sc.entry.assign(cap, 0);
      sc.row.assign(cap, 0);
      sc.dx.assign(cap, 0);
      sc.dy.assign(cap, 0);
      sc.dz.assign(cap, 0);
    }
  }

#if GELMECH_HAS_LANES
  // The contact rows with the law's lane form, one block of lane_block_rows rows at a time: (A) the entries in
  // contact are listed in entry order (the overlap test is the scalar geometry's; an opened contact is reset as
  // in the scalar path) with their separation vectors; (B) W of them at a time, their geometry and the law are
  // evaluated lane-wise (the rest of the pair state gathered from the particle arrays), the last group padded
  // with copies of the last contact that write to a scratch history; each contact's force is added to its row in
  // list order, i.e. in the scalar path's order. Bitwise the scalar path's result, for any W.
  void contact_rows_lanes() {
#if GELMECH_LANE_DISPATCH
    if (avx2_lanes_) {
      contact_rows_lanes_avx2();
      return;
    }
#endif
    GELMECH_OMP(omp parallel num_threads(nt_) if (par_))
    lane_blocks<lane_width>();
  }
#if GELMECH_LANE_DISPATCH
  // The same with 32-byte packs, compiled for AVX2 (no FMA: the same roundings) and chosen at run time on CPUs
  // that have it, so a portable build gets the wider lanes. The parallel region is opened here: its body is
  // outlined into a function that carries this target. Caution: in a baseline build GCC gives 32-byte packs only
  // 16-byte alignment, but AVX code moves them with aligned 32-byte loads and stores; so packs live only on this
  // loop's own (realigned) stack, and memory shared with baseline code is read element-wise or by memcpy.
  __attribute__((target("avx2"))) void contact_rows_lanes_avx2() {
    GELMECH_OMP(omp parallel num_threads(nt_) if (par_))
    lane_blocks<dispatch_lane_width>();
  }
#endif
  // One thread's share of the blocks (called inside the parallel region; always inlined, so it is compiled for
  // the caller's target).
  template <int W>
  GELMECH_ALWAYS_INLINE void lane_blocks() {
    using P = contact::lanes::pack<Real, W>;
    const std::size_t n = p_.size();
    const view q = make_view();
    Real* const F = p_.f.data();
    Real* const T = p_.torque.data();
    Real* const hist0 = history_.data();
    Real* const jbuf = jbuf_.data();
    const Real* const meff = pair_meff_.data();
    const Real* const reff = pair_reff_.data();
    std::uint8_t* const active = active_.data();
    const std::uint32_t* const offsets = nl_.offsets.data();
    const std::uint32_t* const partner = nl_.partner.data();
    const std::uint8_t* const shift = nl_.shift.data();
    const std::uint32_t* const t_pos = nl_.t_pos.data();
    const auto nblocks = static_cast<std::ptrdiff_t>((n + lane_block_rows - 1) / lane_block_rows);
    lane_scratch& sc = lane_scratch_[static_cast<std::size_t>(detail::thread_id())];
    std::uint32_t* const ent = sc.entry.data();
    std::uint32_t* const row = sc.row.data();
    Real* const sdx = sc.dx.data();
    Real* const sdy = sc.dy.data();
    Real* const sdz = sc.dz.data();
    // this thread's contiguous share of the blocks, as schedule(static) would split them (by hand: this
    // function is inlined into the callers' parallel regions and has no OpenMP construct of its own)
    const std::ptrdiff_t nth = detail::num_threads(), tid = detail::thread_id();
    const std::ptrdiff_t b_begin = nblocks * tid / nth, b_end = nblocks * (tid + 1) / nth;
    for (std::ptrdiff_t bb = b_begin; bb < b_end; ++bb) {
      const std::size_t i0 = static_cast<std::size_t>(bb) * lane_block_rows;
      const std::size_t i1 = std::min(n, i0 + lane_block_rows);
      std::size_t k = 0;
      for (std::size_t i = i0; i < i1; ++i) {
        const Real* xi = q.x + 3 * i;
        for (std::uint32_t e = offsets[i]; e < offsets[i + 1]; ++e) {
          const std::size_t j = partner[e];
          const Real* xj = q.x + 3 * j;
          const auto& sh = shift_table_[shift[e]];
          const Real dx = xi[0] - (xj[0] + sh[0]);
          const Real dy = xi[1] - (xj[1] + sh[1]);
          const Real dz = xi[2] - (xj[2] + sh[2]);
          const Real rsq = dx * dx + dy * dy + dz * dz;
          const Real radsum = q.rad[i] + q.rad[j];
          if (rsq < radsum * radsum) {
            ent[k] = e;
            row[k] = static_cast<std::uint32_t>(i);
            sdx[k] = dx;
            sdy[k] = dy;
            sdz[k] = dz;
            ++k;
          } else if (active[e]) {
            open_contact<true>(e);
          }
        }
        for (int d = 0; d < 3; ++d) F[3 * i + d] = T[3 * i + d] = 0;
      }
      for (std::size_t c = k; c % W != 0; ++c) {  // the last group's padding lanes repeat its last contact
        sdx[c] = sdx[k - 1];
        sdy[c] = sdy[k - 1];
        sdz[c] = sdz[k - 1];
      }
      for (std::size_t kk = 0; kk < k; kk += W) {
        contact::lane_state<Real, W> s{};  // (filled lane by lane; the zeros are dead stores)
        P dx, dy, dz, radsum{};
        std::memcpy(&dx, sdx + kk, sizeof(P));
        std::memcpy(&dy, sdy + kk, sizeof(P));
        std::memcpy(&dz, sdz + kk, sizeof(P));
        Real* hp[W];
        for (int l = 0; l < W; ++l) {
          const bool real_lane = kk + l < k;
          const std::size_t c = real_lane ? kk + l : k - 1;
          const std::size_t i = row[c], e = ent[c], j = partner[e];
          radsum[l] = q.rad[i] + q.rad[j];
          s.radius_i[l] = q.rad[i];
          s.radius_j[l] = q.rad[j];
          s.m_eff[l] = meff[e];
          s.r_eff[l] = reff[e];
          const Real* vi = q.v + 3 * i;
          const Real* vj = q.v + 3 * j;
          s.v_rel.x[l] = vi[0] - vj[0];
          s.v_rel.y[l] = vi[1] - vj[1];
          s.v_rel.z[l] = vi[2] - vj[2];
          s.omega_i.x[l] = q.w[3 * i];
          s.omega_i.y[l] = q.w[3 * i + 1];
          s.omega_i.z[l] = q.w[3 * i + 2];
          s.omega_j.x[l] = q.w[3 * j];
          s.omega_j.y[l] = q.w[3 * j + 1];
          s.omega_j.z[l] = q.w[3 * j + 2];
          hp[l] = real_lane ? hist0 + e * history_size : sc.dummy.data();
        }
        const P rsq = dx * dx + dy * dy + dz * dz;
        const P r = contact::lanes::sqrt(rsq);
        const P rinv = Real(1) / r;
        s.n = {dx * rinv, dy * rinv, dz * rinv};
        s.rsq = rsq;
        s.r = r;
        s.delta = radsum - r;
        s.dt = set_.dt;
        contact::lane_out<Real, W> o;
        Law::template apply_lanes<W>(coeffs_, s, hp, o);
        const std::size_t valid = std::min<std::size_t>(W, k - kk);
        for (std::size_t l = 0; l < valid; ++l) {
          const std::size_t i = row[kk + l], e = ent[kk + l];
          Real* f = F + 3 * i;
          Real* t = T + 3 * i;
          f[0] += o.force.x[l];
          f[1] += o.force.y[l];
          f[2] += o.force.z[l];
          t[0] += o.torque_i.x[l];
          t[1] += o.torque_i.y[l];
          t[2] += o.torque_i.z[l];
          Real* jb = jbuf + 6 * std::size_t(t_pos[e]);
          jb[0] = -o.force.x[l];
          jb[1] = -o.force.y[l];
          jb[2] = -o.force.z[l];
          jb[3] = o.torque_j.x[l];
          jb[4] = o.torque_j.y[l];
          jb[5] = o.torque_j.z[l];
          active[e] = 1;
        }
      }
    }
  }
#else
  void contact_rows_lanes() {}
#endif
};

}  // namespace gelmech::dem

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
