// Shared fixtures for the contact-law tests: a pair state builder and a small rotation helper.
#pragma once

#include <cmath>

#include <Eigen/Geometry>

#include "gelmech/contact.hpp"

namespace gelmech_test {

using gelmech::contact::pair_state;
using gelmech::contact::vec3;

/// Two equal spheres (R = 1/2, m = 1) along x with overlap delta, given relative motion.
template <class Real>
pair_state<Real> equal_pair(Real delta, const vec3<Real>& v_rel = vec3<Real>::Zero(),
                            const vec3<Real>& w_i = vec3<Real>::Zero(), const vec3<Real>& w_j = vec3<Real>::Zero(),
                            Real dt = Real(0.02)) {
  pair_state<Real> s;
  s.n = vec3<Real>(1, 0, 0);
  s.r = Real(1) - delta;
  s.rsq = s.r * s.r;
  s.delta = delta;
  s.radius_i = s.radius_j = Real(0.5);
  s.m_eff = Real(0.5);
  s.r_eff = Real(0.25);
  s.v_rel = v_rel;
  s.omega_i = w_i;
  s.omega_j = w_j;
  s.dt = dt;
  return s;
}

/// The same state seen in a frame rotated by Q.
template <class Real>
pair_state<Real> rotated(const pair_state<Real>& s, const Eigen::Matrix<Real, 3, 3>& Q) {
  pair_state<Real> t = s;
  t.n = Q * s.n;
  t.v_rel = Q * s.v_rel;
  t.omega_i = Q * s.omega_i;
  t.omega_j = Q * s.omega_j;
  return t;
}

template <class Real>
Eigen::Matrix<Real, 3, 3> some_rotation() {
  return Eigen::AngleAxis<Real>(Real(0.7), vec3<Real>(Real(1), Real(-2), Real(0.5)).normalized()).toRotationMatrix();
}

}  // namespace gelmech_test
