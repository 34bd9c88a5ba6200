// The consolidation experiment's scene: every parameter of the seed's simulation (SIMULATION PROCEDURE, Table I)
// and of its protocol in one description that a user writes as JSON and overrides key by key. Reduced units:
// D = m = k_n = 1. Derived quantities (box, wall speed V0, kT, time step) are computed here from the stated
// rules, so a scene file states physics, not bookkeeping.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "gelmech/core/error.hpp"
#include "gelmech/core/nearest_name.hpp"

namespace gelmech::protocol {

/// From this many particles on (free and wall), spatial_order "auto" sorts a fresh run's free particles by cells: the
/// size from which the kernel runs its loops on threads (dem::settings::parallel_threshold) and from which, on the
/// 2-core machine of docs/accuracy.md, the random order cost twice the sorted one per particle-step.
inline constexpr std::size_t spatial_order_min_particles = 4096;

/// Which epsd2 rolling lever the scene uses.
enum class rolling_model {
  none,   ///< no rolling resistance (the code is not compiled into the run)
  seed,   ///< k_r = k_t D^2/4, cap mu_r (D/2) k_n delta (Eq. 2-4)
  reff,   ///< LIGGGHTS' epsd2 as is: k_r = k_t R_eff^2, cap mu_r R_eff k_n delta
};

struct scene {
  // ---- particles and box (SIMULATION PROCEDURE) ----
  std::int64_t n = 1000;         ///< free particles (the seed: 20000)
  double phi0 = 0.06;            ///< initial volume fraction, N (pi/6) D^3 / (L^2 H) with H the wall gap
  double aspect = 200.0 / 30.0;  ///< H0 / L (the seed: 200 D / 30 D); L follows from n, phi0 and aspect
  double side = 0;               ///< L [D]; 0 = from n, phi0, aspect. If set, H0 follows from n and phi0.
  // ---- contact law (Table I; reduced units D = m = k_n = 1) ----
  double F0 = 0.005;             ///< constant attraction F0 / (k_n D)
  double kt = 1;                 ///< k_t / k_n
  double mu = 0.5;               ///< sliding friction
  double mu_r = 0.5;             ///< rolling friction
  rolling_model rolling = rolling_model::seed;
  double restitution = 0.2;      ///< normal restitution of a binary collision (sets gamma_n; the seed: unstated)
  // ---- Brownian motion and wall speed (Table I: V/V0 = 0.6, V = sqrt(kT/m)) ----
  bool brownian = true;          ///< Langevin noise during flocculation and compression
  double V_over_V0 = 0.6;        ///< Brownian velocity over the wall speed
  double langevin_damp = 100;    ///< Langevin damping time tau [t] (solvent drag m v / tau)
  double gilabert_margin = 10;   ///< sqrt(m D/F0) eps_dot_max = 0.05 / margin sets V0 (Gilabert: < 0.05)
  double V0 = 0;                 ///< wall speed [D/t]; 0 = from gilabert_margin at the largest target phi
  // ---- time integration ----
  double dt_fraction = 0.25;     ///< dt / critical step of the law (the kernel refuses > 0.5)
  double skin = 0.3;             ///< neighbour skin [D]
  /// Memory order of the free particles of a fresh run: "cells" (sorted once by cells of one diameter, z then y
  /// then x: neighbours in space are neighbours in memory), "placement" (the random placement's order), or "auto"
  /// (cells from spatial_order_min_particles particles on, where the state outgrows the caches; placement below,
  /// so smaller scenes keep the trajectories of gelmech before the key). Ids, noise and physics are the same in
  /// both orders; the sums over contacts run in another order, so trajectories differ at round-off level.
  std::string spatial_order = "auto";
  // ---- flocculation: a stage at fixed walls before the first compression (SIMULATION PROCEDURE: "Brownian motion
  // causes the particles to flocculate"; the seed states no duration) ----
  double flocculate_time = 0;     ///< the stage's longest duration [t]; 0 = no stage (the walls close from the start)
  std::string flocculate_until = "time";  ///< ends it early: "time" (never), "spanning" (the largest cluster of
                                          ///< free particles wraps around x and y), "coordination" (their mean z
                                          ///< reaches flocculate_z)
  double flocculate_z = 0;        ///< the mean coordination that ends it (flocculate_until = coordination)
  double flocculate_every = 50;   ///< a sample (z, clusters), the end check and a safe point every this long [t]
  // ---- protocol (SIMULATION PROCEDURE, stepwise compression/decompression) ----
  std::vector<double> phi_targets{0.12, 0.19, 0.24, 0.29, 0.34};  ///< volume fractions at which the network is tested
  double strain_increment = 1e-3;  ///< loading increment of the wall gap (the seed: O(1e-3))
  double max_test_strain = 0.1;    ///< stop loading at this strain ...
  double beyond_yield = 1.5;       ///< ... or at this multiple of the offset yield strain, whichever comes first
  double offset = 1e-3;            ///< the offset of the offset method (0.1 %)
  int probe_every = 4;             ///< a decompression probe after every this many increments
  double unload_increment = 2e-3;  ///< unloading increment of a probe (at least a sixth of its amplitude)
  double recovery_tolerance = 5e-4;  ///< a probe recovers its strain if the residual strain is below this
  double increment_speed = 0;      ///< wall speed during increments [D/t]; 0 = V0
  double test_damp = 10;           ///< Langevin damping time during the tests (noise off: a quiescent solvent)
  bool brownian_in_tests = false;  ///< keep the noise on during the tests (static equilibrium then is statistical)
  double equilibrium_rtol = 1e-4;  ///< |sigma_top - sigma_bottom| <= rtol |sigma| + atol (the seed: 0.01 %) ...
  double equilibrium_atol = 1e-7;  ///< ... [k_n / D], and the same bound on the change over one window
  int equilibrium_window = 200;    ///< steps between equilibrium checks
  int max_hold_steps = 20000;      ///< a hold ends here even if not converged (recorded as such)
  std::string hold_method = "damped";  ///< how a hold relaxes: "damped" (solvent drag test_damp) or "fire" (FIRE)
  double relax_stress = 1e-6;      ///< free-wall relaxation ends when |sigma| of both walls is below this [k_n / D]
  int max_relax_steps = 40000;     ///< ... or after this many steps
  double max_run_steps = 1e10;     ///< refuse a scene whose run would take more steps (a mistyped V0, dt_fraction)
  double gel_stress = 1e-6;        ///< a stress rise below this over two increments: no finite modulus (not gelled)
  double wall_damp = 5;            ///< free walls: drag time of the wall layers [t] (near critical: no overshoot)
  // ---- run ----
  std::uint64_t seed = 1;        ///< placement and noise
  int threads = 1;               ///< OpenMP threads per run
  int snapshot = 1;              ///< write LAMMPS dump + VTK snapshots at each target phi (0: no)
  std::uint64_t snapshot_every = 0;  ///< a trajectory frame every this many steps of the run (0: none; trajectory.hpp)
  std::string snapshot_formats = "gsd,vtk,contacts";  ///< the frames' files: any of gsd, vtk, contacts, comma-separated
  std::uint64_t log_every = 0;   ///< a time-series row (wall stresses, phi, energies) every this many steps (0: none)
  double checkpoint_every = 600;  ///< also checkpoint inside a target, at its first safe point this many seconds of
                                  ///< wall time after the last checkpoint (0: only between targets); exact, so the
                                  ///< results do not depend on it
  std::string name = "default";  ///< label of the run

  // ---- derived quantities ----
  static constexpr double pi = 3.14159265358979323846;
  double particle_volume() const { return double(n) * pi / 6; }
  double box_side() const {
    return side > 0 ? side : std::cbrt(particle_volume() / (phi0 * aspect));
  }
  double initial_gap() const { return particle_volume() / (phi0 * box_side() * box_side()); }
  double gap_at(double phi) const { return particle_volume() / (phi * box_side() * box_side()); }
  double max_phi() const { return *std::max_element(phi_targets.begin(), phi_targets.end()); }
  /// V0: both walls move at V0, eps_dot = 2 V0 / H, largest at the smallest gap (the largest target phi);
  /// sqrt(m D / F0) eps_dot_max = 0.05 / gilabert_margin.
  double wall_speed() const {
    if (V0 > 0) return V0;
    return 0.05 / gilabert_margin / std::sqrt(1.0 / F0) * gap_at(max_phi()) / 2;
  }
  /// The Gilabert number sqrt(m D / F0) eps_dot_max of the compression (must be < 0.05).
  double gilabert_number() const { return std::sqrt(1.0 / F0) * 2 * wall_speed() / gap_at(max_phi()); }
  /// kT from V/V0: V = sqrt(kT / m).
  double kT() const {
    const double v = V_over_V0 * wall_speed();
    return v * v;
  }

  /// snapshot_formats as a list; throws gelmech::invalid_argument for an unknown, repeated or missing name.
  std::vector<std::string> snapshot_format_list() const {
    std::vector<std::string> out;
    std::string item;
    auto take = [&] {
      if (item != "gsd" && item != "vtk" && item != "contacts")
        throw_invalid_argument("gelmech::protocol::scene", "snapshot_formats", snapshot_formats.c_str(),
                               ("names '" + item + "': each must be gsd, vtk or contacts").c_str());
      if (std::find(out.begin(), out.end(), item) != out.end())
        throw_invalid_argument("gelmech::protocol::scene", "snapshot_formats", snapshot_formats.c_str(),
                               ("names '" + item + "' twice").c_str());
      out.push_back(item);
      item.clear();
    };
    for (char c : snapshot_formats) {
      if (c == ',') take();
      else if (c != ' ') item += c;
    }
    take();
    return out;
  }

  /// Throws gelmech::invalid_argument naming the first bad parameter and its value.
  void validate() const {
    constexpr const char* where = "gelmech::protocol::scene";
    if (n < 2) throw_invalid_argument(where, "n", n, "must be >= 2");
    require_open_interval(where, "phi0", phi0, 0.0, 0.5);
    require_positive(where, "aspect", aspect);
    require_nonnegative(where, "side", side);
    require_positive(where, "F0", F0);
    require_positive(where, "kt", kt);
    require_nonnegative(where, "mu", mu);
    require_nonnegative(where, "mu_r", mu_r);
    if (!(restitution > 0 && restitution <= 1))
      throw_invalid_argument(where, "restitution", restitution, "must lie in (0, 1]");
    require_nonnegative(where, "V_over_V0", V_over_V0);
    require_positive(where, "langevin_damp", langevin_damp);
    require_positive(where, "gilabert_margin", gilabert_margin);
    require_nonnegative(where, "V0", V0);
    require_open_interval(where, "dt_fraction", dt_fraction, 0.0, 0.5 + 1e-12);
    require_positive(where, "skin", skin);
    if (phi_targets.empty()) throw_invalid_argument(where, "phi_targets", "[]", "must name at least one phi");
    double last = phi0;
    for (double p : phi_targets) {
      require_open_interval(where, "phi_targets", p, 0.0, 0.64);
      if (!(p > last)) throw_invalid_argument(where, "phi_targets", p, "must increase and exceed phi0");
      last = p;
    }
    require_nonnegative(where, "flocculate_time", flocculate_time);
    if (flocculate_until != "time" && flocculate_until != "spanning" && flocculate_until != "coordination")
      throw_invalid_argument(where, "flocculate_until", flocculate_until.c_str(),
                             "must be time, spanning or coordination");
    if (flocculate_until != "time" && flocculate_time == 0)
      throw_invalid_argument(where, "flocculate_until", flocculate_until.c_str(),
                             "needs flocculate_time > 0 (the stage's longest duration; 0 runs no stage)");
    require_nonnegative(where, "flocculate_z", flocculate_z);
    if (flocculate_until == "coordination" && !(flocculate_z > 0))
      throw_invalid_argument(where, "flocculate_z", flocculate_z, "must be > 0 with flocculate_until = coordination");
    require_positive(where, "flocculate_every", flocculate_every);
    require_open_interval(where, "strain_increment", strain_increment, 0.0, 0.1);
    require_open_interval(where, "max_test_strain", max_test_strain, strain_increment, 0.5);
    require_positive(where, "beyond_yield", beyond_yield);
    require_open_interval(where, "offset", offset, 0.0, 0.1);
    if (probe_every < 0) throw_invalid_argument(where, "probe_every", probe_every, "must be >= 0");
    require_open_interval(where, "unload_increment", unload_increment, 0.0, 0.1);
    require_positive(where, "recovery_tolerance", recovery_tolerance);
    require_nonnegative(where, "increment_speed", increment_speed);
    require_positive(where, "test_damp", test_damp);
    require_positive(where, "equilibrium_rtol", equilibrium_rtol);
    require_nonnegative(where, "equilibrium_atol", equilibrium_atol);
    if (equilibrium_window < 1)
      throw_invalid_argument(where, "equilibrium_window", equilibrium_window, "must be >= 1");
    if (max_hold_steps < equilibrium_window)
      throw_invalid_argument(where, "max_hold_steps", max_hold_steps, "must be >= equilibrium_window");
    require_positive(where, "relax_stress", relax_stress);
    if (max_relax_steps < 0) throw_invalid_argument(where, "max_relax_steps", max_relax_steps, "must be >= 0");
    require_positive(where, "max_run_steps", max_run_steps);
    if (spatial_order != "auto" && spatial_order != "cells" && spatial_order != "placement")
      throw_invalid_argument(where, "spatial_order", spatial_order.c_str(), "must be auto, cells or placement");
    if (hold_method != "damped" && hold_method != "fire")
      throw_invalid_argument(where, "hold_method", hold_method.c_str(), "must be damped or fire");
    // Measured: FIRE holds relax to the damped holds' states up to dt_fraction = 0.3 and diverge from 0.35 on
    // (no drag; docs/accuracy.md).
    if (hold_method == "fire" && !(dt_fraction <= 0.3))
      throw_invalid_argument(where, "dt_fraction", dt_fraction,
                             "must be <= 0.3 with hold_method = fire (FIRE holds diverge from 0.35 on)");
    if (hold_method == "fire" && brownian_in_tests)
      throw_invalid_argument(where, "hold_method", hold_method.c_str(),
                             "needs brownian_in_tests = false (FIRE minimises; noise has no minimum)");
    require_positive(where, "wall_damp", wall_damp);
    require_nonnegative(where, "gel_stress", gel_stress);
    if (threads < 0 || threads > 1024) throw_invalid_argument(where, "threads", threads, "must lie in [0, 1024]");
    require_nonnegative(where, "checkpoint_every", checkpoint_every);
    (void)snapshot_format_list();  // validates snapshot_formats
    const double L = box_side();
    if (L < 3) throw_invalid_argument(where, "box side L", L, "must be >= 3 D (raise n or lower aspect)");
    const double g = gilabert_number();
    if (!(g < 0.05))
      throw_invalid_argument(where, "V0", wall_speed(),
                             ("gives sqrt(mD/F0) eps_dot = " + detail::format_value(g) + ", must be < 0.05").c_str());
  }
};

/// The `paper` preset: the seed's full scale (N = 20000 in 30 D x 30 D x 200 D at phi = 0.06; Fig. 2's phi).
inline scene paper_preset() {
  scene s;
  s.name = "paper";
  s.n = 20000;
  s.side = 30;
  s.phi_targets = {0.145, 0.19, 0.23, 0.29, 0.34};
  s.threads = 2;
  return s;
}

// ---- JSON ------------------------------------------------------------------------------------------------------

inline const char* to_string(rolling_model r) {
  switch (r) {
    case rolling_model::none: return "none";
    case rolling_model::seed: return "seed";
    case rolling_model::reff: return "reff";
  }
  return "?";
}

inline rolling_model rolling_model_from(const std::string& s) {
  if (s == "none") return rolling_model::none;
  if (s == "seed") return rolling_model::seed;
  if (s == "reff") return rolling_model::reff;
  throw_invalid_argument("gelmech::protocol::scene", "rolling", s.c_str(), "must be none, seed or reff");
}

#define GELMECH_SCENE_FIELDS(X)                                                                                 \
  X(n) X(phi0) X(aspect) X(side) X(F0) X(kt) X(mu) X(mu_r) X(restitution) X(brownian) X(V_over_V0)              \
  X(langevin_damp) X(gilabert_margin) X(V0) X(dt_fraction) X(skin) X(spatial_order) X(flocculate_time)         \
  X(flocculate_until) X(flocculate_z) X(flocculate_every) X(phi_targets)                                        \
  X(strain_increment) X(max_test_strain) X(beyond_yield) X(offset) X(probe_every) X(unload_increment)         \
  X(recovery_tolerance) X(increment_speed) X(test_damp) X(brownian_in_tests) X(equilibrium_rtol) X(equilibrium_atol)                \
  X(equilibrium_window) X(max_hold_steps) X(hold_method) X(relax_stress) X(max_relax_steps) X(max_run_steps) X(gel_stress) X(wall_damp) X(seed)    \
  X(threads) X(snapshot) X(snapshot_every) X(snapshot_formats) X(log_every) X(checkpoint_every) X(name)

inline nlohmann::json to_json(const scene& s) {
  nlohmann::json j;
#define GELMECH_X(f) j[#f] = s.f;
  GELMECH_SCENE_FIELDS(GELMECH_X)
#undef GELMECH_X
  j["rolling"] = to_string(s.rolling);
  return j;
}

namespace detail {
[[noreturn]] inline void wrong_type(const char* key, const nlohmann::json& j, const char* expected) {
  throw_invalid_argument("gelmech::protocol::scene", key, j.dump().c_str(),
                         (std::string("has the wrong type (expected ") + expected + ")").c_str());
}
inline void read_field(const nlohmann::json& j, const char* key, double& out) {
  if (!j.is_number()) wrong_type(key, j, "a number");  // is_number() is false for true/false
  out = j.get<double>();
}
inline void read_field(const nlohmann::json& j, const char* key, bool& out) {
  if (!j.is_boolean()) wrong_type(key, j, "true or false");
  out = j.get<bool>();
}
inline void read_field(const nlohmann::json& j, const char* key, std::string& out) {
  if (!j.is_string()) wrong_type(key, j, "a string");
  out = j.get<std::string>();
}
inline void read_field(const nlohmann::json& j, const char* key, std::vector<double>& out) {
  if (!j.is_array()) wrong_type(key, j, "an array of numbers");
  std::vector<double> v;
  for (const auto& e : j) {
    if (!e.is_number()) wrong_type(key, j, "an array of numbers");
    v.push_back(e.get<double>());
  }
  out = std::move(v);
}
/// Integers must be integers (100.7 is an error, not 100; 2e4 is 20000) in the range of the field's type (a
/// negative seed or a probe_every beyond int is an error, not a wrapped value).
template <class Int>
std::enable_if_t<std::is_integral_v<Int> && !std::is_same_v<Int, bool>> read_field(const nlohmann::json& j,
                                                                                    const char* key, Int& out) {
  const auto lo = std::numeric_limits<Int>::min();
  const auto hi = std::numeric_limits<Int>::max();
  const std::string range = "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (j.is_number_unsigned()) {
    const auto v = j.get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(hi)) throw_invalid_argument("gelmech::protocol::scene", key, v, range.c_str());
    out = static_cast<Int>(v);
  } else if (j.is_number_integer()) {
    const auto v = j.get<std::int64_t>();
    if (v < 0 && !std::is_signed_v<Int>) throw_invalid_argument("gelmech::protocol::scene", key, v, range.c_str());
    if (std::is_signed_v<Int> && (v < static_cast<std::int64_t>(lo) || v > static_cast<std::int64_t>(hi)))
      throw_invalid_argument("gelmech::protocol::scene", key, v, range.c_str());
    out = static_cast<Int>(v);
  } else if (j.is_number_float()) {
    const double v = j.get<double>();
    // An integral float within range (2e4); the bounds as doubles are exact powers of two (hi + 1).
    const double hi_plus_one = 2.0 * static_cast<double>(static_cast<Int>(hi / 2 + 1));
    if (!(std::floor(v) == v && v >= static_cast<double>(lo) && v < hi_plus_one))
      throw_invalid_argument("gelmech::protocol::scene", key, v, range.c_str());
    out = static_cast<Int>(v);
  } else {
    wrong_type(key, j, "an integer");
  }
}
}  // namespace detail

/// The scene's keys, in the order of GELMECH_SCENE_FIELDS (and `rolling`).
inline const std::vector<std::string>& scene_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
#define GELMECH_X(f) k.emplace_back(#f);
    GELMECH_SCENE_FIELDS(GELMECH_X)
#undef GELMECH_X
    k.emplace_back("rolling");
    return k;
  }();
  return keys;
}

/// The scene key nearest to a misspelt one (gelmech::nearest_name: the only key it begins, "dt" -> dt_fraction,
/// else the key within the fewest edits if near enough), else "".
inline std::string nearest_scene_key(const std::string& key) { return nearest_name(key, scene_keys()); }

/// Sets the fields named in j; unknown keys are errors (a typo must not silently keep a default). Numbers are not
/// coerced: an integer field takes only an integral value in its range, a flag only true or false. The keys set
/// are added to *keys_set when given (so that a caller knows which values were stated explicitly).
inline void apply_json(scene& s, const nlohmann::json& j, std::set<std::string>* keys_set = nullptr) {
  if (!j.is_object()) throw_invalid_argument("gelmech::protocol::scene", "json", j.dump().c_str(), "must be an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& k = it.key();
    bool known = false;
#define GELMECH_X(f) \
  if (k == #f) { detail::read_field(it.value(), #f, s.f); known = true; }
    GELMECH_SCENE_FIELDS(GELMECH_X)
#undef GELMECH_X
    if (k == "rolling") {
      std::string r;
      detail::read_field(it.value(), "rolling", r);
      s.rolling = rolling_model_from(r);
      known = true;
    }
    if (!known) {
      const std::string near = nearest_scene_key(k);
      throw_invalid_argument("gelmech::protocol::scene", "key", k.c_str(),
                             near.empty() ? "is not a scene parameter (--print-scene lists them)"
                                          : ("is not a scene parameter; did you mean " + near + "?").c_str());
    }
    if (keys_set) keys_set->insert(k);
  }
}

/// Applies one command-line override `key=value`; the value is JSON (a number, true/false, [..]) or, failing
/// that, a string.
inline void apply_override(scene& s, const std::string& kv, std::set<std::string>* keys_set = nullptr) {
  const auto eq = kv.find('=');
  if (eq == std::string::npos || eq == 0)
    throw_invalid_argument("gelmech::protocol::scene", "override", kv.c_str(), "must be key=value");
  const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
  nlohmann::json v = nlohmann::json::parse(value, nullptr, false);
  if (v.is_discarded()) v = value;
  apply_json(s, nlohmann::json{{key, v}}, keys_set);
}

inline scene read_scene_file(const std::string& path, scene base = scene{}, std::set<std::string>* keys_set = nullptr) {
  std::ifstream in(path);
  if (!in) throw_invalid_argument("gelmech::protocol::read_scene_file", "path", path.c_str(), "cannot be opened");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false, /*ignore_comments=*/true);
  if (j.is_discarded())
    throw_invalid_argument("gelmech::protocol::read_scene_file", "path", path.c_str(), "is not valid JSON");
  apply_json(base, j, keys_set);
  return base;
}

}  // namespace gelmech::protocol
