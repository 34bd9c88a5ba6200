// W contacts at once: the lane form of a contact law (docs/contact.md, "The lane form"), used by the DEM
// kernel's pair loop.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>

#include "gelmech/contact/types.hpp"
#include "gelmech/core/attributes.hpp"

#if defined(__GNUC__) || defined(__clang__)
#define GELMECH_HAS_LANES 1
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__AVX__)
#include <immintrin.h>
#endif
#else
#define GELMECH_HAS_LANES 0
#endif

namespace gelmech::contact {

#if GELMECH_HAS_LANES
// Packs wider than the target's registers (e.g. 4 doubles without AVX) are legal and lowered to several
// registers; GCC's -Wpsabi note about how they would be passed between translation units does not apply to
// these inline functions.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace lanes {

template <class Real, int W>
struct pack_of {
  typedef Real type __attribute__((vector_size(sizeof(Real) * W)));
};
template <class Real, int W>
using pack = typename pack_of<Real, W>::type;

template <class Real, int W>
GELMECH_ALWAYS_INLINE pack<Real, W> broadcast(Real x) noexcept {
  pack<Real, W> p;
  for (int l = 0; l < W; ++l) p[l] = x;
  return p;
}

template <class P>
using real_of = std::remove_cv_t<std::remove_reference_t<decltype(P{}[0])>>;
template <class P>
inline constexpr int width_of = static_cast<int>(sizeof(P) / sizeof(real_of<P>));

template <class P>
GELMECH_ALWAYS_INLINE P sqrt(P v) noexcept {
  using Real = real_of<P>;
  constexpr int W = width_of<P>;
#if defined(__AVX__)
  if constexpr (std::is_same_v<Real, double> && W == 4) {
    return reinterpret_cast<P>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(v)));
  } else if constexpr (std::is_same_v<Real, float> && W == 8) {
    return reinterpret_cast<P>(_mm256_sqrt_ps(reinterpret_cast<__m256>(v)));
  }
#endif
#if defined(__SSE2__)
  if constexpr (std::is_same_v<Real, double> && W == 2) {
    return reinterpret_cast<P>(_mm_sqrt_pd(reinterpret_cast<__m128d>(v)));
  } else if constexpr (std::is_same_v<Real, float> && W == 4) {
    return reinterpret_cast<P>(_mm_sqrt_ps(reinterpret_cast<__m128>(v)));
  } else if constexpr (std::is_same_v<Real, double> && W == 4) {
    __m128d h[2];
    __builtin_memcpy(h, &v, sizeof v);
    h[0] = _mm_sqrt_pd(h[0]);
    h[1] = _mm_sqrt_pd(h[1]);
    P r;
    __builtin_memcpy(&r, h, sizeof r);
    return r;
  }
#endif
  P r;
  for (int l = 0; l < W; ++l) r[l] = std::sqrt(v[l]);
  return r;
}

template <class Mask, class P>
GELMECH_ALWAYS_INLINE P where(Mask m, P a, P b) noexcept {
  return m ? a : b;
}

template <class Mask>
GELMECH_ALWAYS_INLINE bool any(Mask m) noexcept {
  constexpr int W = static_cast<int>(sizeof(Mask) / sizeof(m[0]));
  bool r = false;
  for (int l = 0; l < W; ++l) r |= (m[l] != 0);
  return r;
}

template <class P>
struct v3 {
  P x, y, z;
  GELMECH_ALWAYS_INLINE v3& operator+=(const v3& o) noexcept { x += o.x; y += o.y; z += o.z; return *this; }
  GELMECH_ALWAYS_INLINE v3& operator-=(const v3& o) noexcept { x -= o.x; y -= o.y; z -= o.z; return *this; }
};
template <class P> GELMECH_ALWAYS_INLINE v3<P> operator+(const v3<P>& a, const v3<P>& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class P> GELMECH_ALWAYS_INLINE v3<P> operator-(const v3<P>& a, const v3<P>& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class P> GELMECH_ALWAYS_INLINE v3<P> operator*(P s, const v3<P>& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
template <class P> GELMECH_ALWAYS_INLINE v3<P> operator*(const real_of<P>& s, const v3<P>& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
template <class P> GELMECH_ALWAYS_INLINE v3<P> operator-(const v3<P>& a) noexcept { return {-a.x, -a.y, -a.z}; }
template <class P> GELMECH_ALWAYS_INLINE P dot(const v3<P>& a, const v3<P>& b) noexcept { return (a.x * b.x + a.y * b.y) + a.z * b.z; }
template <class P> GELMECH_ALWAYS_INLINE P squared_norm(const v3<P>& a) noexcept { return dot(a, a); }
template <class P> GELMECH_ALWAYS_INLINE v3<P> cross(const v3<P>& a, const v3<P>& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class P, class Mask> GELMECH_ALWAYS_INLINE v3<P> where(Mask m, const v3<P>& a, const v3<P>& b) noexcept {
  return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}
template <class Real, int W>
GELMECH_ALWAYS_INLINE v3<pack<Real, W>> gather3(Real* const* p, std::size_t offset) noexcept {
  v3<pack<Real, W>> r;
  for (int l = 0; l < W; ++l) { r.x[l] = p[l][offset]; r.y[l] = p[l][offset + 1]; r.z[l] = p[l][offset + 2]; }
  return r;
}
template <class Real, int W>
GELMECH_ALWAYS_INLINE void scatter3(const v3<pack<Real, W>>& v, Real* const* p, std::size_t offset) noexcept {
  for (int l = 0; l < W; ++l) { p[l][offset] = v.x[l]; p[l][offset + 1] = v.y[l]; p[l][offset + 2] = v.z[l]; }
}
template <class P>
GELMECH_ALWAYS_INLINE void rotate_into_plane(v3<P>& h, const v3<P>& n) noexcept {
  using Real = real_of<P>;
  const P old2 = squared_norm(h);
  const P inv_old2 = Real(1) / old2;
  const P hn = dot(h, n);
  const v3<P> hp = h - hn * n;
  const P hn2 = hn * hn;
  const P new2 = old2 - hn2;
  const P x = hn2 * inv_old2;
  P scale = Real(1) + x * (Real(0.5) + x * (Real(0.375) + x * Real(0.3125)));
  const auto use_series = x < Real(1e-4);
  const auto kept = old2 == Real(0);
  if (any(~(use_series | kept))) scale = where(use_series, scale, lanes::sqrt(old2 / new2));
  h = where(kept, h, where(new2 > Real(0), scale * hp, hp));
}

}  // namespace lanes

template <class Real, int W>
struct lane_state {
  using P = lanes::pack<Real, W>;
  lanes::v3<P> n;
  P rsq, r, delta, radius_i, radius_j, m_eff, r_eff;
  lanes::v3<P> v_rel, omega_i, omega_j;
  Real dt;
};
/// Packs W contacts' pair states (s[0..W-1]) into one lane_state; dt is taken from s[0].
template <class Real, int W>
GELMECH_ALWAYS_INLINE lane_state<Real, W> to_lanes(const pair_state<Real>* s) noexcept {
  lane_state<Real, W> t{};
  auto put = [](lanes::v3<lanes::pack<Real, W>>& v, int l, const vec3<Real>& x) {
    v.x[l] = x[0];
    v.y[l] = x[1];
    v.z[l] = x[2];
  };
  for (int l = 0; l < W; ++l) {
    put(t.n, l, s[l].n);
    put(t.v_rel, l, s[l].v_rel);
    put(t.omega_i, l, s[l].omega_i);
    put(t.omega_j, l, s[l].omega_j);
    t.rsq[l] = s[l].rsq;
    t.r[l] = s[l].r;
    t.delta[l] = s[l].delta;
    t.radius_i[l] = s[l].radius_i;
    t.radius_j[l] = s[l].radius_j;
    t.m_eff[l] = s[l].m_eff;
    t.r_eff[l] = s[l].r_eff;
  }
  t.dt = s[0].dt;
  return t;
}

template <class Real, int W>
struct lane_out {
  using P = lanes::pack<Real, W>;
  lanes::v3<P> force, torque_i, torque_j;
  P fn_elastic, fn_damping, fn_cohesion;
  GELMECH_ALWAYS_INLINE P fn_total() const noexcept { return fn_elastic + fn_damping + fn_cohesion; }
};

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif  // GELMECH_HAS_LANES

namespace detail {
template <class Piece, class = void>
struct piece_has_lanes : std::false_type {};
template <class Piece>
struct piece_has_lanes<Piece, std::enable_if_t<Piece::lanes_supported>> : std::true_type {};
}  // namespace detail

}  // namespace gelmech::contact
