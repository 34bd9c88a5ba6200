// The accuracy presets of the consolidation experiment (fast, balanced, accurate) and what each one's error is,
// as measured by the accuracy study (scripts/accuracy, docs/accuracy.md): the numerical knobs a preset sets, the
// preset a scene's values amount to, and per reported quantity the measured difference from the `accurate`
// reference. A preset changes only numerics (time step, hold relaxation and its end criterion, probe spacing),
// never the physics (attraction, wall speed, Brownian strength, N).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "gelmech/core/error.hpp"
#include "gelmech/protocol/scene.hpp"

namespace gelmech::protocol {

/// A named set of numerical knobs; `custom` is any other combination (its error is not measured).
enum class accuracy { fast, balanced, accurate, custom };

inline const char* to_string(accuracy a) {
  switch (a) {
    case accuracy::fast: return "fast";
    case accuracy::balanced: return "balanced";
    case accuracy::accurate: return "accurate";
    case accuracy::custom: return "custom";
  }
  return "?";
}

/// Parses a preset name (`custom` is not a preset one can ask for: it is what changed knobs give).
inline accuracy accuracy_from(const std::string& name) {
  if (name == "fast") return accuracy::fast;
  if (name == "balanced") return accuracy::balanced;
  if (name == "accurate") return accuracy::accurate;
  throw_invalid_argument("gelmech::protocol::accuracy_from", "accuracy", name.c_str(),
                         "must be fast, balanced or accurate");
}

/// The knobs a preset sets: every scene key that changes how exactly the experiment is computed and not what it
/// computes. `balanced` is the scene's defaults (the default study is a balanced run). One list, as
/// GELMECH_SCENE_FIELDS: the struct, the names, apply_accuracy and knobs_differing all follow from it.
#define GELMECH_ACCURACY_KNOBS(X)                                                                               \
  X(double, dt_fraction) X(double, equilibrium_rtol) X(double, equilibrium_atol) X(int, equilibrium_window)    \
  X(int, max_hold_steps) X(const char*, hold_method) X(int, probe_every) X(double, relax_stress)              \
  X(int, max_relax_steps)

struct accuracy_knobs {
#define GELMECH_X(type, f) type f;
  GELMECH_ACCURACY_KNOBS(GELMECH_X)
#undef GELMECH_X
};

/// The knobs' names, as scene keys (for messages: which knob made a scene custom).
inline constexpr const char* accuracy_knob_names[] = {
#define GELMECH_X(type, f) #f,
    GELMECH_ACCURACY_KNOBS(GELMECH_X)
#undef GELMECH_X
};

inline accuracy_knobs knobs_of(accuracy a) {
  const scene d;
  switch (a) {
    // The study's converged reference: half the default time step, ten times tighter holds and free-wall
    // relaxation, holds five times longer at most (tightening each once more shifted no quantity beyond one run's
    // seed scatter: docs/accuracy.md, "Why accurate is converged").
    case accuracy::accurate: return {0.125, 1e-5, 1e-8, d.equilibrium_window, 100000, "damped", d.probe_every,
                                     1e-7, 100000};
    case accuracy::balanced:
      return {d.dt_fraction,  d.equilibrium_rtol, d.equilibrium_atol, d.equilibrium_window, d.max_hold_steps,
              "damped",       d.probe_every,      d.relax_stress,     d.max_relax_steps};
    // FIRE holds at the largest time step they tolerate (0.3: they diverge from 0.35 on) and a decompression probe
    // every 8 increments; the holds' equilibrium criterion stays balanced's (measured: a 100-step window, with or
    // without rtol 1e-3, ends FIRE holds early and shifts eps_y and P_Y by -8 to -11 %; docs/accuracy.md).
    case accuracy::fast:
      return {0.3,           d.equilibrium_rtol, d.equilibrium_atol, d.equilibrium_window, d.max_hold_steps,
              "fire",        8,                  d.relax_stress,     d.max_relax_steps};
    case accuracy::custom: break;
  }
  throw_invalid_argument("gelmech::protocol::knobs_of", "accuracy", to_string(a), "has no knobs (not a preset)");
}

/// Sets the preset's knobs in s; everything else is left as it is.
inline void apply_accuracy(scene& s, accuracy a) {
  const accuracy_knobs k = knobs_of(a);
#define GELMECH_X(type, f) s.f = k.f;
  GELMECH_ACCURACY_KNOBS(GELMECH_X)
#undef GELMECH_X
}

/// The knobs of s that differ from preset a's (empty: s is an `a` scene).
inline std::vector<std::string> knobs_differing(const scene& s, accuracy a) {
  const accuracy_knobs k = knobs_of(a);
  std::vector<std::string> out;
#define GELMECH_X(type, f) \
  if (!(s.f == k.f)) out.emplace_back(#f);
  GELMECH_ACCURACY_KNOBS(GELMECH_X)
#undef GELMECH_X
  return out;
}

/// The preset whose every knob s has, or `custom`. Derived from the values, so a changed knob can never carry a
/// preset's measured bound with it.
inline accuracy accuracy_of(const scene& s) {
  for (accuracy a : {accuracy::balanced, accuracy::fast, accuracy::accurate})
    if (knobs_differing(s, a).empty()) return a;
  return accuracy::custom;
}

/// One quantity's measured difference between a preset and `accurate`. Over the study's states (both Table I
/// attractions x the five target phis), each state's difference is the mean over seeds of the paired differences
/// (relative for the properties, absolute for the exponents). rms: their root mean square (what a user should expect
/// between a 3-seed mean of this preset and of accurate); systematic: the part of rms beyond the statistical noise of
/// the paired differences (0: the preset's runs differ from accurate's only as decorrelated chaotic runs do); bias:
/// their mean, a shift of one sign, with its standard error bias_se (|bias| > 2 bias_se: a real shift); max_abs:
/// the largest state's difference.
struct quantity_bound {
  const char* quantity;  ///< z, E, eps_y, eps_y_dec, P_Y, q, alpha (relative); b_PY, b_E (absolute exponents)
  bool relative;
  double rms;
  double systematic;
  double bias;
  double bias_se;
  double max_abs;
  /// A shift beyond two standard errors.
  bool shifted() const { return bias_se > 0 && std::abs(bias) > 2 * bias_se; }
};

inline constexpr std::size_t bounded_quantities = 9;

/// What the study measured for one preset (docs/accuracy.md; regenerated by scripts/accuracy/bounds.py).
struct accuracy_bounds {
  accuracy preset;
  const char* study;   ///< where and how it was measured
  const char* variant; ///< the study's variant that is this preset
  double steps_per_run;
  double cost_vs_accurate;  ///< steps per run / the reference's
  std::array<quantity_bound, bounded_quantities> quantities;
};

}  // namespace gelmech::protocol

#include "gelmech/protocol/detail/accuracy_table.hpp"

namespace gelmech::protocol {

/// The measured bounds of preset a; nullptr for `custom` (nothing was measured for it).
inline const accuracy_bounds* bounds_of(accuracy a) {
  for (const auto& b : detail::measured_bounds)
    if (b.preset == a) return &b;
  return nullptr;
}

/// One line for a console or a CSV comment: "accuracy balanced (measured ...): z 1.4 %, E 23 %, ..., b_E 0.42".
inline std::string describe_accuracy(const scene& s) {
  const accuracy a = accuracy_of(s);
  std::string out = std::string("accuracy ") + to_string(a);
  const accuracy_bounds* b = bounds_of(a);
  if (a == accuracy::custom) {
    // Name the nearest preset and the knobs that differ from it.
    accuracy nearest = accuracy::balanced;
    std::size_t fewest = 99;
    for (accuracy p : {accuracy::balanced, accuracy::fast, accuracy::accurate}) {
      const auto d = knobs_differing(s, p);
      if (d.size() < fewest) {
        fewest = d.size();
        nearest = p;
      }
    }
    out += " (no measured bound: differs from ";
    out += to_string(nearest);
    out += " in";
    for (const auto& k : knobs_differing(s, nearest)) out += " " + k;
    return out + ")";
  }
  if (b == nullptr) return out + " (no measured bound)";
  out += ": rms difference from accurate ";
  std::string shifts;
  for (std::size_t i = 0; i < b->quantities.size(); ++i) {
    const auto& q = b->quantities[i];
    char buf[96];
    if (q.relative)
      std::snprintf(buf, sizeof buf, "%s%s %.2g %%", i ? ", " : "", q.quantity, 100 * q.rms);
    else
      std::snprintf(buf, sizeof buf, "%s%s %.2g", i ? ", " : "", q.quantity, q.rms);
    out += buf;
    if (q.shifted()) {
      if (q.relative)
        std::snprintf(buf, sizeof buf, "%s%s %+.2g %%", shifts.empty() ? "" : ", ", q.quantity, 100 * q.bias);
      else
        std::snprintf(buf, sizeof buf, "%s%s %+.2g", shifts.empty() ? "" : ", ", q.quantity, q.bias);
      shifts += buf;
    }
  }
  if (!shifts.empty()) out += "; shifted beyond 2 standard errors: " + shifts;
  out += " (";
  out += b->study;
  return out + ")";
}

}  // namespace gelmech::protocol
