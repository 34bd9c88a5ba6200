// Compiled once per GELMECH_CONTRACT_CASE by tests/contact/CMakeLists.txt, each time with one member of an otherwise
// valid piece missing: the build must fail with the message of contact/slots.hpp that names the slot and the member
// (the ctest case matches that message in the compiler's output). Case 0 has nothing missing and must compile.
#include "gelmech/contact/law.hpp"

#include "gelmech/contact/damping/viscous.hpp"
#include "gelmech/contact/normal/hooke.hpp"
#include "gelmech/contact/tangential/cundall_strack.hpp"

#ifndef GELMECH_CONTRACT_CASE
#define GELMECH_CONTRACT_CASE 0
#endif

namespace gc = gelmech::contact;

/// A Hookean normal piece; case 1 drops its stiffness, case 2 its lanes_supported declaration.
template <class Real>
struct my_normal {
  using real = Real;
  static constexpr std::size_t history_size = 0;
  static constexpr bool present = true;
#if GELMECH_CONTRACT_CASE != 2
  static constexpr bool lanes_supported = false;
#endif
  struct params {
    Real k;
  };
  struct coeffs {
    Real k;
  };
  static coeffs mix(const params& p) { return {p.k}; }
  static void apply(const coeffs& c, const gc::pair_state<Real>& s, gc::force_torque<Real>& out) noexcept {
    out.fn_elastic = c.k * s.delta;
  }
  static Real energy(const coeffs& c, Real delta) noexcept { return Real(0.5) * c.k * delta * delta; }
#if GELMECH_CONTRACT_CASE != 1
  static Real stiffness(const coeffs& c, Real) noexcept { return c.k; }
#endif
};

/// A viscous damping piece; case 3 drops the rates the time step asks for.
template <class Real>
struct my_damping {
  static constexpr std::size_t history_size = 0;
  static constexpr bool present = true;
  static constexpr bool lanes_supported = false;
  struct params {
    Real gamma_n;
  };
  struct coeffs {
    Real gamma_n;
  };
  static coeffs mix(const params& p) { return {p.gamma_n}; }
  static void apply(const coeffs& c, const gc::pair_state<Real>& s, gc::force_torque<Real>& out) noexcept {
    out.fn_damping = -c.gamma_n * s.m_eff * s.v_rel.dot(s.n);
  }
  static Real tangential(const coeffs&, const gc::pair_state<Real>&) noexcept { return Real(0); }
#if GELMECH_CONTRACT_CASE != 3
  static gc::damping_rates<Real> rates(const coeffs& c) noexcept { return {c.gamma_n, Real(0)}; }
#endif
};

/// A frictional piece; case 4 drops its energy.
template <class Real>
struct my_tangential : gc::tangential::cundall_strack<Real> {
#if GELMECH_CONTRACT_CASE == 4
  static void energy() noexcept {}  // hides the base's energy(c, history) with one of the wrong shape
#endif
};

/// A rolling piece whose mix forgets the tangential stiffness (case 5).
template <class Real>
struct my_rolling : gc::rolling::none<Real> {
#if GELMECH_CONTRACT_CASE == 5
  static typename gc::rolling::none<Real>::coeffs mix(const typename gc::rolling::none<Real>::params&) { return {}; }
#endif
};

using L = gc::law<my_normal<double>, gc::cohesion::none<double>, my_damping<double>, my_tangential<double>,
                  my_rolling<double>>;

int main() {
  const auto c = L::mix({{1.0}, {}, {0.5}, {0.9, 0.5}, {}});
  return L::normal_stiffness(c, 0.01) == 1.0 ? 0 : 1;
}
