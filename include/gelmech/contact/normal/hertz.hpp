// Normal piece: Hertzian repulsion F_n^e = k_n sqrt(R_eff delta) delta (LAMMPS `pair granular hertz k_n damp`;
// `hertz/material E damp nu` is k_n = 4/3 E*, E* = 1 / ((1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j)). The contact of two
// elastic spheres: its stiffness grows as sqrt(delta), so a time step has to be chosen for the largest overlap a
// scene reaches (dem::settings::time_step_overlap). The worked example of a normal piece (docs/extending.md).
#pragma once

#include <cmath>
#include <cstddef>

#include "gelmech/contact/types.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::contact::normal {

template <class Real>
struct hertz {
  using real = Real;
  static constexpr std::size_t history_size = 0;
  static constexpr bool present = true;
  static constexpr bool lanes_supported = false;  // scalar: the kernel runs a Hertz law one contact per call
  struct params {
    Real k_n;  ///< Hertz stiffness [force/length^(3/2)]: F = k_n sqrt(R_eff delta) delta
  };
  struct coeffs {
    Real k_n;
  };
  static coeffs mix(const params& p) {
    require_positive("gelmech::contact::normal::hertz", "k_n", p.k_n);
    return {p.k_n};
  }
  /// k_n = 4/3 E* for spheres of Young's moduli E_i, E_j and Poisson ratios nu_i, nu_j (LAMMPS hertz/material).
  static Real k_n_of_material(Real E_i, Real nu_i, Real E_j, Real nu_j) {
    constexpr const char* where = "gelmech::contact::normal::hertz::k_n_of_material";
    require_positive(where, "E_i", E_i);
    require_positive(where, "E_j", E_j);
    if (!(nu_i > Real(-1) && nu_i < Real(0.5))) throw_invalid_argument(where, "nu_i", nu_i, "must lie in (-1, 0.5)");
    if (!(nu_j > Real(-1) && nu_j < Real(0.5))) throw_invalid_argument(where, "nu_j", nu_j, "must lie in (-1, 0.5)");
    return Real(4) / Real(3) / ((1 - nu_i * nu_i) / E_i + (1 - nu_j * nu_j) / E_j);
  }
  /// Sets the elastic normal force (LAMMPS' order: F = (k_n delta) a, a = sqrt(delta R_eff)).
  static void apply(const coeffs& c, const pair_state<Real>& s, force_torque<Real>& out) noexcept {
    const Real a = std::sqrt(s.delta * s.r_eff);
    out.fn_elastic = (c.k_n * s.delta) * a;
  }
  /// Tangent stiffness dF_n^e/d delta = 3/2 k_n sqrt(R_eff delta) [force/length]: 0 at first touch.
  static Real stiffness(const coeffs& c, Real delta, Real r_eff) noexcept {
    return Real(1.5) * c.k_n * std::sqrt(r_eff * delta);
  }
  /// Elastic energy 2/5 k_n sqrt(R_eff) delta^(5/2).
  static Real energy(const coeffs& c, Real delta, Real r_eff) noexcept {
    return Real(0.4) * c.k_n * std::sqrt(r_eff * delta) * delta * delta;
  }
};

}  // namespace gelmech::contact::normal
