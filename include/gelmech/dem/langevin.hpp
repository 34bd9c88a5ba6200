// Brownian motion: a Langevin thermostat on translation and (optionally) rotation of the free particles,
//   F += -(m/tau) v + sqrt(2 m kT / (tau dt)) xi,      T += -(I/tau) omega + sqrt(2 I kT / (tau dt)) xi',
// with unit-variance noise xi from Philox2x64-10 keyed by (seed, step, particle id): the same trajectory at any thread
// count. The default noise is uniform, sqrt(12)(u - 1/2), as LAMMPS' fix langevin (cheaper than Gaussian and
// equivalent for the thermostat: only the variance per step matters); Gaussian (Box-Muller) is an option.
// The seed sets kT by V/V0 = 0.6 with V = sqrt(kT/m), i.e. kT = (0.6 V0)^2 m.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <boost/math/constants/constants.hpp>

#include "gelmech/core/error.hpp"
#include "gelmech/dem/detail/philox_noise.hpp"
#include "gelmech/dem/force_terms.hpp"
#include "gelmech/dem/particles.hpp"

namespace gelmech::dem {


/// No thermostat: an empty type; the system compiles no thermostat code (a force term with present = false).
struct no_thermostat {
  static constexpr bool present = false;
};

enum class noise_kind { uniform, gaussian };

/// Viscous drag on the free particles, F -= (m/tau) v and T -= (I/tau) omega: the Langevin thermostat without its
/// noise (a quiescent solvent). Used where a run needs dissipation but no Brownian motion, e.g. to reach static
/// equilibrium in a mechanical test; compiles no random-number code. A force term (dem/force_terms.hpp).
template <class Real>
struct drag {
  static constexpr bool present = true;
  static constexpr bool is_thermostat = true;
  static constexpr bool uses_sphere_factors = true;  // reads term_view's inertia and square roots
  struct params {
    Real damp;               ///< damping time tau [t]
    bool rotational = true;  ///< damp the angular velocities too
  };
  explicit drag(const params& p) : p_(p) { require_positive("gelmech::dem::drag", "damp", p.damp); }
  const params& parameters() const noexcept { return p_; }
  void set_damp(Real damp) {
    require_positive("gelmech::dem::drag::set_damp", "damp", damp);
    p_.damp = damp;
  }
  void begin_step(Real, std::uint64_t) noexcept { inv_damp_ = 1 / p_.damp; }
  void apply(std::uint64_t, Real m, Real inertia, Real, Real, const Real* v, const Real* w, Real* f,
             Real* t) const noexcept {
    for (int k = 0; k < 3; ++k) f[k] -= m * inv_damp_ * v[k];
    if (p_.rotational)
      for (int k = 0; k < 3; ++k) t[k] -= inertia * inv_damp_ * w[k];
  }

  // the force-term interface: the drag acts in steps only (not in the setup evaluation)
  template <bool Update>
  void add(const term_view<Real>& q, std::size_t i, Real* f, Real* t) const noexcept {
    if constexpr (Update)
      apply(static_cast<std::uint64_t>(q.id[i]), q.mass[i], q.inertia[i], q.sqrt_mass[i], q.sqrt_inertia[i],
            q.v + 3 * i, q.omega + 3 * i, f, t);
  }

 private:
  params p_;
  Real inv_damp_ = 0;
};



/// The Langevin thermostat; a force term (dem/force_terms.hpp) that acts in steps only (no noise is drawn in the
/// setup evaluation, as in the engines).
template <class Real>
struct langevin {
  static constexpr bool present = true;
  static constexpr bool is_thermostat = true;
  static constexpr bool uses_sphere_factors = true;  // reads term_view's inertia and square roots
  struct params {
    Real kT;                      ///< temperature [k_n D^2]
    Real damp;                    ///< damping time tau [t] (LAMMPS' Tdamp)
    bool rotational = true;       ///< thermostat the angular velocities too (LAMMPS' `omega yes`)
    std::uint64_t seed = 4711;    ///< noise seed
    noise_kind noise = noise_kind::uniform;
  };

  explicit langevin(const params& p) : p_(p) {
    constexpr const char* where = "gelmech::dem::langevin";
    require_nonnegative(where, "kT", p.kT);
    require_positive(where, "damp", p.damp);
  }

  const params& parameters() const noexcept { return p_; }

  /// Changes the temperature between runs (kT = 0 leaves the drag -m v/tau: a quiescent solvent).
  void set_kT(Real kT) {
    require_nonnegative("gelmech::dem::langevin::set_kT", "kT", kT);
    p_.kT = kT;
  }
  /// Changes the damping time tau between runs.
  void set_damp(Real damp) {
    require_positive("gelmech::dem::langevin::set_damp", "damp", damp);
    p_.damp = damp;
  }

  /// Prepares per-step constants; call once per time step before apply().
  void begin_step(Real dt, std::uint64_t step) noexcept {
    step_ = step;
    const Real var = (p_.noise == noise_kind::uniform) ? Real(12) : Real(1);  // variance of the raw numbers
    amp_ = std::sqrt(2 * var * p_.kT / (p_.damp * dt));  // times sqrt(m) (or sqrt(I)) per particle
    inv_damp_ = 1 / p_.damp;
  }

  /// Adds the thermostat force and torque to one free particle: id keys the noise; m, I and their square roots
  /// are the particle's mass and moment of inertia; v, w, f, t point at its 3-vectors.
  void apply(std::uint64_t id, Real m, Real inertia, Real sqrt_m, Real sqrt_inertia, const Real* v, const Real* w,
             Real* f, Real* t) const noexcept {
    const Real drag = m * inv_damp_;
    if (!(amp_ > Real(0))) {  // kT = 0: the drag of a quiescent solvent, no noise drawn
      for (int k = 0; k < 3; ++k) f[k] -= drag * v[k];
      if (p_.rotational)
        for (int k = 0; k < 3; ++k) t[k] -= inertia * inv_damp_ * w[k];
      return;
    }
    std::array<Real, 6> xi;
    if (p_.noise == noise_kind::uniform) {
      xi = detail::centred_uniform6<Real>(p_.seed, step_, id);
    } else {
      const auto u = detail::uniform6<Real>(p_.seed, step_, id);
      const Real two_pi = boost::math::constants::two_pi<Real>();
      for (int k = 0; k < 3; ++k) {
        const Real r = std::sqrt(-2 * std::log(u[2 * k]));
        xi[2 * k] = r * std::cos(two_pi * u[2 * k + 1]);
        xi[2 * k + 1] = r * std::sin(two_pi * u[2 * k + 1]);
      }
    }
    const Real gf = amp_ * sqrt_m;
    for (int k = 0; k < 3; ++k) f[k] += gf * xi[k] - drag * v[k];
    if (p_.rotational) {
      const Real gt = amp_ * sqrt_inertia, rdrag = inertia * inv_damp_;
      for (int k = 0; k < 3; ++k) t[k] += gt * xi[3 + k] - rdrag * w[k];
    }
  }

  /// Convenience overload for particle i of a particle set (solid sphere, I = 0.4 m R^2).
  void apply(particles<Real>& ps, std::size_t i) const noexcept {
    const Real m = ps.mass[i], inertia = Real(0.4) * m * ps.radius[i] * ps.radius[i];
    apply(static_cast<std::uint64_t>(ps.id[i]), m, inertia, std::sqrt(m), std::sqrt(inertia), &ps.v[3 * i],
          &ps.omega[3 * i], &ps.f[3 * i], &ps.torque[3 * i]);
  }

  // the force-term interface
  template <bool Update>
  void add(const term_view<Real>& q, std::size_t i, Real* f, Real* t) const noexcept {
    if constexpr (Update)
      apply(static_cast<std::uint64_t>(q.id[i]), q.mass[i], q.inertia[i], q.sqrt_mass[i], q.sqrt_inertia[i],
            q.v + 3 * i, q.omega + 3 * i, f, t);
  }

 private:
  params p_;
  std::uint64_t step_ = 0;
  Real amp_ = 0, inv_damp_ = 0;
};

}  // namespace gelmech::dem
