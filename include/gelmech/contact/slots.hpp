// The contract of each slot of contact::law: what a piece must provide to be composed, checked at compile time by
// law<> with a message that names the slot and the missing member (instead of an error deep inside the kernel).
// docs/extending.md shows a piece written against it; tests/contact/contract/ proves each message.
//
// Every piece (c: const coeffs&, s: const pair_state<Real>&, out: force_torque<Real>&):
//   static constexpr std::size_t history_size;   Reals of per-contact history it keeps (0: none)
//   static constexpr bool present;               false for the empty `none` pieces (they add no code)
//   struct params; struct coeffs;                what a user sets; what mix() precomputes from it
//   static constexpr bool lanes_supported;       true: it has apply_lanes<W> (the kernel's SIMD path); false: the law
//                                                runs scalar, which the kernel reports as system::uses_lanes
// and per slot:
//   normal:     coeffs mix(const params&);  void apply(c, s, out);  Real energy(c, Real delta);
//               Real stiffness(c, Real delta)   tangent stiffness dF_n/d delta at overlap delta [force/length]
//               (a piece whose force depends on the contact's size, e.g. Hertz, has energy(c, delta, r_eff) and
//               stiffness(c, delta, r_eff) instead)
//   cohesion:   coeffs mix(const params&);  void apply(c, s, out);  Real energy(c, Real delta) (when present)
//   damping:    coeffs mix(const params&);  void apply(c, s, out);  Real tangential(c, s) (gamma_t m_eff, handed to
//               the tangential piece);  damping_rates<Real> rates(c) (when present) [1/t]
//   tangential: coeffs mix(const params&);  template <bool Update> void apply(c, s, Real damp_t, Real cap,
//               Real* history, out);  Real energy(c, const Real* history) and Real stiffness(c) (when present)
//   rolling:    coeffs mix(const params&, Real k_t) (k_t: the tangential piece's stiffness);  template <bool Update>
//               void apply(c, s, Real cap, Real* history, out);  Real energy(c, s, const Real* history) and
//               Real stiffness(c, s) [force length / rad] (when present)
// Optional for tangential and rolling pieces: template <bool Update> void apply_wall(...), the same signature as
// apply, for a sphere's contact with a plane wall (law::apply_wall, dem::plane_wall); without it a wall contact
// uses apply.
// A law answers the kernel's and the time step's questions through these (law::normal_stiffness, ::damping, ...),
// never through a piece's field names, so a new piece (e.g. a Hertz normal force) works with every caller.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>

#include "gelmech/contact/lanes.hpp"
#include "gelmech/contact/types.hpp"

namespace gelmech::contact::slots {

namespace detail {

template <class P, class = void>
struct has_basics : std::false_type {};
template <class P>
struct has_basics<P, std::void_t<typename P::params, typename P::coeffs, decltype(std::size_t{P::history_size}),
                                 decltype(bool{P::present})>> : std::true_type {};

template <class P, class = void>
struct declares_lanes : std::false_type {};
template <class P>
struct declares_lanes<P, std::void_t<decltype(bool{P::lanes_supported})>> : std::true_type {};

template <class P, class = void>
struct has_mix : std::false_type {};
template <class P>
struct has_mix<P, std::void_t<decltype(typename P::coeffs{P::mix(std::declval<const typename P::params&>())})>>
    : std::true_type {};

template <class Real, class P, class = void>
struct has_mix_kt : std::false_type {};
template <class Real, class P>
struct has_mix_kt<Real, P, std::void_t<decltype(typename P::coeffs{
                               P::mix(std::declval<const typename P::params&>(), std::declval<Real>())})>>
    : std::true_type {};

template <class Real, class P, class = void>
struct has_plain_apply : std::false_type {};
template <class Real, class P>
struct has_plain_apply<Real, P,
                       std::void_t<decltype(P::apply(std::declval<const typename P::coeffs&>(),
                                                     std::declval<const pair_state<Real>&>(),
                                                     std::declval<force_torque<Real>&>()))>> : std::true_type {};

template <class Real, class P, class = void>
struct has_tangential_apply : std::false_type {};
template <class Real, class P>
struct has_tangential_apply<
    Real, P,
    std::void_t<decltype(P::template apply<true>(std::declval<const typename P::coeffs&>(),
                                                 std::declval<const pair_state<Real>&>(), std::declval<Real>(),
                                                 std::declval<Real>(), std::declval<Real*>(),
                                                 std::declval<force_torque<Real>&>())),
                decltype(P::template apply<false>(std::declval<const typename P::coeffs&>(),
                                                  std::declval<const pair_state<Real>&>(), std::declval<Real>(),
                                                  std::declval<Real>(), std::declval<Real*>(),
                                                  std::declval<force_torque<Real>&>()))>> : std::true_type {};

template <class Real, class P, class = void>
struct has_rolling_apply : std::false_type {};
template <class Real, class P>
struct has_rolling_apply<
    Real, P,
    std::void_t<decltype(P::template apply<true>(std::declval<const typename P::coeffs&>(),
                                                 std::declval<const pair_state<Real>&>(), std::declval<Real>(),
                                                 std::declval<Real*>(), std::declval<force_torque<Real>&>())),
                decltype(P::template apply<false>(std::declval<const typename P::coeffs&>(),
                                                  std::declval<const pair_state<Real>&>(), std::declval<Real>(),
                                                  std::declval<Real*>(), std::declval<force_torque<Real>&>()))>>
    : std::true_type {};

template <class Real, class P, class = void>
struct has_overlap_energy : std::false_type {};
template <class Real, class P>
struct has_overlap_energy<Real, P, std::enable_if_t<std::is_convertible_v<
                                       decltype(P::energy(std::declval<const typename P::coeffs&>(), std::declval<Real>())),
                                       Real>>> : std::true_type {};

template <class Real, class P, class = void>
struct has_overlap_stiffness : std::false_type {};
template <class Real, class P>
struct has_overlap_stiffness<Real, P,
                             std::enable_if_t<std::is_convertible_v<
                                 decltype(P::stiffness(std::declval<const typename P::coeffs&>(), std::declval<Real>())),
                                 Real>>> : std::true_type {};

// A normal piece whose force depends on the contact's size as well (Hertz: R_eff) answers with (delta, r_eff).
template <class Real, class P, class = void>
struct has_sized_energy : std::false_type {};
template <class Real, class P>
struct has_sized_energy<Real, P,
                        std::enable_if_t<std::is_convertible_v<
                            decltype(P::energy(std::declval<const typename P::coeffs&>(), std::declval<Real>(),
                                               std::declval<Real>())),
                            Real>>> : std::true_type {};
template <class Real, class P, class = void>
struct has_sized_stiffness : std::false_type {};
template <class Real, class P>
struct has_sized_stiffness<Real, P,
                           std::enable_if_t<std::is_convertible_v<
                               decltype(P::stiffness(std::declval<const typename P::coeffs&>(), std::declval<Real>(),
                                                     std::declval<Real>())),
                               Real>>> : std::true_type {};

template <class Real, class P, class = void>
struct has_damping_queries : std::false_type {};
template <class Real, class P>
struct has_damping_queries<
    Real, P,
    std::enable_if_t<std::is_convertible_v<decltype(P::tangential(std::declval<const typename P::coeffs&>(),
                                                                  std::declval<const pair_state<Real>&>())),
                                           Real>>> : std::true_type {};

template <class Real, class P, class = void>
struct has_damping_rates : std::false_type {};
template <class Real, class P>
struct has_damping_rates<Real, P,
                         std::enable_if_t<std::is_same_v<decltype(P::rates(std::declval<const typename P::coeffs&>())),
                                                         damping_rates<Real>>>> : std::true_type {};

template <class Real, class P, class = void>
struct has_history_energy : std::false_type {};
template <class Real, class P>
struct has_history_energy<Real, P,
                          std::enable_if_t<std::is_convertible_v<
                              decltype(P::energy(std::declval<const typename P::coeffs&>(), std::declval<const Real*>())),
                              Real>>> : std::true_type {};

template <class Real, class P, class = void>
struct has_plain_stiffness : std::false_type {};
template <class Real, class P>
struct has_plain_stiffness<
    Real, P,
    std::enable_if_t<std::is_convertible_v<decltype(P::stiffness(std::declval<const typename P::coeffs&>())), Real>>>
    : std::true_type {};

template <class Real, class P, class = void>
struct has_rolling_queries : std::false_type {};
template <class Real, class P>
struct has_rolling_queries<
    Real, P,
    std::enable_if_t<std::is_convertible_v<decltype(P::energy(std::declval<const typename P::coeffs&>(),
                                                              std::declval<const pair_state<Real>&>(),
                                                              std::declval<const Real*>())),
                                           Real> &&
                     std::is_convertible_v<decltype(P::stiffness(std::declval<const typename P::coeffs&>(),
                                                                 std::declval<const pair_state<Real>&>())),
                                           Real>>> : std::true_type {};

template <class P>
constexpr bool present_v() {
  if constexpr (has_basics<P>::value) {
    return P::present;
  } else {
    return false;
  }
}

}  // namespace detail

// Each check is a class template whose instantiation static_asserts the slot's contract; law<> instantiates one per
// slot. A failed assertion's message starts with the slot, so the compiler's first error says what to add.

template <class P>
struct check_common {
  static_assert(detail::has_basics<P>::value,
                "gelmech::contact::law: a piece must declare `struct params`, `struct coeffs`, "
                "`static constexpr std::size_t history_size` and `static constexpr bool present` (contact/slots.hpp)");
#if GELMECH_HAS_LANES
  static_assert(detail::declares_lanes<P>::value,
                "gelmech::contact::law: a piece must declare `static constexpr bool lanes_supported` (true with "
                "apply_lanes<W>, false to run scalar; contact/slots.hpp)");
#endif
  static constexpr bool value = true;
};

template <class Real, class P>
struct check_normal : check_common<P> {
  static_assert(!detail::has_basics<P>::value || detail::has_mix<P>::value,
                "gelmech::contact::law: the normal piece lacks `static coeffs mix(const params&)`");
  static_assert(!detail::has_basics<P>::value || detail::has_plain_apply<Real, P>::value,
                "gelmech::contact::law: the normal piece lacks `static void apply(const coeffs&, const "
                "pair_state<Real>&, force_torque<Real>&)`");
  static_assert(!detail::has_basics<P>::value || detail::has_overlap_energy<Real, P>::value ||
                    detail::has_sized_energy<Real, P>::value,
                "gelmech::contact::law: the normal piece lacks `static Real energy(const coeffs&, Real delta)` (or "
                "`energy(const coeffs&, Real delta, Real r_eff)`)");
  static_assert(!detail::has_basics<P>::value || detail::has_overlap_stiffness<Real, P>::value ||
                    detail::has_sized_stiffness<Real, P>::value,
                "gelmech::contact::law: the normal piece lacks `static Real stiffness(const coeffs&, Real delta)` (or "
                "`stiffness(const coeffs&, Real delta, Real r_eff)`: the tangent stiffness the critical time step "
                "needs)");
  static_assert(!detail::has_basics<P>::value || detail::present_v<P>(),
                "gelmech::contact::law: the normal piece must be present (it decides what a contact is)");
};

template <class Real, class P>
struct check_cohesion : check_common<P> {
  static_assert(!detail::has_basics<P>::value || detail::has_mix<P>::value,
                "gelmech::contact::law: the cohesion piece lacks `static coeffs mix(const params&)`");
  static_assert(!detail::has_basics<P>::value || detail::has_plain_apply<Real, P>::value,
                "gelmech::contact::law: the cohesion piece lacks `static void apply(const coeffs&, const "
                "pair_state<Real>&, force_torque<Real>&)`");
  static_assert(!detail::present_v<P>() || detail::has_overlap_energy<Real, P>::value,
                "gelmech::contact::law: the cohesion piece lacks `static Real energy(const coeffs&, Real delta)`");
};

template <class Real, class P>
struct check_damping : check_common<P> {
  static_assert(!detail::has_basics<P>::value || detail::has_mix<P>::value,
                "gelmech::contact::law: the damping piece lacks `static coeffs mix(const params&)`");
  static_assert(!detail::has_basics<P>::value || detail::has_plain_apply<Real, P>::value,
                "gelmech::contact::law: the damping piece lacks `static void apply(const coeffs&, const "
                "pair_state<Real>&, force_torque<Real>&)`");
  static_assert(!detail::has_basics<P>::value || detail::has_damping_queries<Real, P>::value,
                "gelmech::contact::law: the damping piece lacks `static Real tangential(const coeffs&, const "
                "pair_state<Real>&)` (gamma_t m_eff, handed to the tangential piece)");
  static_assert(!detail::present_v<P>() || detail::has_damping_rates<Real, P>::value,
                "gelmech::contact::law: the damping piece lacks `static damping_rates<Real> rates(const coeffs&)` "
                "(the rates the critical time step needs)");
};

template <class Real, class P>
struct check_tangential : check_common<P> {
  static_assert(!detail::has_basics<P>::value || detail::has_mix<P>::value,
                "gelmech::contact::law: the tangential piece lacks `static coeffs mix(const params&)`");
  static_assert(!detail::has_basics<P>::value || detail::has_tangential_apply<Real, P>::value,
                "gelmech::contact::law: the tangential piece lacks `template <bool Update> static void apply(const "
                "coeffs&, const pair_state<Real>&, Real damp_t, Real cap, Real* history, force_torque<Real>&)`");
  static_assert(!detail::present_v<P>() || detail::has_history_energy<Real, P>::value,
                "gelmech::contact::law: the tangential piece lacks `static Real energy(const coeffs&, const Real* "
                "history)`");
  static_assert(!detail::present_v<P>() || detail::has_plain_stiffness<Real, P>::value,
                "gelmech::contact::law: the tangential piece lacks `static Real stiffness(const coeffs&)` (the "
                "critical time step's and the rolling piece's k_t)");
};

template <class Real, class P>
struct check_rolling : check_common<P> {
  static_assert(!detail::has_basics<P>::value || detail::has_mix_kt<Real, P>::value,
                "gelmech::contact::law: the rolling piece lacks `static coeffs mix(const params&, Real k_t)`");
  static_assert(!detail::has_basics<P>::value || detail::has_rolling_apply<Real, P>::value,
                "gelmech::contact::law: the rolling piece lacks `template <bool Update> static void apply(const "
                "coeffs&, const pair_state<Real>&, Real cap, Real* history, force_torque<Real>&)`");
  static_assert(!detail::present_v<P>() || detail::has_rolling_queries<Real, P>::value,
                "gelmech::contact::law: the rolling piece lacks `static Real energy(const coeffs&, const "
                "pair_state<Real>&, const Real* history)` or `static Real stiffness(const coeffs&, const "
                "pair_state<Real>&)`");
};

}  // namespace gelmech::contact::slots
