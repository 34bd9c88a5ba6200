// Counter-based noise: Random123's Philox2x64-10 keyed by the run's seed, with the counter (step, particle id).
// The numbers a particle gets depend only on (seed, step, id), never on thread count or storage order.
#pragma once

#include <array>
#include <cstdint>

#include <Random123/philox.h>

namespace gelmech::dem::detail {

/// Six centred uniform numbers in (-1/2, 1/2) for (seed, step, id): one Philox2x64-10 call (128 random bits,
/// Crush-resistant per Random123's authors), cut into six 21-bit fields, xi = (k + 1/2) 2^-21 - 1/2 with k the
/// field's integer value: exactly symmetric about 0 and with variance (1 - 4^-21)/12, i.e. 1/12 to 2e-13.
/// (A 21-bit uniform is far finer than any thermostat needs; one call per particle halves the cost of the
/// four-word generator.)
template <class Real>
inline std::array<Real, 6> centred_uniform6(std::uint64_t seed, std::uint64_t step, std::uint64_t id) noexcept {
  using rng_t = r123::Philox2x64;
  const rng_t::ctr_type ctr = {{step, id}};
  const rng_t::key_type key = {{seed ^ 0x67656c6d65636831ULL}};  // "gelmech1"
  const rng_t::ctr_type r = rng_t()(ctr, key);
  constexpr std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
  constexpr double scale = 1.0 / double(std::uint64_t(1) << 21);
  const std::uint64_t w0 = r.v[0], w1 = r.v[1];
  const std::uint64_t k[6] = {w0 & mask, (w0 >> 21) & mask, (w0 >> 42) & mask,
                              w1 & mask, (w1 >> 21) & mask, (w1 >> 42) & mask};
  // (k + 1/2) 2^-21 - 1/2 = k 2^-21 + (2^-22 - 1/2): both terms are multiples of 2^-22 below 1, so the sum is
  // exact; k < 2^21 converts from a signed integer in one instruction.
  constexpr double offset = 0.5 * scale - 0.5;
  std::array<Real, 6> u{};
  for (int i = 0; i < 6; ++i)
    u[i] = static_cast<Real>(static_cast<double>(static_cast<std::int64_t>(k[i])) * scale + offset);
  return u;
}

/// Six uniforms in (0, 1) (for Box-Muller): the same fields plus 1/2.
template <class Real>
inline std::array<Real, 6> uniform6(std::uint64_t seed, std::uint64_t step, std::uint64_t id) noexcept {
  auto u = centred_uniform6<double>(seed, step, id);
  std::array<Real, 6> v{};
  for (int i = 0; i < 6; ++i) v[i] = static_cast<Real>(u[i] + 0.5);
  return v;
}

}  // namespace gelmech::dem::detail
