// gelmech contact module: contact-law pieces composed at compile time, the compatibility conventions (seed,
// LIGGGHTS, LAMMPS), ready-made laws, and the critical time step of a law.
#pragma once

#include "gelmech/contact/cohesion/constant.hpp"
#include "gelmech/contact/cohesion/lammps_table.hpp"
#include "gelmech/contact/cohesion/none.hpp"
#include "gelmech/contact/convention.hpp"
#include "gelmech/contact/damping/none.hpp"
#include "gelmech/contact/damping/viscous.hpp"
#include "gelmech/contact/law.hpp"
#include "gelmech/contact/normal/hertz.hpp"
#include "gelmech/contact/normal/hooke.hpp"
#include "gelmech/contact/rolling/epsd2.hpp"
#include "gelmech/contact/rolling/none.hpp"
#include "gelmech/contact/rolling/sds.hpp"
#include "gelmech/contact/tangential/cundall_strack.hpp"
#include "gelmech/contact/tangential/none.hpp"
#include "gelmech/contact/time_step.hpp"
#include "gelmech/contact/type_table.hpp"
#include "gelmech/contact/types.hpp"

namespace gelmech::contact {

/// The seed paper's model: Hooke + constant attraction F0 + viscous normal damping + Cundall-Strack friction
/// capped on k_n delta + epsd2 rolling (k_r = k_t D^2/4, cap mu_r (D/2) k_n delta).
template <class Real>
using seed_law = law<normal::hooke<Real>, cohesion::constant<Real>, damping::viscous<Real>,
                     tangential::cundall_strack<Real, seed_convention>, rolling::epsd2<Real, seed_convention>>;

/// LIGGGHTS 3.8.0 `hooke/stiffness tangential history rolling_friction epsd2` (no cohesion: LIGGGHTS has no
/// constant-force cohesion model).
template <class Real>
using liggghts_law = law<normal::hooke<Real>, cohesion::none<Real>, damping::viscous<Real>,
                         tangential::cundall_strack<Real, liggghts_convention>,
                         rolling::epsd2<Real, liggghts_convention>>;

/// LAMMPS `pair granular hooke ... damping mass_velocity tangential linear_history rolling sds`, plus the constant
/// attraction F0 that `hybrid/overlay ... table` adds (not part of the friction cap), tabulated as LAMMPS does.
template <class Real>
using lammps_law = law<normal::hooke<Real>, cohesion::lammps_table<Real>, damping::viscous<Real>,
                       tangential::cundall_strack<Real, lammps_convention>, rolling::sds<Real, lammps_convention>>;

/// LAMMPS `pair granular hertz k_n damp ...` (otherwise lammps_law): F = k_n sqrt(R_eff delta) delta.
template <class Real>
using lammps_hertz_law = law<normal::hertz<Real>, cohesion::lammps_table<Real>, damping::viscous<Real>,
                             tangential::cundall_strack<Real, lammps_convention>, rolling::sds<Real, lammps_convention>>;

}  // namespace gelmech::contact
