// The data a contact law sees and produces: the geometry and kinematics of one contact (pair_state) and the
// force and torques it returns (force_torque). Sign conventions follow LAMMPS/LIGGGHTS: n points from j to i,
// overlap delta = R_i + R_j - r > 0 in contact, v_n = (v_i - v_j).n < 0 while approaching, normal forces > 0 repel.
#pragma once

#include <Eigen/Core>

namespace gelmech::contact {

/// A 3-vector. Contact laws use Eigen's fixed-size vectors: no allocation, fully inlined.
template <class Real>
using vec3 = Eigen::Matrix<Real, 3, 1>;

/// Geometry and kinematics of one contact, filled by the DEM kernel (or a test) before calling a law.
/// Units: lengths [D], masses [m], velocities [D/t], angular velocities [1/t], time [t].
template <class Real>
struct pair_state {
  vec3<Real> n;        ///< unit normal from j to i, (x_i - x_j)/r
  Real rsq;            ///< squared centre distance, as computed from the coordinates [D^2]
  Real r;              ///< centre distance sqrt(rsq) [D]
  Real delta;          ///< overlap R_i + R_j - r [D], > 0 in contact
  Real radius_i;       ///< sphere radius of i [D]
  Real radius_j;       ///< sphere radius of j [D]
  Real m_eff;          ///< effective mass m_i m_j/(m_i + m_j) [m]
  Real r_eff;          ///< effective radius R_i R_j/(R_i + R_j) [D] (the kernel caches it per pair)
  vec3<Real> v_rel;    ///< v_i - v_j [D/t]
  vec3<Real> omega_i;  ///< angular velocity of i [1/t]
  vec3<Real> omega_j;  ///< angular velocity of j [1/t]
  Real dt;             ///< time step [t]
};

/// Viscous damping rates of a contact per unit effective mass [1/t]: a damping piece's answer to the time step
/// (damping force -rate m_eff v along the normal and in the tangential plane).
template <class Real>
struct damping_rates {
  Real normal = 0;
  Real tangential = 0;
};

/// What a law returns for one contact. The force acts on i; j receives -force (Newton's third law).
/// The scalar normal parts are kept so later pieces (the Coulomb and rolling caps) and observers can use them.
template <class Real>
struct force_torque {
  vec3<Real> force = vec3<Real>::Zero();     ///< total contact force on i [k_n D]
  vec3<Real> torque_i = vec3<Real>::Zero();  ///< torque on i [k_n D^2]
  vec3<Real> torque_j = vec3<Real>::Zero();  ///< torque on j [k_n D^2]
  Real fn_elastic = 0;                       ///< Hookean repulsion k_n delta (>= 0) [k_n D]
  Real fn_damping = 0;                       ///< viscous normal force -gamma_n m_eff v_n [k_n D]
  Real fn_cohesion = 0;                      ///< cohesive normal force (<= 0, -F0 for the seed) [k_n D]
  bool sliding = false;                      ///< the tangential force sits on its Coulomb cap this step
  bool rolling = false;                      ///< the rolling torque sits on its cap this step

  /// Sum of the normal parts along n (> 0 repulsive).
  Real fn_total() const noexcept { return fn_elastic + fn_damping + fn_cohesion; }
};

}  // namespace gelmech::contact
