// Force terms: forces and torques on single particles that do not come from contacts (gravity, a thermostat, an
// applied field, a spring to a point), composed at compile time into dem::system as its second template
// argument, one term or dem::terms<A, B, ...>.
//
// The system adds the terms to each free particle in the pass that gathers its contact forces, in order (the
// system's own gravity from settings::gravity first, then the listed terms), on the sums still in registers and
// before the fused second half kick: a term costs one inlined call per free particle and no extra pass over the
// particles. A type with `present = false` (no_thermostat) compiles nothing.
//
// The contract of a term T over Real (checked at compile time by dem::detail::check_term):
//   static constexpr bool present = true;
//   template <bool Update> void add(const term_view<Real>& q, std::size_t i, Real* f, Real* t);
//       adds its force to f[0..2] and its torque to t[0..2] for free particle i (the system's current order).
//       Update is false for the force evaluation of setup() (the engines' step-0 setup, which does not advance
//       the run: a thermostat draws no noise there, a history is not advanced), true in every step. Called from
//       several threads at once for different i: it may write its own per-particle data of row i only.
// and optionally
//   void begin_step(Real dt, std::uint64_t step);   before every force evaluation (steps and setup), e.g. the
//                                                   noise's key or a moving wall's position
//   void bind(const particles<Real>& p);            per-particle caches from the particles' static data (mass,
//                                                   radius, id); called at construction
//   void permute(const std::vector<std::size_t>& perm);  rows of per-particle data follow a spatial sort (the new
//                                                   particle i is the old perm[i], as particles::permute)
//   Real energy(const particles<Real>& p, const box<Real>& b) const;   the term's potential energy, reported by
//                                                   system::energies() (gravity in its own field, the rest summed)
//   records() const; void restore(const decltype(records())&);   the term's own state (e.g. a wall's contact
//                                                   histories): system::checkpoint() saves it, system::restore()
//                                                   puts it back before the setup evaluation
//   static constexpr bool is_thermostat = true;    system::thermostat() returns the first such term
//   static constexpr bool uses_sphere_factors = true;  term_view carries I, sqrt(m), sqrt(I) (the system keeps
//                                                   them once for all terms, sorted with the particles)
//
// Terms act on free particles only (frozen and prescribed ones have their motion imposed). A force that needs a
// global reduction or changes velocities (a wall that moves with the force on it, FIRE) is not a term: it is a
// post-force hook, the callable that system::step(hook) runs after the forces and before the second half kick.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "gelmech/dem/box.hpp"
#include "gelmech/dem/particles.hpp"

namespace gelmech::dem {

/// What a force term sees of the system when it adds its force to particle i: the particle arrays in the
/// system's current order (3 per particle for x, v, omega; x is wrapped into the box) and the step. The solid
/// spheres' moments of inertia I = 0.4 m R^2, sqrt(m) and sqrt(I) are there when some term declares
/// `uses_sphere_factors = true` (the thermostats; null otherwise): the system keeps them, once for all terms.
template <class Real>
struct term_view {
  const Real* x;
  const Real* v;
  const Real* omega;
  const Real* radius;
  const Real* mass;
  const std::int64_t* id;
  const Real* inertia;
  const Real* sqrt_mass;
  const Real* sqrt_inertia;
  Real dt;
  std::uint64_t step;
  const std::int32_t* type = nullptr;  ///< material types (particles::type)
};

/// Uniform gravity: F += m g on each free particle; potential energy -sum m g . x (x unwrapped, relative to the
/// origin). system adds it from settings::gravity as its first term; a scene can list it as a term as well.
template <class Real>
class gravity {
 public:
  static constexpr bool present = true;
  gravity() = default;
  explicit gravity(const std::array<Real, 3>& g) : g_(g), on_(g[0] != 0 || g[1] != 0 || g[2] != 0) {}
  const std::array<Real, 3>& acceleration() const noexcept { return g_; }

  template <bool Update>
  void add(const term_view<Real>& q, std::size_t i, Real* f, Real*) const noexcept {
    if (on_)
      for (int d = 0; d < 3; ++d) f[d] += q.mass[i] * g_[d];
  }

  Real energy(const particles<Real>& p, const box<Real>& b) const {
    Real e = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.mode[i] != motion::free) continue;
      for (int k = 0; k < 3; ++k) e -= p.mass[i] * g_[k] * p.unwrapped(i, k, b);
    }
    return e;
  }

 private:
  std::array<Real, 3> g_{};
  bool on_ = false;
};

/// Several force terms, added in the order listed: dem::system<Law, dem::terms<dem::langevin<double>, my_field>>.
/// Construct with the terms' values, terms<A, B>{a, b}; a default-constructible list needs no argument.
template <class... T>
struct terms {
  std::tuple<T...> list;
  terms() = default;
  explicit terms(T... t) : list(std::move(t)...) {}
};

namespace detail {

template <class T, class Real, class = void>
struct has_begin_step : std::false_type {};
template <class T, class Real>
struct has_begin_step<T, Real, std::void_t<decltype(std::declval<T&>().begin_step(Real{}, std::uint64_t{}))>>
    : std::true_type {};

template <class T, class Real, class = void>
struct has_bind : std::false_type {};
template <class T, class Real>
struct has_bind<T, Real, std::void_t<decltype(std::declval<T&>().bind(std::declval<const particles<Real>&>()))>>
    : std::true_type {};

template <class T, class = void>
struct has_permute : std::false_type {};
template <class T>
struct has_permute<T, std::void_t<decltype(std::declval<T&>().permute(std::declval<const std::vector<std::size_t>&>()))>>
    : std::true_type {};

template <class T, class Real, class = void>
struct has_energy : std::false_type {};
template <class T, class Real>
struct has_energy<T, Real,
                  std::void_t<decltype(Real(std::declval<const T&>().energy(std::declval<const particles<Real>&>(),
                                                                              std::declval<const box<Real>&>())))>>
    : std::true_type {};

template <class T, class Real, class = void>
struct has_add : std::false_type {};
template <class T, class Real>
struct has_add<T, Real,
               std::void_t<decltype(std::declval<T&>().template add<true>(
                                        std::declval<const term_view<Real>&>(), std::size_t{}, std::declval<Real*>(),
                                        std::declval<Real*>())),
                           decltype(std::declval<T&>().template add<false>(
                                        std::declval<const term_view<Real>&>(), std::size_t{}, std::declval<Real*>(),
                                        std::declval<Real*>()))>> : std::true_type {};

template <class T, class = void>
struct is_thermostat : std::false_type {};
template <class T>
struct is_thermostat<T, std::enable_if_t<T::is_thermostat>> : std::true_type {};

template <class T, class = void>
struct uses_sphere_factors : std::false_type {};
template <class T>
struct uses_sphere_factors<T, std::enable_if_t<T::uses_sphere_factors>> : std::true_type {};

template <class Tuple>
struct any_uses_sphere_factors;
template <class... T>
struct any_uses_sphere_factors<std::tuple<T...>> : std::bool_constant<(uses_sphere_factors<T>::value || ...)> {};

/// The compile-time check of a term's contract, with a message that names what is missing.
template <class T, class Real>
constexpr bool check_term() {
  static_assert(std::is_same_v<std::remove_cv_t<decltype(T::present)>, bool>,
                "a force term declares `static constexpr bool present` (true; false compiles nothing)");
  if constexpr (T::present) {
    static_assert(has_add<T, Real>::value,
                  "a force term lacks `template <bool Update> void add(const term_view<Real>& q, std::size_t i, "
                  "Real* f, Real* t)` (its force and torque on free particle i)");
  }
  return true;
}

// The system's terms as a tuple: its gravity first, then the listed terms that are present.
template <class T>
struct listed {
  using type = std::conditional_t<T::present, std::tuple<T>, std::tuple<>>;
};
template <class... T>
struct listed<terms<T...>> {
  using type = decltype(std::tuple_cat(std::declval<typename listed<T>::type>()...));
};

template <class Real, class Terms>
using term_tuple = decltype(std::tuple_cat(std::declval<std::tuple<gravity<Real>>>(),
                                           std::declval<typename listed<Terms>::type>()));

template <class Real, class T>
auto present_part(T&& t) {
  if constexpr (std::decay_t<T>::present)
    return std::tuple<std::decay_t<T>>(std::forward<T>(t));
  else
    return std::tuple<>();
}

template <class Real, class T>
auto make_term_tuple(const std::array<Real, 3>& g, T t) {
  return std::tuple_cat(std::tuple<gravity<Real>>(gravity<Real>(g)), present_part<Real>(std::move(t)));
}
template <class Real, class... T>
auto make_term_tuple(const std::array<Real, 3>& g, terms<T...> t) {
  return std::apply(
      [&](auto&... x) { return std::tuple_cat(std::tuple<gravity<Real>>(gravity<Real>(g)), present_part<Real>(x)...); },
      t.list);
}

template <class T>
struct term_checks;
template <class... T>
struct term_checks<std::tuple<T...>> {
  template <class Real>
  static constexpr bool check() {
    return (check_term<T, Real>() && ... && true);
  }
};

// Index of the first thermostat in a tuple of terms (its size when there is none).
template <class Tuple, std::size_t I = 0>
constexpr std::size_t first_thermostat() {
  if constexpr (I == std::tuple_size_v<Tuple>)
    return I;
  else if constexpr (is_thermostat<std::tuple_element_t<I, Tuple>>::value)
    return I;
  else
    return first_thermostat<Tuple, I + 1>();
}

// A term with state of its own: `records()` and `restore(records)` (dem::plane_wall's histories).
template <class T, class = void>
struct has_records : std::false_type {};
template <class T>
struct has_records<T, std::void_t<decltype(std::declval<const T&>().records()),
                                  decltype(std::declval<T&>().restore(std::declval<const T&>().records()))>>
    : std::true_type {};
template <class T, bool = has_records<T>::value>
struct records_type {
  using type = std::tuple<>;  // a stateless term: nothing to save
};
template <class T>
struct records_type<T, true> {
  using type = std::decay_t<decltype(std::declval<const T&>().records())>;
};
template <class Tuple>
struct term_records;
template <class... T>
struct term_records<std::tuple<T...>> {
  using type = std::tuple<typename records_type<T>::type...>;
};

}  // namespace detail
}  // namespace gelmech::dem
