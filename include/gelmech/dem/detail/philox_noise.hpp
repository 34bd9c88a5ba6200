// Counter-based noise: Random123's Philox4x64-10 keyed by the run's seed, with the counter (step, particle id,
// stream). The numbers a particle gets depend only on (seed, step, id), never on thread count or storage order.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include <Random123/philox.h>

namespace gelmech::dem::detail {

/// Eight uniform numbers in (0, 1) for (seed, step, id, stream): one Philox4x64-10 call, each 64-bit word split
/// into two 32-bit halves, u = (h + 1/2) 2^-32 (never 0 or 1, safe for logarithms).
template <class Real>
inline std::array<Real, 8> uniform8(std::uint64_t seed, std::uint64_t step, std::uint64_t id,
                                    std::uint64_t stream) noexcept {
  using rng_t = r123::Philox4x64;
  const rng_t::ctr_type ctr = {{step, id, stream, 0x67656c6d65636831ULL}};  // last word: "gelmech1"
  const rng_t::key_type key = {{seed, 0x9e3779b97f4a7c15ULL}};
  const rng_t::ctr_type r = rng_t()(ctr, key);
  std::array<Real, 8> u{};
  constexpr double scale = 1.0 / 4294967296.0;  // 2^-32
  for (int k = 0; k < 4; ++k) {
    const std::uint64_t w = r.v[k];
    u[2 * k] = static_cast<Real>((static_cast<double>(w & 0xffffffffULL) + 0.5) * scale);
    u[2 * k + 1] = static_cast<Real>((static_cast<double>(w >> 32) + 0.5) * scale);
  }
  return u;
}

}  // namespace gelmech::dem::detail
