// Kantor-Webman chain scaling of a monofractal gel (seed, THEORY, after Eq. 16): chains of length
// q/D = c_q phi^(-nu) with nu = 1/(d - d_f), N_c = c_N (q/D)^d_1 particles each, effective stiffnesses
// k_n,c = c_kn k_n phi^(nu d_1) (from k_n = Q/(D L_par), D L_par ~ D^2 N_c) and
// k_t,c = c_kt k_t phi^(nu (2 + d_1)) (from k_t = G/(N_c S_perp^2), S_perp ~ q), and chain number density
// n_c = phi / (pi D^3/6) / N_c. The prefactors c_* are not given by the seed: they default to 1.
#pragma once

#include <cmath>

#include "gelmech/theory/detail/math.hpp"

namespace gelmech::theory {

template <class Real>
struct chain_scaling {
  Real d = Real(3);      ///< Euclidean dimension [-]
  Real d_f = Real(2.3);  ///< fractal dimension [-], 0 < d_f < d (seed: 2.3, from q ~ phi^-1.55 of Fig. 5)
  Real d_1 = Real(1.6);  ///< chain (chemical) dimension [-], > 0: 1 straight ... 1.6 self-avoiding walk [18]
  Real c_q = Real(1);    ///< q = c_q D phi^(-nu) [-]
  Real c_N = Real(1);    ///< N_c = c_N (q/D)^d_1 [-]
  Real c_kn = Real(1);   ///< k_n,c = c_kn k_n phi^(nu d_1) [-]
  Real c_kt = Real(1);   ///< k_t,c = c_kt k_t phi^(nu (2 + d_1)) [-]
};

template <class Real>
void validate(const char* where, const chain_scaling<Real>& s) {
  detail::check_real<Real>();
  require_positive(where, "d", s.d);
  require_positive(where, "d_f", s.d_f);
  detail::require_less(where, "d_f", s.d_f, "d", s.d);
  require_positive(where, "d_1", s.d_1);
  require_positive(where, "c_q", s.c_q);
  require_positive(where, "c_N", s.c_N);
  require_positive(where, "c_kn", s.c_kn);
  require_positive(where, "c_kt", s.c_kt);
}

namespace detail {
template <class Real>
void check_phi(const char* where, Real phi) {
  require_open_interval(where, "phi", phi, Real(0), Real(1));
}
}  // namespace detail

/// nu = 1/(d - d_f), the correlation-length exponent: q/D ~ phi^(-nu).
template <class Real>
Real correlation_exponent(const chain_scaling<Real>& s) {
  validate("gelmech::theory::correlation_exponent", s);
  return Real(1) / (s.d - s.d_f);
}

/// q = c_q D phi^(-1/(d - d_f)) [length].
template <class Real>
Real chain_length(const chain_scaling<Real>& s, Real phi, Real D) {
  constexpr const char* where = "gelmech::theory::chain_length";
  validate(where, s);
  detail::check_phi(where, phi);
  require_positive(where, "D", D);
  using std::pow;
  return s.c_q * D * pow(phi, Real(-1) / (s.d - s.d_f));
}

/// N_c = c_N (q/D)^d_1 = c_N c_q^d_1 phi^(-d_1/(d - d_f)) [-].
template <class Real>
Real chain_particle_number(const chain_scaling<Real>& s, Real phi) {
  constexpr const char* where = "gelmech::theory::chain_particle_number";
  validate(where, s);
  detail::check_phi(where, phi);
  using std::pow;
  return s.c_N * pow(s.c_q, s.d_1) * pow(phi, -s.d_1 / (s.d - s.d_f));
}

/// n_c from n_c N_c = phi / (pi D^3 / 6) [1/length^3].
template <class Real>
Real chain_number_density(const chain_scaling<Real>& s, Real phi, Real D) {
  constexpr const char* where = "gelmech::theory::chain_number_density";
  validate(where, s);
  detail::check_phi(where, phi);
  require_positive(where, "D", D);
  return Real(6) * phi / (detail::pi<Real>() * D * D * D) / chain_particle_number(s, phi);
}

/// k_n,c = c_kn k_n phi^(d_1/(d - d_f)) [force/length].
template <class Real>
Real chain_normal_stiffness(const chain_scaling<Real>& s, Real phi, Real k_n) {
  constexpr const char* where = "gelmech::theory::chain_normal_stiffness";
  validate(where, s);
  detail::check_phi(where, phi);
  require_positive(where, "k_n", k_n);
  using std::pow;
  return s.c_kn * k_n * pow(phi, s.d_1 / (s.d - s.d_f));
}

/// k_t,c = c_kt k_t phi^((2 + d_1)/(d - d_f)) [force/length].
template <class Real>
Real chain_tangential_stiffness(const chain_scaling<Real>& s, Real phi, Real k_t) {
  constexpr const char* where = "gelmech::theory::chain_tangential_stiffness";
  validate(where, s);
  detail::check_phi(where, phi);
  require_positive(where, "k_t", k_t);
  using std::pow;
  return s.c_kt * k_t * pow(phi, (Real(2) + s.d_1) / (s.d - s.d_f));
}

/// All chain-level quantities at volume fraction phi.
template <class Real>
struct chain_properties {
  Real q;    ///< chain length [length]
  Real N_c;  ///< particles per chain [-]
  Real n_c;  ///< chain number density [1/length^3]
  Real k_n;  ///< k_n,c [force/length]
  Real k_t;  ///< k_t,c [force/length]
};

template <class Real>
chain_properties<Real> chain_properties_at(const chain_scaling<Real>& s, Real phi, Real D, Real k_n, Real k_t) {
  return {chain_length(s, phi, D), chain_particle_number(s, phi), chain_number_density(s, phi, D),
          chain_normal_stiffness(s, phi, k_n), chain_tangential_stiffness(s, phi, k_t)};
}

}  // namespace gelmech::theory
