// The seed's consolidation protocol (SIMULATION PROCEDURE), step by step, on the DEM kernel:
//   0. optionally (flocculate_time > 0), flocculation at fixed walls under Brownian motion, sampled every
//      flocculate_every (mean z, clusters and whether the largest wraps around the box) and ended by time, by the
//      largest cluster spanning the box or by a mean coordination;
//   1. flocculation under Brownian motion while the walls close at constant speed V0 (both walls, eps_dot = 2V0/H);
//   2. at each target phi: the walls stop and move freely (rigid layers with drag) until the wall stress is
//      negligible; then the gap is compressed in increments (O(1e-3)) and held, each to static equilibrium (top and
//      bottom wall stresses equal to equilibrium_rtol and constant over a window); after every probe_every
//      increments a copy of the network is decompressed stepwise to find the strain it keeps at zero stress
//      (a strain is fully recovered when that residual equals the first, smallest probe's within
//      recovery_tolerance);
//   3. loading continues beyond the offset yield strain, then the walls close at V0 to the next target phi.
// The run produces raw measurements (stress-strain points, probes, contact numbers, positions, per-contact elastic
// energies before and after the first increment); gelmech::analysis turns them into moduli, yield points,
// correlation lengths and load-bearing fractions. Checkpoints are taken between target phis; a checkpoint is a
// round trip through the saved state in the uninterrupted run too, so a resumed run is bitwise the same.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "gelmech/analysis/clusters.hpp"
#include "gelmech/analysis/contact_energies.hpp"
#include "gelmech/contact.hpp"
#include "gelmech/core/error.hpp"
#include "gelmech/dem/langevin.hpp"
#include "gelmech/dem/system.hpp"
#include "gelmech/protocol/build.hpp"
#include "gelmech/protocol/scene.hpp"
#include "gelmech/theory/critical_strain.hpp"

namespace gelmech::protocol {

// ---- the laws a scene compiles ---------------------------------------------------------------------------------

/// Hooke + F0 + viscous normal damping + Cundall-Strack (cap on k_n delta) + epsd2 with the lever of Convention.
template <class Convention>
using consolidation_law =
    contact::law<contact::normal::hooke<double>, contact::cohesion::constant<double>,
                 contact::damping::viscous<double>, contact::tangential::cundall_strack<double, Convention>,
                 contact::rolling::epsd2<double, Convention>>;
/// The same without rolling resistance: no rolling history, no rolling code.
using consolidation_law_no_rolling =
    contact::law<contact::normal::hooke<double>, contact::cohesion::constant<double>,
                 contact::damping::viscous<double>,
                 contact::tangential::cundall_strack<double, contact::seed_convention>>;

/// A law as a value, for visit_scene_law's visitors.
template <class Law>
struct law_tag {
  using type = Law;
};

/// The one place a scene's rolling model becomes a law type: calls f(law_tag<Law>{}) with the law the scene
/// compiles (seed, reff or no rolling resistance) and returns what f returns. The library's run_scene and the
/// program's separately compiled runners both dispatch through it.
template <class F>
decltype(auto) visit_scene_law(rolling_model rolling, F&& f) {
  switch (rolling) {
    case rolling_model::seed: return f(law_tag<consolidation_law<contact::seed_convention>>{});
    case rolling_model::reff: return f(law_tag<consolidation_law<contact::seed_reff_rolling_convention>>{});
    case rolling_model::none: return f(law_tag<consolidation_law_no_rolling>{});
  }
  throw_invalid_argument("gelmech::protocol::visit_scene_law", "rolling", static_cast<int>(rolling), "is unknown");
}

template <class Law>
typename Law::params law_params(const scene& sc) {
  typename Law::params p;
  p.normal = {1.0};
  p.cohesion = {sc.F0};
  // gamma_n from the restitution of a binary collision of two free spheres (m_eff = m/2).
  p.damping = {contact::damping::gamma_n_for_restitution(sc.restitution, 1.0, 0.5), 0.0};
  p.tangential = {sc.kt, sc.mu};
  if constexpr (Law::rolling_type::present) p.rolling = {sc.mu_r};
  return p;
}

// ---- measurements ----------------------------------------------------------------------------------------------

/// One held state: strain of the gap relative to the relaxed gap, both wall stresses, hold length.
struct stress_point {
  double strain = 0;        ///< (H_ref - H) / H_ref
  double sigma_top = 0;     ///< F_z(top wall) / L^2 [k_n / D], compression > 0
  double sigma_bottom = 0;  ///< -F_z(bottom wall) / L^2
  std::uint64_t hold_steps = 0;
  bool converged = false;   ///< the equilibrium criterion held within max_hold_steps
  double sigma() const noexcept { return 0.5 * (sigma_top + sigma_bottom); }
};

/// A decompression probe from a loaded state.
struct probe {
  double from_strain = 0;
  std::vector<stress_point> unloading;  ///< first point: the loaded state itself
  double residual_strain = 0;           ///< strain at zero stress (linear interpolation), NaN if never reached
  bool recovered = false;               ///< |residual - the first probe's residual| <= recovery_tolerance
};

/// Elastic energy of one contact (normal, tangential, rolling springs): the analysis module's record (its indices
/// i, j are the system's at the time; a measurement file keeps the ids only).
using contact_energy = analysis::contact_energy<double>;

/// Steps and wall time of one stage of the protocol (a probe's copy of the system counts its own steps).
struct stage_cost {
  std::uint64_t steps = 0;
  double seconds = 0;  ///< wall time (machine-dependent; everything else of a measurement is deterministic)
};

/// Where one target phi's work went: the flocculation before it (the first target only), the compression to it, the
/// free-wall relaxation, the loading increments (wall moves), the holds at each loading point, and the
/// decompression probes (moves and holds of the copies).
struct target_costs {
  stage_cost flocculate, compress, relax, moves, holds, probes;
  std::uint64_t steps() const noexcept { return flocculate.steps + compress.steps + test_steps(); }
  /// The test's steps: everything after the compression (relaxation, moves, holds, probes).
  std::uint64_t test_steps() const noexcept { return relax.steps + moves.steps + holds.steps + probes.steps; }
  double seconds() const noexcept {
    return flocculate.seconds + compress.seconds + relax.seconds + moves.seconds + holds.seconds + probes.seconds;
  }
};

/// One sample of the flocculation stage: the free particles' network at a moment.
struct flocculation_sample {
  double time = 0;            ///< since the stage began [t]
  std::uint64_t step = 0;     ///< the system's step count
  double z_mean = 0;          ///< mean contacts of a free particle with free particles
  double largest = 0;         ///< the largest cluster of free particles over all free particles
  std::uint64_t clusters = 0; ///< clusters of free particles (a particle without contacts is one)
  bool spans = false;         ///< the largest cluster wraps around x and y (analysis::contact_clusters)
  double extent_z = 0;        ///< the largest cluster's extent along z over the wall gap
};

/// Everything measured at one target phi.
struct phi_measurement {
  double phi_target = 0;
  double phi = 0;           ///< after the free-wall relaxation (the state tested)
  double gap = 0;           ///< H_ref [D]
  std::uint64_t step = 0;   ///< step count at the relaxed state
  std::uint64_t relax_steps = 0;
  bool relaxed = false;
  std::vector<std::int64_t> ids;        ///< free particles
  std::vector<double> positions;        ///< free particles, 3 per particle, x-y wrapped into [0, L)
  std::vector<int> contact_numbers;     ///< free particles: contacts with any particle (walls included)
  std::vector<int> contact_numbers_free;  ///< free particles: contacts with free particles only
  std::vector<stress_point> loading;    ///< point 0: the relaxed state held to equilibrium
  std::vector<probe> probes;
  std::vector<contact_energy> energies_before, energies_after;  ///< at loading points 0 and 1
  dem::particles<double> snapshot;      ///< all particles at the relaxed state
  std::vector<int> snapshot_coordination;
  target_costs costs;                   ///< what reaching and testing this target cost
  /// The first target only, with a flocculation stage: its samples (the first at its start) and what ended it,
  /// "time", "spanning" or "coordination" (empty: no stage).
  std::vector<flocculation_sample> flocculation;
  std::string flocculation_end;
};

/// A progress report of a run. Work is counted in steps (a probe's copy counts its own): steps_done so far (the
/// targets done before a resume included, from their recorded costs) and an estimate of the steps that remain,
/// from the protocol itself: the remaining compression exactly (travel / (V0 dt)), each remaining test from the
/// gelled tests done so far (0.55 of the first while it is the only one, then the mean of those after it), or
/// before there is one, as the protocol's increments, holds and probes up to the expected yield, holds scaled with
/// the sample's height; the test in progress, from its own increments once it outgrows that (docs/protocol.md,
/// Progress and ETA). A caller turns steps into seconds with the run's measured step rate.
struct progress_info {
  std::string phase;            ///< e.g. "compress to phi 0.19", "test at phi 0.19, strain 0.004"
  double steps_done = 0;
  double steps_remaining = 0;   ///< estimate
  std::uint64_t step = 0;       ///< the system's step count
  double fraction() const noexcept {
    const double t = steps_done + steps_remaining;
    return t > 0 ? steps_done / t : 0.0;
  }
};
using progress_callback = std::function<void(const progress_info&)>;

/// What an observer of a run sees besides the system: where the run is and the walls' state.
struct run_sample {
  std::uint64_t step = 0;
  double time = 0;           ///< step x dt [t]
  std::size_t target = 0;    ///< index of the target phi being reached or tested
  const char* stage = "";    ///< "start", "flocculate", "compress", "relax", "move" (a loading increment) or "hold"
  double gap = 0, phi = 0;   ///< wall gap H [D] and volume fraction
  double sigma_top = 0, sigma_bottom = 0;  ///< wall compression stresses [k_n / D] of the last step
};

// ---- the run ---------------------------------------------------------------------------------------------------

namespace detail {
inline std::string short_number(double v) {  // progress messages: 4 significant digits
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}
}  // namespace detail
using detail::short_number;

/// Whether a loaded state has a finite modulus: its stress rose by at least gel_stress over the first two
/// increments. Signed: a stress that falls (the relaxed state still settling) is no rise, and NaN is none.
/// (Until 2026-12 |rise| was compared, and a suspension whose stress fell by 1.4e-6 was loaded to max_test_strain
/// with 101 holds, half the default study's time; over 40 tested states the rises of gelled ones were >= 3.1e-5,
/// of the others <= 2.1e-7: docs/accuracy.md.)
inline bool shows_modulus(double sigma_0, double sigma_2, double gel_stress) noexcept {
  return sigma_2 - sigma_0 >= gel_stress;
}

/// Where a run stands inside a target phi, at one of its safe points (between two chunks of the compression,
/// two windows of the relaxation, two increments of the test): the stage in progress, what that stage needs to go
/// on, the measurement so far and the target's costs so far. With the system's exact state it continues the run
/// bit for bit (docs/protocol.md, Checkpoints).
struct target_progress {
  std::string stage;  ///< "flocculate", "compress", "relax" or "test"
  // flocculate and compress: (compress: the gap it started from,) the planned steps and the steps done
  double h_start = 0;
  std::uint64_t planned = 0, done = 0;
  // relax: its steps so far and whether the last check found both stresses negligible
  std::uint64_t relax_steps = 0;
  bool quiet = false;
  // test: the reference gap, the last increment done, the running modulus estimate, the test's steps after its
  // zero-strain hold began
  double h_ref = 0;
  int increment = 0;
  double modulus = 0, base = 0;
  phi_measurement measurement;  ///< the target's measurement so far (from the test on with structure and snapshot)
  target_costs costs;           ///< the target's costs so far
};

/// A saved run state (see write_checkpoint / read_checkpoint in checkpoint.hpp): between target phis the particles
/// and the contact records (a resume re-derives the rest, and so does the uninterrupted run: checkpoint()); inside
/// a target (`inside` set) the system's exact state, from which the run continues bit for bit.
template <class Record, class Exact>
struct run_state {
  std::size_t next_target = 0;  ///< index of the next target phi to reach (inside: the target in progress)
  std::uint64_t step = 0;
  dem::particles<double> particles;
  std::vector<Record> contacts;
  std::optional<target_progress> inside;
  Exact exact;  ///< with `inside` only
};

template <class Law, class Thermostat>
class consolidation {
 public:
  using law_type = Law;
  using thermostat_type = Thermostat;
  using system_type = dem::system<Law, Thermostat>;
  using record_type = typename system_type::contact_record;
  using exact_type = typename system_type::exact_state;
  using state_type = run_state<record_type, exact_type>;

  /// A fresh run from the scene's initial configuration.
  explicit consolidation(scene sc, progress_callback progress = {})
      : sc_(std::move(sc)), progress_(std::move(progress)) {
    set_run_constants();
    auto c = make_initial_configuration(sc_);
    if (orders_by_cells(sc_)) order_by_cells(c);
    sys_ = make_system(std::move(c.particles));
    find_walls();
  }

  /// Continues from a saved state (the same scene).
  consolidation(scene sc, const state_type& st, progress_callback progress = {})
      : sc_(std::move(sc)), progress_(std::move(progress)) {
    set_run_constants();
    next_ = st.next_target;
    if (st.inside) {
      if (finished())
        throw_invalid_argument("gelmech::protocol::consolidation", "next target", next_,
                               "is past the last target phi (a state inside a target)");
      sys_ = make_system(st.exact.state);
      find_walls();
      sys_->restore_exactly(st.exact);
      resume_ = st.inside;
    } else {
      sys_ = make_system(st.particles);
      find_walls();
      sys_->restore(st.step, st.contacts);
    }
  }

  const scene& parameters() const noexcept { return sc_; }

  /// The run's time step: dt_fraction x the law's critical step for the scene's spheres (D = m = 1), the same limit
  /// the system checks.
  static double time_step(const scene& sc) { return time_step(sc, Law::mix(law_params<Law>(sc))); }
  static double time_step(const scene& sc, const typename Law::coeffs& c) {
    return sc.dt_fraction * contact::critical_time_step<Law>(c, {{0.5, 1.0}}).dt_critical;
  }
  /// The protocol's estimate of a whole run's steps from the scene alone (every compression exactly, every test
  /// as prior_test_steps), for the progress of runs not started yet; a running one reports better
  /// (progress_info).
  static double estimated_steps(const scene& sc) {
    sc.validate();
    return estimated_steps(sc, time_step(sc));
  }
  static double estimated_steps(const scene& sc, double dt) {
    double steps = double(flocculation_steps(sc, dt)), gap = sc.initial_gap();
    for (double phi : sc.phi_targets) {
      steps += compression_steps(sc, dt, gap, phi) + prior_test_steps(sc, dt);
      gap = sc.gap_at(phi);
    }
    return steps;
  }
  /// The flocculation stage's longest run in steps, flocculate_time rounded to steps (at least one; 0 without the
  /// stage); its samples are flocculate_every apart, rounded to steps in the same way.
  static std::uint64_t flocculation_steps(const scene& sc, double dt) {
    if (!(sc.flocculate_time > 0)) return 0;
    return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(sc.flocculate_time / dt)));
  }
  double dt() const noexcept { return dt_; }
  double side() const noexcept { return side_; }
  double wall_speed() const noexcept { return sc_.wall_speed(); }
  std::size_t next_target() const noexcept { return next_; }
  bool finished() const noexcept { return next_ >= sc_.phi_targets.size(); }
  const system_type& system() const noexcept { return *sys_; }

  /// The current wall gap H [D] and volume fraction.
  double gap() const { return sys_->state().x[3 * top0_ + 2] - sys_->state().x[3 * bot0_ + 2]; }
  double phi() const { return sc_.particle_volume() / (side_ * side_ * gap()); }

  /// The run state at this point: between target phis, or, called from a safe-point callback (on_safe_point), the
  /// state inside the target, exact.
  state_type save() const {
    state_type st;
    st.next_target = next_;
    st.step = sys_->step_count();
    if (here_) {
      st.inside = *here_;
      st.inside->measurement = *here_m_;
      st.exact = sys_->exact_checkpoint();
      st.particles = st.exact.state;
      return st;
    }
    st.particles = sys_->state();
    st.contacts = sys_->contact_records();
    return st;
  }

  /// Calls f(*this) at every safe point inside a target (between chunks of the compression, windows of the
  /// relaxation, increments of the test), where save() returns the exact state inside the target. Saving there does
  /// not change the run: a callback that writes checkpoints by wall time leaves the trajectory bitwise the same.
  void on_safe_point(std::function<void(const consolidation&)> f) { safe_point_ = std::move(f); }
  /// Whether this run continues inside a target (it was constructed from a state saved at a safe point, and has not
  /// reached that point again yet).
  bool resuming_inside() const noexcept { return resume_.has_value(); }

  /// Round trip through the saved state: the uninterrupted run continues exactly as a resumed one would.
  state_type checkpoint() {
    state_type st = save();
    sys_ = make_system(st.particles);
    sys_->restore(st.step, st.contacts);
    return st;
  }

  /// Runs stages 0-3 for the next target phi (0, the flocculation, before the first only) and returns its
  /// measurements.
  phi_measurement advance() {
    phi_measurement m = prepare();
    complete(m);
    return m;
  }

  /// The first half of advance(): the flocculation (before the first target, if the scene has the stage), the
  /// compression to the next target phi and the free-wall relaxation there. The returned measurement holds the
  /// target, the flocculation's record and the relaxation; complete() tests the state and finishes it. Between the
  /// two, save() is the relaxed, untested state (a study of the test's own settings starts each variant's test from
  /// it: gelmech-test-knobs).
  phi_measurement prepare() {
    if (finished()) throw_invalid_argument("gelmech::protocol::consolidation::prepare", "next target", next_,
                                           "is past the last target phi");
    const double target = sc_.phi_targets[next_];
    phi_measurement m;
    m.phi_target = target;
    costs_ = target_costs{};
    const bool flocculates = next_ == 0 && sc_.flocculate_time > 0;
    const std::string from = resume_ ? resume_->stage : flocculates ? "flocculate" : "compress";
    if (resume_) {  // inside this target: its measurement and costs so far
      m = std::move(resume_->measurement);
      costs_ = resume_->costs;
    }
    if (from == "flocculate") {
      stage_timer t(costs_.flocculate, *sys_, &active_timer_);
      flocculate(m);
    }
    if (from == "flocculate" || from == "compress") {
      stage_timer t(costs_.compress, *sys_, &active_timer_);
      compress_to(target, m);
    }
    if (from == "flocculate" || from == "compress" || from == "relax") {
      stage_timer t(costs_.relax, *sys_, &active_timer_);
      relax_walls(m);
    }
    return m;
  }

  /// The second half of advance(): the stepwise loading test with its probes on the current state (for m of
  /// prepare(), or, in a consolidation restored from a save() taken there, a copy of it); then the next target.
  void complete(phi_measurement& m) {
    if (finished()) throw_invalid_argument("gelmech::protocol::consolidation::complete", "next target", next_,
                                           "is past the last target phi");
    test(m);
    m.costs = costs_;
    done_targets_.emplace_back(costs_, m.loading.size() > 3);
    costs_ = target_costs{};
    ++next_;
  }

 private:
  scene sc_;
  progress_callback progress_;
  double side_ = 0, dt_ = 0;
  typename Law::coeffs coeffs_{};
  dem::box<double> box_;
  std::unique_ptr<system_type> sys_;
  std::vector<std::size_t> bottom_, top_;
  std::size_t bot0_ = 0, top0_ = 0;
  std::size_t next_ = 0;
  target_costs costs_;  // of the target in progress
  // Progress bookkeeping: the costs of the targets done, with whether they were gelled (only gelled tests
  // predict the later ones).
  std::vector<std::pair<target_costs, bool>> done_targets_;
  struct observer {
    std::uint64_t every;
    std::function<void(const system_type&, const run_sample&)> f;
  };
  std::vector<observer> observers_;
  // Safe points: the callback, the progress inside the target while it runs (save() reads them), the stage timer
  // running there (flushed into costs_ first), and the progress a resumed run continues from.
  std::function<void(const consolidation&)> safe_point_;
  const target_progress* here_ = nullptr;
  const phi_measurement* here_m_ = nullptr;
  class stage_timer;
  stage_timer* active_timer_ = nullptr;
  std::optional<target_progress> resume_;

  run_sample sample(const system_type& s, const char* stage) const {
    run_sample r;
    r.step = s.step_count();
    r.time = double(r.step) * dt_;
    r.target = next_;
    r.stage = stage;
    r.gap = s.state().x[3 * top0_ + 2] - s.state().x[3 * bot0_ + 2];
    r.phi = sc_.particle_volume() / (side_ * side_ * r.gap);
    const auto [top, bot] = wall_stresses(s);
    r.sigma_top = top;
    r.sigma_bottom = bot;
    return r;
  }

  // n steps of s with the extra forces; the run's own system stops at each observed step for its observers.
  template <class Extra = dem::no_extra_forces>
  void run_steps(system_type& s, std::uint64_t n, const char* stage, Extra&& extra = Extra{}) const {
    if (observers_.empty() || &s != sys_.get()) {
      s.run(n, extra);
      return;
    }
    while (n > 0) {
      std::uint64_t chunk = n;
      for (const auto& o : observers_) chunk = std::min(chunk, o.every - s.step_count() % o.every);
      s.run(chunk, extra);
      n -= chunk;
      for (const auto& o : observers_)
        if (s.step_count() % o.every == 0) o.f(s, sample(s, stage));
    }
  }

  // Adds the steps a system made and the wall time elapsed during its lifetime to a stage's cost; registered in
  // `slot` while it runs, so that a safe point inside its stage can flush what it has counted so far.
  class stage_timer {
   public:
    stage_timer(stage_cost& c, const system_type& s, stage_timer** slot = nullptr)
        : c_(c), s_(s), steps0_(s.step_count()), t0_(std::chrono::steady_clock::now()), slot_(slot) {
      if (slot_) *slot_ = this;
    }
    ~stage_timer() {
      flush();
      if (slot_) *slot_ = nullptr;
    }
    void flush() {
      const auto now = std::chrono::steady_clock::now();
      c_.steps += s_.step_count() - steps0_;
      c_.seconds += std::chrono::duration<double>(now - t0_).count();
      steps0_ = s_.step_count();
      t0_ = now;
    }
    stage_timer(const stage_timer&) = delete;
    stage_timer& operator=(const stage_timer&) = delete;

   private:
    stage_cost& c_;
    const system_type& s_;
    std::uint64_t steps0_;
    std::chrono::steady_clock::time_point t0_;
    stage_timer** slot_;
  };

  // A safe point of the stage in progress: p holds its own state; the measurement so far is m.
  void safe_point(target_progress p, const phi_measurement& m) {
    if (!safe_point_) return;
    if (active_timer_) active_timer_->flush();
    p.costs = costs_;
    here_ = &p;
    here_m_ = &m;
    struct reset {
      consolidation& c;
      ~reset() { c.here_ = nullptr, c.here_m_ = nullptr; }
    } r{*this};
    safe_point_(*this);
  }

  Thermostat make_thermostat() const {
    if constexpr (std::is_same_v<Thermostat, dem::langevin<double>>) {
      return Thermostat({sc_.kT(), sc_.langevin_damp, true, sc_.seed});
    } else {
      return Thermostat({sc_.langevin_damp, true});
    }
  }

  // Box and time step follow from the scene: dt = dt_fraction x the law's critical step for the scene's spheres
  // (D = m = 1), the same limit the system checks.
  void set_run_constants() {
    sc_.validate();
    side_ = sc_.box_side();
    box_ = scene_box(sc_);
    coeffs_ = Law::mix(law_params<Law>(sc_));  // the one mix of this run: the time step and every system use it
    dt_ = time_step(sc_, coeffs_);
    check_run_length(sc_, dt_);
  }

  // A scene whose run would take more than max_run_steps steps (V0 = 1e-12, dt_fraction = 1e-300, kt = 1e300 ...)
  // is refused before it starts, naming the inputs the count follows from.
  static void check_run_length(const scene& sc, double dt) {
    const double steps = estimated_steps(sc, dt);
    if (steps <= sc.max_run_steps) return;
    using gelmech::detail::format_value;
    const double crit = dt / sc.dt_fraction;
    const std::string why =
        "steps exceed max_run_steps = " + format_value(sc.max_run_steps) + ": they follow from the wall speed V0 = " +
        format_value(sc.wall_speed()) + " D/t (" +
        (sc.V0 > 0 ? std::string("the scene's V0") : "from gilabert_margin = " + format_value(sc.gilabert_margin)) +
        (sc.increment_speed > 0 ? ", increment_speed = " + format_value(sc.increment_speed) : std::string()) +
        ") and the time step dt = " + format_value(dt) + " t (dt_fraction = " + format_value(sc.dt_fraction) +
        " x the law's critical step " + format_value(crit) + " t, which kt = " + format_value(sc.kt) +
        " and restitution = " + format_value(sc.restitution) + " set" +
        (sc.flocculate_time > 0 ? "; the flocculation stage adds flocculate_time = " +
                                      format_value(sc.flocculate_time) + " t" : std::string()) + ")";
    throw_invalid_argument("gelmech::protocol::consolidation", "the run's estimated step count", steps, why.c_str());
  }

  std::unique_ptr<system_type> make_system(dem::particles<double> p) const {
    dem::settings<double> st;
    st.dt = dt_;
    st.skin = sc_.skin;
    st.threads = sc_.threads;
    return std::make_unique<system_type>(dem::premixed, std::move(p), box_, coeffs_, st, make_thermostat());
  }

  void find_walls() {
    bottom_.clear();
    top_.clear();
    const auto& p = sys_->state();
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.group[i] == bottom_wall) bottom_.push_back(i);
      if (p.group[i] == top_wall) top_.push_back(i);
    }
    if (bottom_.empty() || top_.empty())
      throw_invalid_argument("gelmech::protocol::consolidation", "walls", bottom_.size(), "must both exist");
    bot0_ = bottom_.front();
    top0_ = top_.front();
  }

  // Steps of a target's test (relaxation, moves, holds, probes) from the protocol alone: the increments up to
  // beyond_yield times the expected yield strain (0.55 e_c of Eq. 15: the measured ratio is 0.4-0.9,
  // docs/reproduction.md), each about four windows of holding, and the probes every probe_every increments up to
  // two past the yield (about min(6, amplitude / unload_increment) + 2 holds each), plus a relaxation. Four windows
  // and the relaxation's 2000 steps are the default scene's measure; a taller sample relaxes longer (a hold ends
  // when the stress has crossed the sample and both walls agree: a time that grows with the height), so both scale
  // with the scene's initial gap over the default scene's (hold_scale; docs/protocol.md, Progress and ETA).
  double prior_test_steps() const { return prior_test_steps(sc_, dt_); }
  static double hold_scale(const scene& sc) { return std::max(1.0, sc.initial_gap() / scene{}.initial_gap()); }
  static double prior_test_steps(const scene& sc, double dt) {
    const double de = sc.strain_increment;
    const double n_yield = prior_yield_increments(sc);
    const double n_inc = prior_increments(sc);
    const double scale = hold_scale(sc);
    const double hold = 4.0 * sc.equilibrium_window * scale;
    const double v = sc.increment_speed > 0 ? sc.increment_speed : sc.wall_speed();
    const double move = std::max(1.0, de * sc.gap_at(sc.max_phi()) / 2 / (v * dt));
    double probes = 0;
    if (sc.probe_every > 0)
      for (double k = sc.probe_every; k <= std::min(n_inc, n_yield + 2.0 * sc.probe_every); k += sc.probe_every)
        probes += (std::min(6.0, k * de / sc.unload_increment) + 2) * (hold + move);
    return 2000.0 * scale + n_inc * (move + hold) + probes;
  }
  // The prior's increments up to the expected yield strain (0.55 e_c), and up to the end of the test (beyond_yield
  // times that, at least 3, at most max_test_strain).
  static double prior_yield_increments(const scene& sc) {
    const double ec = theory::critical_strain(theory::particle_contact(1.0, sc.kt, sc.mu, sc.F0, 1.0));
    return std::ceil(0.55 * ec / sc.strain_increment);
  }
  static double prior_increments(const scene& sc) {
    const double max_inc = std::floor(sc.max_test_strain / sc.strain_increment + 1e-9);
    return std::max(3.0, std::min(max_inc, std::ceil(sc.beyond_yield * prior_yield_increments(sc))));
  }
  // The test of target phi: the protocol's estimate, or, once gelled targets were tested, what they cost, but not
  // below the protocol's estimate (holds cannot end before their windows). The first gelled target, nearest the gel
  // point, relaxes slowest: while it is the only one, a later test is estimated at first_gelled_share of it (the
  // second gelled test over the first measured 0.41-0.68, median 0.55, in 6 of 7 runs at N = 1000-20000; the
  // seventh, 3.7); from the second on, as the mean of the gelled tests after the first (they stay within about 2x
  // of one another; docs/protocol.md, Progress and ETA).
  static constexpr double first_gelled_share = 0.55;
  double test_estimate() const {
    const double prior = prior_test_steps();
    double sum = 0;
    int n = 0;
    bool first = true;
    double first_steps = 0;
    for (const auto& [c, gelled] : done_targets_) {
      if (!gelled) continue;
      const double steps = double(c.test_steps());
      if (first) {
        first_steps = steps;
        first = false;
      } else {
        sum += steps;
        ++n;
      }
    }
    if (n > 0) return std::max(prior, sum / n);
    if (!first) return std::max(prior, first_gelled_share * first_steps);
    return prior;
  }
  // Compression steps from the gap H to the target phi at V0 (both walls move: travel (H - H_target) / 2).
  double compression_steps(double gap_from, double phi) const { return compression_steps(sc_, dt_, gap_from, phi); }
  static double compression_steps(const scene& sc, double dt, double gap_from, double phi) {
    const double h = sc.gap_at(phi);
    return gap_from > h ? (gap_from - h) / 2 / (sc.wall_speed() * dt) : 0.0;
  }

  // stage_done / stage_left: steps done and (estimated) left of the stage in progress, beyond what costs_ holds
  // already; test_ahead: the target's test is still to come (its estimate is added).
  void report(const std::string& phase, double stage_done, double stage_left, bool test_ahead) {
    if (!progress_) return;
    progress_info p;
    p.phase = phase;
    p.step = sys_->step_count();
    double done = 0;
    for (const auto& t : done_targets_) done += double(t.first.steps());
    p.steps_done = done + double(costs_.steps()) + stage_done;
    const auto& targets = sc_.phi_targets;
    const double test = test_estimate();  // the same for every test to come
    double left = stage_left + (test_ahead ? test : 0.0);
    double gap = sc_.gap_at(targets[next_]);
    for (std::size_t k = next_ + 1; k < targets.size(); ++k) {
      left += compression_steps(gap, targets[k]) + test;
      gap = sc_.gap_at(targets[k]);
    }
    p.steps_remaining = left;
    progress_(p);
  }

 public:
  /// Tells the progress estimate about a target done before this object existed (a resumed run).
  void note_done(const target_costs& c, bool gelled) { done_targets_.emplace_back(c, gelled); }

  /// Calls f(system, sample) whenever the run's system reaches a step that is a multiple of `every` (> 0), in
  /// every stage (the decompression probes run on copies and are not observed). The run is split at those steps,
  /// which leaves its trajectory bitwise unchanged. observe_now() calls every observer at the current step.
  void observe(std::uint64_t every, std::function<void(const system_type&, const run_sample&)> f) {
    if (every == 0) throw_invalid_argument("gelmech::protocol::consolidation::observe", "every", every, "must be > 0");
    observers_.push_back({every, std::move(f)});
  }
  void observe_now(const char* stage) const {
    for (const auto& o : observers_) o.f(*sys_, sample(*sys_, stage));
  }

 private:

  // Compression stresses of the two walls [k_n / D]: positive when the network pushes the walls apart.
  std::pair<double, double> wall_stresses() const { return wall_stresses(*sys_); }
  std::pair<double, double> wall_stresses(const system_type& s) const {
    const auto& f = s.state().f;
    double top = 0, bot = 0;
    for (std::size_t i : top_) top += f[3 * i + 2];
    for (std::size_t i : bottom_) bot += f[3 * i + 2];
    const double area = side_ * side_;
    return {top / area, -bot / area};
  }

  void set_wall_speed(double v) {  // both walls close at v (> 0) or open (< 0)
    sys_->set_group_velocity(bottom_wall, {0, 0, v});
    sys_->set_group_velocity(top_wall, {0, 0, -v});
  }

  void set_test_conditions(bool testing) {
    if constexpr (std::is_same_v<Thermostat, dem::langevin<double>>) {
      auto& th = sys_->thermostat();
      th.set_kT(testing && !sc_.brownian_in_tests ? 0.0 : (sc_.brownian ? sc_.kT() : 0.0));
      th.set_damp(testing ? sc_.test_damp : sc_.langevin_damp);
    } else {
      sys_->thermostat().set_damp(testing ? sc_.test_damp : sc_.langevin_damp);
    }
  }

  // Stage 0: the walls stay where they are while the free particles flocculate under the compression's Brownian
  // motion and drag; a sample every flocculate_every (rounded to steps), each followed by the end check and, if the
  // stage goes on, a safe point.
  void flocculate(phi_measurement& m) {
    set_test_conditions(false);
    const std::uint64_t total = flocculation_steps(sc_, dt_);
    const auto every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(sc_.flocculate_every / dt_)));
    std::uint64_t k = 0;
    if (resume_ && resume_->stage == "flocculate") {
      k = resume_->done;
      resume_.reset();
    } else {
      m.flocculation.push_back(flocculation_now(0));
    }
    std::string end = flocculation_ended(m.flocculation.back());
    while (end.empty() && k < total) {
      run_steps(*sys_, std::min(every, total - k), "flocculate");
      k += std::min(every, total - k);
      m.flocculation.push_back(flocculation_now(k));
      end = flocculation_ended(m.flocculation.back());
      report("flocculate, t = " + short_number(double(k) * dt_), double(k),
             double(total - k) + compression_steps(gap(), sc_.phi_targets[next_]), true);
      if (end.empty() && k < total) {
        target_progress p;
        p.stage = "flocculate";
        p.planned = total;
        p.done = k;
        safe_point(std::move(p), m);
      }
    }
    m.flocculation_end = end.empty() ? "time" : end;
  }
  // The free particles' network now, k steps into the stage.
  flocculation_sample flocculation_now(std::uint64_t k) const {
    const auto& p = sys_->state();
    std::vector<std::pair<std::size_t, std::size_t>> bonds;
    sys_->for_each_contact([&](std::size_t i, std::size_t j, const auto&, const auto&, const double*) {
      if (p.group[i] == network && p.group[j] == network) bonds.emplace_back(i, j);
    });
    std::vector<bool> member(p.size());
    std::size_t n_free = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      member[i] = p.group[i] == network;
      if (member[i]) ++n_free;
    }
    const auto c = analysis::contact_clusters(p.x, bonds, box_, member);
    flocculation_sample f;
    f.time = double(k) * dt_;
    f.step = sys_->step_count();
    f.z_mean = 2.0 * double(bonds.size()) / double(n_free);
    f.largest = c.largest_fraction();
    f.clusters = c.clusters();
    f.spans = c.spans(0, box_);
    f.extent_z = c.extent[0][2] / gap();
    return f;
  }
  // What ends the stage at this sample ("" if nothing).
  std::string flocculation_ended(const flocculation_sample& f) const {
    if (sc_.flocculate_until == "spanning" && f.spans) return "spanning";
    if (sc_.flocculate_until == "coordination" && f.z_mean >= sc_.flocculate_z) return "coordination";
    return "";
  }

  // Stage 1 / 3: both walls close at V0 until the gap of the target phi. Safe points between its 50 chunks (m: the
  // target's measurement so far, which holds the flocculation of the first).
  void compress_to(double target, const phi_measurement& m) {
    set_test_conditions(false);
    const double v0 = sc_.wall_speed();
    const double h_target = sc_.gap_at(target);
    const bool resumed = resume_ && resume_->stage == "compress";
    const double h_start = resumed ? resume_->h_start : gap();
    const std::uint64_t k0 = resumed ? resume_->done : 0;
    if (resumed) resume_.reset();  // the walls move at the saved speed: the exact state has it
    if (!(h_target < h_start)) return;  // already there (a relaxation opened it less than it was compressed)
    const double travel = (h_start - h_target) / 2;
    const auto nsteps = static_cast<std::uint64_t>(std::ceil(travel / (v0 * dt_)));
    if (!resumed) set_wall_speed(travel / (double(nsteps) * dt_));  // lands exactly on the target gap
    const std::uint64_t chunk = std::max<std::uint64_t>(1, nsteps / 50);
    for (std::uint64_t k = k0; k < nsteps; k += chunk) {
      run_steps(*sys_, std::min(chunk, nsteps - k), "compress");
      const double d = double(std::min(k + chunk, nsteps));
      report("compress to phi " + short_number(target), d, double(nsteps) - d, true);
      if (k + chunk < nsteps) {
        target_progress p;
        p.stage = "compress";
        p.h_start = h_start;
        p.planned = nsteps;
        p.done = k + chunk;
        safe_point(std::move(p), m);
      }
    }
    set_wall_speed(0);
  }

  // Stage 2a: the walls move freely (rigid layers of mass M = n_w m with drag M v / wall_damp) until both wall
  // stresses are below relax_stress.
  void relax_walls(phi_measurement& m) {
    set_test_conditions(true);
    const double mw = double(top_.size()), dt = dt_, damp = sc_.wall_damp;
    double vt = 0, vb = 0;  // top and bottom wall velocities (z)
    auto free_walls = [&](system_type& s) {
      const auto& f = s.state().f;
      double ft = 0, fb = 0;
      for (std::size_t i : top_) ft += f[3 * i + 2];
      for (std::size_t i : bottom_) fb += f[3 * i + 2];
      vt += dt * (ft / mw - vt / damp);
      vb += dt * (fb / mw - vb / damp);
      s.set_group_velocity(top_wall, {0, 0, vt});
      s.set_group_velocity(bottom_wall, {0, 0, vb});
    };
    std::uint64_t steps = 0;
    const auto window = static_cast<std::uint64_t>(sc_.equilibrium_window);
    bool ok = false, quiet = false;
    if (resume_ && resume_->stage == "relax") {  // the walls' velocities are the exact state's
      steps = resume_->relax_steps;
      quiet = resume_->quiet;
      vt = sys_->state().v[3 * top0_ + 2];
      vb = sys_->state().v[3 * bot0_ + 2];
      resume_.reset();
    }
    while (steps < static_cast<std::uint64_t>(sc_.max_relax_steps)) {
      run_steps(*sys_, window, "relax", free_walls);
      steps += window;
      const auto [st, sb] = wall_stresses();
      // Negligible stress at both walls in two consecutive checks (a single check can catch an oscillating wall
      // at its zero crossing).
      const bool small = std::abs(st) < sc_.relax_stress && std::abs(sb) < sc_.relax_stress;
      if (small && quiet) {
        ok = true;
        break;
      }
      quiet = small;
      // The relaxation of a tall sample runs for minutes: the progress line follows it window by window.
      report("relax at phi " + short_number(m.phi_target), double(steps),
             std::max(0.0, test_estimate() - double(steps)), false);
      if (steps < static_cast<std::uint64_t>(sc_.max_relax_steps)) {
        target_progress p;
        p.stage = "relax";
        p.relax_steps = steps;
        p.quiet = quiet;
        safe_point(std::move(p), m);
      }
    }
    set_wall_speed(0);
    m.relax_steps = steps;
    m.relaxed = ok;
    report("relax at phi " + short_number(m.phi_target), double(steps),
           std::max(0.0, test_estimate() - double(steps)), false);
  }

  // Holds the walls fixed until static equilibrium: every window steps, |s_top - s_bottom| <= rtol |s| + atol
  // and the mean stress changed by <= rtol |s| + atol over the window.
  // hold_method "fire": the free particles relax by FIRE (Bitzek et al., PRL 97, 170201, 2006) at the run's fixed
  // time step instead of under the solvent drag: after each step's forces, P = sum F.v + T.omega; while P > 0 the
  // velocities turn towards the forces, v <- (1 - a) v + a |v| F/|F| (and likewise the spins with the torques),
  // a shrinking by 0.99 per step after 5 steps downhill; when P <= 0 every velocity and spin is zeroed and a = 0.1.
  // Contact histories follow the motion as in any step, so the state reached is a static state of the same law;
  // the accuracy study compares it with the damped one (docs/accuracy.md).
  struct fire_mixer {
    double alpha = 0.1;
    int downhill = 0;
    void operator()(system_type& s) {
      auto& p = s.state_mut();
      const std::size_t n = p.size();
      double P = 0, vv = 0, ff = 0, ww = 0, tt = 0;
      for (std::size_t i = 0; i < n; ++i) {
        if (p.mode[i] != dem::motion::free) continue;
        for (int k = 0; k < 3; ++k) {
          const double v = p.v[3 * i + k], f = p.f[3 * i + k], w = p.omega[3 * i + k], t = p.torque[3 * i + k];
          P += f * v + t * w;
          vv += v * v;
          ff += f * f;
          ww += w * w;
          tt += t * t;
        }
      }
      if (P > 0) {
        const double cv = ff > 0 ? alpha * std::sqrt(vv / ff) : 0.0, cw = tt > 0 ? alpha * std::sqrt(ww / tt) : 0.0;
        for (std::size_t i = 0; i < n; ++i) {
          if (p.mode[i] != dem::motion::free) continue;
          for (int k = 0; k < 3; ++k) {
            p.v[3 * i + k] = (1 - alpha) * p.v[3 * i + k] + cv * p.f[3 * i + k];
            p.omega[3 * i + k] = (1 - alpha) * p.omega[3 * i + k] + cw * p.torque[3 * i + k];
          }
        }
        if (++downhill > 5) alpha *= 0.99;
      } else {
        for (std::size_t i = 0; i < n; ++i) {
          if (p.mode[i] != dem::motion::free) continue;
          for (int k = 0; k < 3; ++k) p.v[3 * i + k] = p.omega[3 * i + k] = 0;
        }
        alpha = 0.1;
        downhill = 0;
      }
    }
  };

  stress_point hold(system_type& s, double strain) const {
    stress_point p;
    p.strain = strain;
    const auto window = static_cast<std::uint64_t>(sc_.equilibrium_window);
    double last = std::numeric_limits<double>::quiet_NaN();
    const bool fire = sc_.hold_method == "fire";
    fire_mixer mixer;
    if (fire) s.thermostat().set_damp(1e12);  // no solvent drag: FIRE does the damping
    while (p.hold_steps < static_cast<std::uint64_t>(sc_.max_hold_steps)) {
      if (fire)
        run_steps(s, window, "hold", mixer);
      else
        run_steps(s, window, "hold");
      p.hold_steps += window;
      const auto [top, bot] = wall_stresses(s);
      const double mean = 0.5 * (top + bot);
      const double tol = sc_.equilibrium_rtol * std::abs(mean) + sc_.equilibrium_atol;
      p.sigma_top = top;
      p.sigma_bottom = bot;
      if (std::abs(top - bot) <= tol && std::abs(mean - last) <= tol) {
        p.converged = true;
        break;
      }
      last = mean;
    }
    if (fire) {  // the next stage moves the walls under the test drag again, from rest
      s.thermostat().set_damp(sc_.test_damp);
      auto& q = s.state_mut();
      for (std::size_t i = 0; i < q.size(); ++i)
        if (q.mode[i] == dem::motion::free)
          for (int k = 0; k < 3; ++k) q.v[3 * i + k] = q.omega[3 * i + k] = 0;
    }
    return p;
  }

  // Moves both walls so that the gap changes by dgap (> 0 closes) at the increment speed.
  void move_gap(system_type& s, double dgap) const {
    const double v = sc_.increment_speed > 0 ? sc_.increment_speed : sc_.wall_speed();
    const double travel = std::abs(dgap) / 2;
    const auto nsteps = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::ceil(travel / (v * dt_))));
    const double u = (dgap > 0 ? 1.0 : -1.0) * travel / (double(nsteps) * dt_);
    s.set_group_velocity(bottom_wall, {0, 0, u});
    s.set_group_velocity(top_wall, {0, 0, -u});
    run_steps(s, nsteps, "move");
    s.set_group_velocity(bottom_wall, {0, 0, 0});
    s.set_group_velocity(top_wall, {0, 0, 0});
  }

  void record_structure(phi_measurement& m) const {
    const auto& p = sys_->state();
    m.gap = gap();
    m.phi = phi();
    m.step = sys_->step_count();
    const auto z = sys_->contact_numbers();
    std::vector<int> zfree(p.size(), 0);
    sys_->for_each_contact([&](std::size_t i, std::size_t j, const auto&, const auto&, const double*) {
      if (p.group[i] == network && p.group[j] == network) {
        ++zfree[i];
        ++zfree[j];
      }
    });
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.group[i] != network) continue;
      m.ids.push_back(p.id[i]);
      for (int k = 0; k < 3; ++k) m.positions.push_back(p.x[3 * i + k]);
      m.contact_numbers.push_back(z[i]);
      m.contact_numbers_free.push_back(zfree[i]);
    }
    m.snapshot = p;
    m.snapshot_coordination = z;
  }

  // Stage 2b-c: stepwise loading with decompression probes, beyond the offset yield strain.
  // Safe points between increments (after each increment's probe).
  void test(phi_measurement& m) {
    set_test_conditions(true);
    const double de = sc_.strain_increment;
    const auto max_inc = static_cast<int>(std::floor(sc_.max_test_strain / de + 1e-9));
    double h_ref = 0, base = 0;
    double modulus = 0;  // running estimate from the first increments, for the offset criterion
    int k0 = 1;
    if (resume_ && resume_->stage == "test") {
      h_ref = resume_->h_ref;
      base = resume_->base;
      modulus = resume_->modulus;
      k0 = resume_->increment + 1;
      resume_.reset();
    } else {
      h_ref = gap();
      {
        const stage_timer t(costs_.holds, *sys_);
        m.loading.push_back(hold(*sys_, 0.0));
      }
      record_structure(m);
      m.energies_before = analysis::contact_energies(*sys_);
      base = test_steps();  // the relaxation and the hold at zero strain
    }
    for (int k = k0; k <= max_inc; ++k) {
      const double strain = k * de;
      {
        const stage_timer t(costs_.moves, *sys_);
        move_gap(*sys_, de * h_ref);
      }
      {
        const stage_timer t(costs_.holds, *sys_);
        m.loading.push_back(hold(*sys_, strain));
      }
      if (k == 2 && !shows_modulus(m.loading[0].sigma(), m.loading[2].sigma(), sc_.gel_stress)) break;
      if (k == 1) m.energies_after = analysis::contact_energies(*sys_);
      if (k <= 3) modulus = (m.loading.back().sigma() - m.loading.front().sigma()) / strain;
      // Probes until two in a row fail to recover (the yield strain is then bracketed; later probes only cost).
      const bool probing = m.probes.size() < 2 || m.probes[m.probes.size() - 1].recovered ||
                           m.probes[m.probes.size() - 2].recovered;
      if (sc_.probe_every > 0 && k % sc_.probe_every == 0 && probing) {
        // The elastic baseline: the residual strain of the first (smallest) probe. Unloading branches of an
        // elastic state end at a zero-stress strain slightly off the loading origin (they are softer than the
        // loading line: frictional springs slide back), the same for every amplitude until the network yields
        // (docs/reproduction.md, "Where unloading reaches zero stress").
        const double e0 = modulus > 0 ? -m.loading.front().sigma() / modulus : 0.0;
        const bool first = m.probes.empty() || !std::isfinite(m.probes.front().residual_strain);
        m.probes.push_back(decompress(h_ref, strain, first ? e0 : m.probes.front().residual_strain, first));
      }
      // Past the offset yield by the factor beyond_yield: the curve fell below the offset line E (e - offset)
      // at some strain e_y and the strain reached beyond_yield e_y.
      double ey = 0;
      if (k > 3 && modulus > 0)
        for (const auto& q : m.loading)
          if (q.strain > sc_.offset && q.sigma() < modulus * (q.strain - sc_.offset)) {
            ey = q.strain;
            break;
          }
      const double tested = test_steps();
      report("test at phi " + short_number(m.phi_target) + ", strain " + short_number(strain), 0.0,
             test_left(tested, tested - base, k, ey), false);
      if (ey > 0 && strain >= sc_.beyond_yield * ey) break;
      if (k < max_inc) {
        target_progress p;
        p.stage = "test";
        p.h_ref = h_ref;
        p.increment = k;
        p.modulus = modulus;
        p.base = base;
        safe_point(std::move(p), m);
      }
    }
  }

  double test_steps() const { return double(costs_.test_steps()); }

  // Steps left of the test in progress after increment k (tested: its steps so far, of which `increments` after the
  // hold at zero strain; ey: the offset yield strain once seen, else 0): the estimate's remainder, or, when more,
  // the increments still to come (up to beyond_yield ey once the yield is seen, else the prior's count) at the mean
  // cost of the increments so far, probes included. From k = 2 only: the test of a suspension ends there.
  double test_left(double tested, double increments, int k, double ey) const {
    const double left = std::max(0.0, test_estimate() - tested);
    if (k < 2) return left;
    const double max_inc = std::floor(sc_.max_test_strain / sc_.strain_increment + 1e-9);
    const double end = ey > 0 ? std::ceil(sc_.beyond_yield * ey / sc_.strain_increment - 1e-9)
                              : std::max(prior_increments(sc_), double(k + 1));
    return std::max(left, increments / k * std::max(0.0, std::min(max_inc, end) - k));
  }

  // A copy of the loaded network unloads in steps until its stress falls to zero.
  probe decompress(double h_ref, double strain, double baseline, bool first) {
    probe pr;
    pr.from_strain = strain;
    system_type s = *sys_;
    const stage_timer timer(costs_.probes, s);
    pr.unloading.push_back(hold(s, strain));  // the loaded state (already at equilibrium: one window)
    double e = strain;
    pr.residual_strain = std::numeric_limits<double>::quiet_NaN();
    const double floor_strain = baseline - 2 * strain;  // far enough: an elastic branch crosses zero near baseline
    while (e > floor_strain) {
      // Steps of unload_increment, or of a sixth of the amplitude when that is larger (about six holds a probe).
      const double de = std::min(std::max(sc_.unload_increment, strain / 6), e - floor_strain);
      move_gap(s, -de * h_ref);
      e -= de;
      pr.unloading.push_back(hold(s, e));
      const auto& a = pr.unloading[pr.unloading.size() - 2];
      const auto& b = pr.unloading.back();
      if (b.sigma() <= 0) {
        const double t = a.sigma() / (a.sigma() - b.sigma());
        pr.residual_strain = a.strain + t * (b.strain - a.strain);
        break;
      }
    }
    pr.recovered = std::isfinite(pr.residual_strain) &&
                   (first || std::abs(pr.residual_strain - baseline) <= sc_.recovery_tolerance);
    return pr;
  }
};

}  // namespace gelmech::protocol
