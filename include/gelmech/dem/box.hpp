// The simulation box: periodic or bounded along each axis (the seed: periodic in x and y, bounded in z by
// walls made of particle layers). Along a bounded axis the box only documents the domain; particles are binned
// over their actual extent, so moving walls need no box update.
#pragma once

#include <array>
#include <cmath>
#include <string>

#include "gelmech/core/error.hpp"

namespace gelmech::dem {

template <class Real>
struct box {
  std::array<Real, 3> lo{};                        ///< lower corner [D]
  std::array<Real, 3> hi{};                        ///< upper corner [D]
  std::array<bool, 3> periodic{true, true, false};  ///< periodic along x, y, z

  Real length(int d) const noexcept { return hi[d] - lo[d]; }

  void validate(const char* where) const {
    for (int d = 0; d < 3; ++d) {
      const std::string name = std::string("box length along ") + "xyz"[d];
      require_finite(where, "box.lo", lo[d]);
      require_finite(where, "box.hi", hi[d]);
      if (periodic[d]) require_positive(where, name.c_str(), length(d));
    }
  }
};

}  // namespace gelmech::dem
