// Cohesion piece: the constant attraction F0 exactly as LAMMPS' `pair_style table linear N` delivers it when the
// seed's model is run with `hybrid/overlay granular table` (docs/engines.md section 6): the table stores
// f_i = -F0/sqrt(rsq_i) on a grid uniform in r^2 and interpolates linearly, so the force is -F0 (1 + eps(r)) with
// |eps| up to 2.5e-8 for N = 2001, r in [0.5, 1]. Only for matching LAMMPS beyond 1e-8; the seed's model is
// cohesion::constant. Valid while r^2 >= rlo^2 (deeper overlaps are outside the table, as in LAMMPS).
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

#include "gelmech/contact/types.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::contact::cohesion {

template <class Real>
struct lammps_table {
  static constexpr std::size_t history_size = 0;
  static constexpr bool present = true;
  struct params {
    Real F0;              ///< attraction [force]
    Real r_lo = Real(0.5);   ///< inner end of the table (keyword RSQ r_lo r_hi) [D]
    Real cutoff = Real(1);   ///< pair cutoff = r_hi = the contact distance R_i + R_j [D]
    int tablength = 2001;    ///< `pair_style table linear <tablength>` = N of the table
  };
  struct coeffs {
    Real F0, innersq, delta, invdelta, cutoff;
  };
  static constexpr bool lanes_supported = false;  // scalar only: an engine-comparison piece, not a production law
  static coeffs mix(const params& p) {
    constexpr const char* where = "gelmech::contact::cohesion::lammps_table";
    require_nonnegative(where, "F0", p.F0);
    require_positive(where, "r_lo", p.r_lo);
    if (!(p.cutoff > p.r_lo)) throw_invalid_argument(where, "cutoff", p.cutoff, "must be > r_lo");
    if (p.tablength < 2) throw_invalid_argument(where, "tablength", p.tablength, "must be >= 2");
    coeffs c;
    c.F0 = p.F0;
    c.innersq = p.r_lo * p.r_lo;
    c.delta = (p.cutoff * p.cutoff - c.innersq) / Real(p.tablength - 1);
    c.invdelta = Real(1) / c.delta;
    c.cutoff = p.cutoff;
    return c;
  }
  /// LAMMPS' table attracts every pair closer than its cutoff, touching or not; this piece acts on pairs in
  /// contact. The two agree only when every pair touches at the cutoff, i.e. every sphere has radius cutoff/2
  /// (relative 1e-12): for other radii (r_min, r_max: the scene's extremes) it throws gelmech::invalid_argument
  /// instead of computing something LAMMPS does not (F0 = 0: no check). Called by dem::system at construction.
  static void check_radii(const coeffs& c, Real r_min, Real r_max) {
    if (c.F0 == 0) return;  // no attraction: nothing to disagree on
    const Real tol = Real(1e-12) * c.cutoff;
    if (std::abs(2 * r_min - c.cutoff) <= tol && std::abs(2 * r_max - c.cutoff) <= tol) return;
    throw_invalid_argument(
        "gelmech::contact::cohesion::lammps_table", "cutoff", c.cutoff,
        ("is LAMMPS' pair-table cutoff: the table attracts every pair closer than it, touching or not, and no pair "
         "beyond it, while this piece attracts the pairs in contact; they agree only if every sphere has radius "
         "cutoff/2, but the radii here range from " +
         gelmech::detail::format_value(r_min) + " to " + gelmech::detail::format_value(r_max) +
         ": use cohesion::constant (the seed's attraction while touching) for spheres of several sizes")
            .c_str());
  }
  /// The table value f_i = -F0 / sqrt(rsq_i), rsq_i = innersq + i delta (pair_table.cpp: compute_table).
  static Real node(const coeffs& c, int i) noexcept {
    const Real rsq_i = c.innersq + Real(i) * c.delta;
    return -c.F0 / std::sqrt(rsq_i);
  }
  static void apply(const coeffs& c, const pair_state<Real>& s, force_torque<Real>& out) noexcept {
    const int it = static_cast<int>((s.rsq - c.innersq) * c.invdelta);
    const Real rsq_it = c.innersq + Real(it) * c.delta;
    const Real frac = (s.rsq - rsq_it) * c.invdelta;
    const Real f_it = node(c, it);
    const Real fpair = f_it + frac * (node(c, it + 1) - f_it);  // force / r, applied along del = r n
    out.fn_cohesion = fpair * s.r;
  }
  static Real energy(const coeffs& c, Real delta) noexcept { return -c.F0 * delta; }
};

}  // namespace gelmech::contact::cohesion
