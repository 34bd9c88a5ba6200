// A contact law composed at compile time: normal + cohesion + damping + tangential + rolling. Every piece but
// the normal one may be an empty `none` type; an absent piece adds no history, no coefficients and no code
// (`if constexpr`), which tests prove with static_assert on history_size and sizeof(coeffs). Each slot's contract
// is contact/slots.hpp, checked here at compile time; callers ask the law (normal_stiffness, damping, ...), never
// a piece's fields.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "gelmech/contact/cohesion/none.hpp"
#include "gelmech/contact/convention.hpp"
#include "gelmech/contact/damping/none.hpp"
#include "gelmech/contact/detail/vector_ops.hpp"
#include "gelmech/contact/lanes.hpp"
#include "gelmech/contact/rolling/none.hpp"
#include "gelmech/contact/slots.hpp"
#include "gelmech/contact/tangential/none.hpp"
#include "gelmech/contact/types.hpp"

namespace gelmech::contact {

namespace detail {
template <class Piece, class = void>
struct piece_convention {
  using type = void;
};
template <class Piece>
struct piece_convention<Piece, std::void_t<typename Piece::convention>> {
  using type = typename Piece::convention;
};
/// Whether a tangential or rolling piece has a wall form apply_wall (else a wall contact uses apply).
template <class Piece, class = void>
struct piece_has_wall_form : std::false_type {};
template <class Piece>
struct piece_has_wall_form<Piece, std::void_t<decltype(&Piece::template apply_wall<true>)>> : std::true_type {};
/// Whether a piece checks the radii a scene uses (check_radii(coeffs, r_min, r_max); lammps_table does).
template <class Piece, class Coeffs, class Real, class = void>
struct piece_checks_radii : std::false_type {};
template <class Piece, class Coeffs, class Real>
struct piece_checks_radii<Piece, Coeffs, Real,
                          std::void_t<decltype(Piece::check_radii(std::declval<const Coeffs&>(), Real(), Real()))>>
    : std::true_type {};
template <class A, class B>
inline constexpr bool conventions_agree =
    std::is_void_v<A> || std::is_void_v<B> || std::is_same_v<A, B>;
}  // namespace detail

template <class Normal, class Cohesion = cohesion::none<typename Normal::real>,
          class Damping = damping::none<typename Normal::real>,
          class Tangential = tangential::none<typename Normal::real>,
          class Rolling = rolling::none<typename Normal::real>>
struct law {
  using real = typename Normal::real;
  static_assert(slots::check_normal<real, Normal>::value && slots::check_cohesion<real, Cohesion>::value &&
                slots::check_damping<real, Damping>::value && slots::check_tangential<real, Tangential>::value &&
                slots::check_rolling<real, Rolling>::value);
  using normal_type = Normal;
  using cohesion_type = Cohesion;
  using damping_type = Damping;
  using tangential_type = Tangential;
  using rolling_type = Rolling;
  using tangential_convention = typename detail::piece_convention<Tangential>::type;
  using rolling_convention = typename detail::piece_convention<Rolling>::type;
  static_assert(detail::conventions_agree<tangential_convention, rolling_convention>,
                "gelmech::contact::law: the tangential and rolling pieces must use the same convention");
  /// The convention deciding the cap normal force (the seed's when no piece names one).
  using convention = std::conditional_t<
      !std::is_void_v<tangential_convention>, tangential_convention,
      std::conditional_t<!std::is_void_v<rolling_convention>, rolling_convention, seed_convention>>;

  static constexpr std::size_t tangential_offset = 0;
  static constexpr std::size_t rolling_offset = Tangential::history_size;
  /// Reals of per-contact history: the sum over the pieces (0 for a frictionless, free-rolling law).
  static constexpr std::size_t history_size = Tangential::history_size + Rolling::history_size;

  struct params {
    typename Normal::params normal{};
    GELMECH_NO_UNIQUE_ADDRESS typename Cohesion::params cohesion{};
    GELMECH_NO_UNIQUE_ADDRESS typename Damping::params damping{};
    GELMECH_NO_UNIQUE_ADDRESS typename Tangential::params tangential{};
    GELMECH_NO_UNIQUE_ADDRESS typename Rolling::params rolling{};
  };
  struct coeffs {
    typename Normal::coeffs normal;
    GELMECH_NO_UNIQUE_ADDRESS typename Cohesion::coeffs cohesion;
    GELMECH_NO_UNIQUE_ADDRESS typename Damping::coeffs damping;
    GELMECH_NO_UNIQUE_ADDRESS typename Tangential::coeffs tangential;
    GELMECH_NO_UNIQUE_ADDRESS typename Rolling::coeffs rolling;
  };

  /// Validates every piece's parameters (throws gelmech::invalid_argument) and precomputes coefficients.
  static coeffs mix(const params& p) {
    coeffs c{Normal::mix(p.normal), Cohesion::mix(p.cohesion), Damping::mix(p.damping),
             Tangential::mix(p.tangential), {}};
    c.rolling = Rolling::mix(p.rolling, tangential_stiffness(c));
    return c;
  }

  /// Refuses (gelmech::invalid_argument) a scene whose sphere radii, from r_min to r_max, a piece cannot model as
  /// the engine it copies does (LAMMPS' pair table with several radii); a no-op for every other law.
  static void check_radii(const coeffs& c, real r_min, real r_max) {
    if constexpr (detail::piece_checks_radii<Cohesion, typename Cohesion::coeffs, real>::value)
      Cohesion::check_radii(c.cohesion, r_min, r_max);
  }

  /// Whether the normal force depends on the contact's size (R_eff) as well as its overlap (Hertz).
  static constexpr bool sized_normal = slots::detail::has_sized_stiffness<real, Normal>::value;
  /// Tangent normal stiffness dF_n^e/d delta at overlap delta of a contact with effective radius r_eff
  /// [force/length] (the normal piece's answer; a Hookean piece ignores r_eff).
  static real normal_stiffness(const coeffs& c, real delta, real r_eff) noexcept {
    if constexpr (sized_normal) {
      return Normal::stiffness(c.normal, delta, r_eff);
    } else {
      return Normal::stiffness(c.normal, delta);
    }
  }
  /// The same for a normal piece that does not depend on the contact's size (a Hookean one).
  static real normal_stiffness(const coeffs& c, real delta) noexcept {
    static_assert(!sized_normal, "gelmech::contact::law::normal_stiffness: this normal piece needs r_eff as well");
    return Normal::stiffness(c.normal, delta);
  }
  /// Stiffness of the tangential spring [force/length]; 0 for a frictionless law.
  static real tangential_stiffness(const coeffs& c) noexcept {
    if constexpr (Tangential::present) {
      return Tangential::stiffness(c.tangential);
    } else {
      return real(0);
    }
  }
  /// Stiffness of the rolling spring of a contact [force length / rad]; 0 for a free-rolling law.
  static real rolling_stiffness(const coeffs& c, const pair_state<real>& s) noexcept {
    if constexpr (Rolling::present) {
      return Rolling::stiffness(c.rolling, s);
    } else {
      return real(0);
    }
  }
  /// Viscous rates per unit effective mass [1/t]; zero for an undamped law.
  static damping_rates<real> damping(const coeffs& c) noexcept {
    if constexpr (Damping::present) {
      return Damping::rates(c.damping);
    } else {
      return {};
    }
  }

#if GELMECH_HAS_LANES
  /// Every piece has a lane form (apply_lanes): the DEM kernel evaluates W contacts per call.
  static constexpr bool lanes_supported =
      detail::piece_has_lanes<Normal>::value && detail::piece_has_lanes<Cohesion>::value &&
      detail::piece_has_lanes<Damping>::value && detail::piece_has_lanes<Tangential>::value &&
      detail::piece_has_lanes<Rolling>::value;
#else
  static constexpr bool lanes_supported = false;
#endif

  /// The normal force that bounds friction and rolling, per the convention.
  static real cap_force(const force_torque<real>& out) noexcept {
    if constexpr (convention::cap == cap_normal_force::elastic) {
      return out.fn_elastic;
    } else {
      return std::abs(out.fn_elastic + out.fn_damping);
    }
  }

  /// Energies stored in one contact [force length]: the elastic springs, and the cohesive potential -F0 delta
  /// (the work the attraction did closing the overlap; needed for energy conservation, not elastic).
  struct energies {
    real normal = 0, tangential = 0, rolling = 0, cohesion = 0;
    real elastic() const noexcept { return normal + tangential + rolling; }
    real total() const noexcept { return elastic() + cohesion; }
  };
  static energies energy(const coeffs& c, const pair_state<real>& s, const real* history) noexcept {
    energies e;
    if constexpr (slots::detail::has_sized_energy<real, Normal>::value) {
      e.normal = Normal::energy(c.normal, s.delta, s.r_eff);
    } else {
      e.normal = Normal::energy(c.normal, s.delta);
    }
    if constexpr (Cohesion::present) e.cohesion = Cohesion::energy(c.cohesion, s.delta);
    if constexpr (Tangential::present) e.tangential = Tangential::energy(c.tangential, history + tangential_offset);
    if constexpr (Rolling::present) e.rolling = Rolling::energy(c.rolling, s, history + rolling_offset);
    return e;
  }

  /// One contact (delta > 0): fills `out` and updates `history` (history_size Reals, zero for a new contact).
  /// Update = false computes the force from the stored history without advancing it (engines' step-0 setup).
  template <bool Update = true>
  GELMECH_ALWAYS_INLINE static void apply(const coeffs& c, const pair_state<real>& s, real* history,
                                          force_torque<real>& out) noexcept {
    apply_contact<Update, false>(c, s, history, out);
  }

  /// The contact of sphere i with a plane wall (dem::plane_wall: radius_j = 0, omega_j = 0, R_eff = R_i,
  /// m_eff = m_i): apply() with the tangential and rolling pieces' wall forms where they have one (the engines'
  /// wall levers, docs/engines.md 7.6; the seed's are the pair levers).
  template <bool Update = true>
  static void apply_wall(const coeffs& c, const pair_state<real>& s, real* history, force_torque<real>& out) noexcept {
    apply_contact<Update, true>(c, s, history, out);
  }

 private:
  template <bool Update, bool Wall>
  GELMECH_ALWAYS_INLINE static void apply_contact(const coeffs& c, const pair_state<real>& s, real* history,
                                                  force_torque<real>& out) noexcept {
    out = force_torque<real>{};
    Normal::apply(c.normal, s, out);
    if constexpr (Cohesion::present) Cohesion::apply(c.cohesion, s, out);
    if constexpr (Damping::present) Damping::apply(c.damping, s, out);
    out.force = out.fn_total() * s.n;
    if constexpr (Tangential::present || Rolling::present) {
      const real cap = cap_force(out);
      if constexpr (Tangential::present) {
        if constexpr (Wall && detail::piece_has_wall_form<Tangential>::value) {
          Tangential::template apply_wall<Update>(c.tangential, s, Damping::tangential(c.damping, s), cap,
                                                  history + tangential_offset, out);
        } else {
          Tangential::template apply<Update>(c.tangential, s, Damping::tangential(c.damping, s), cap,
                                             history + tangential_offset, out);
        }
      }
      if constexpr (Rolling::present) {
        if constexpr (Wall && detail::piece_has_wall_form<Rolling>::value) {
          Rolling::template apply_wall<Update>(c.rolling, s, cap, history + rolling_offset, out);
        } else {
          Rolling::template apply<Update>(c.rolling, s, cap, history + rolling_offset, out);
        }
      }
    }
  }

 public:
#if GELMECH_HAS_LANES
  /// apply<true> for W contacts at once: lane l of `out` and the history at history[l] are bitwise what apply()
  /// gives contact l (the same operations in the same order; branches become selects). Requires lanes_supported.
  template <int W>
  GELMECH_ALWAYS_INLINE static void apply_lanes(const coeffs& c, const lane_state<real, W>& s, real* const* history,
                                                lane_out<real, W>& out) noexcept {
    static_assert(lanes_supported, "gelmech::contact::law::apply_lanes: a piece of this law has no lane form");
    out = lane_out<real, W>{};
    Normal::apply_lanes(c.normal, s, out);
    if constexpr (Cohesion::present) Cohesion::apply_lanes(c.cohesion, s, out);
    if constexpr (Damping::present) Damping::apply_lanes(c.damping, s, out);
    out.force = out.fn_total() * s.n;
    if constexpr (Tangential::present || Rolling::present) {
      lanes::pack<real, W> cap;
      if constexpr (convention::cap == cap_normal_force::elastic) {
        cap = out.fn_elastic;
      } else {
        const lanes::pack<real, W> sum = out.fn_elastic + out.fn_damping;
        for (int l = 0; l < W; ++l) cap[l] = std::abs(sum[l]);
      }
      if constexpr (Tangential::present)
        Tangential::apply_lanes(c.tangential, s, Damping::tangential_lanes(c.damping, s), cap, history,
                                tangential_offset, out);
      if constexpr (Rolling::present) Rolling::apply_lanes(c.rolling, s, cap, history, rolling_offset, out);
    }
  }
#endif
};

}  // namespace gelmech::contact
