// Particles in structure-of-arrays storage: one contiguous array per quantity, vectors stored xyz-interleaved
// (x[3*i + k]), so kernels are plain loops over spans. Solid spheres (I = 0.4 m R^2). Each particle is free
// (integrated), frozen (never moves) or prescribed (moves with its own constant velocity: the seed's wall layers).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gelmech/core/error.hpp"

namespace gelmech::dem {

/// Reorders per-particle values in place: row i (width values) of the first perm.size() rows becomes the old row
/// perm[i]; rows after them are unchanged. perm must be a permutation of 0 .. perm.size() - 1.
template <class Vector>
void permute_rows(Vector& a, const std::vector<std::size_t>& perm, std::size_t width) {
  const Vector old(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(perm.size() * width));
  for (std::size_t i = 0; i < perm.size(); ++i)
    for (std::size_t k = 0; k < width; ++k) a[width * i + k] = old[width * perm[i] + k];
}

/// How a particle moves.
enum class motion : std::uint8_t {
  free = 0,        ///< velocity Verlet with rotation
  frozen = 1,      ///< fixed in place, zero velocity (a static wall particle)
  prescribed = 2,  ///< x += v dt with its velocity held (a moving wall particle); not rotated
};

template <class Real>
struct particles {
  std::vector<std::int64_t> id;     ///< user's id, unique
  std::vector<Real> x;              ///< position [D], 3 per particle (wrapped into periodic boxes on rebuilds)
  std::vector<Real> v;              ///< velocity [D/t]
  std::vector<Real> omega;          ///< angular velocity [1/t]
  std::vector<Real> f;              ///< total force [k_n D] (contacts + external fields + thermostat)
  std::vector<Real> torque;         ///< total torque [k_n D^2]
  std::vector<Real> radius;         ///< [D]
  std::vector<Real> mass;           ///< [m]
  std::vector<motion> mode;         ///< free / frozen / prescribed
  std::vector<std::int32_t> group;  ///< user label (e.g. 0 network, 1 bottom wall, 2 top wall) for tallies
  std::vector<std::int32_t> image;  ///< periodic image counts, 3 per particle: unwrapped = x + image * L
  std::vector<std::int32_t> type;   ///< material: the row of the law's contact::type_table (0 with one material)

  std::size_t size() const noexcept { return id.size(); }

  /// Appends one particle; returns its index. Throws gelmech::invalid_argument for a bad radius, mass or material
  /// type (< 0; the system checks it against its type_table).
  std::size_t add(std::int64_t pid, const std::array<Real, 3>& pos, Real rad, Real m, motion how = motion::free,
                  std::int32_t grp = 0, const std::array<Real, 3>& vel = {}, const std::array<Real, 3>& w = {},
                  std::int32_t material = 0) {
    constexpr const char* where = "gelmech::dem::particles::add";
    require_positive(where, "radius", rad);
    require_positive(where, "mass", m);
    for (int k = 0; k < 3; ++k) {
      require_finite(where, "x", pos[k]);
      require_finite(where, "v", vel[k]);
      require_finite(where, "omega", w[k]);
    }
    if (material < 0) throw_invalid_argument(where, "material", material, "must be >= 0");
    id.push_back(pid);
    for (int k = 0; k < 3; ++k) {
      x.push_back(pos[k]);
      v.push_back(how == motion::frozen ? Real(0) : vel[k]);
      omega.push_back(how == motion::free ? w[k] : Real(0));
      f.push_back(0);
      torque.push_back(0);
      image.push_back(0);
    }
    radius.push_back(rad);
    mass.push_back(m);
    mode.push_back(how);
    group.push_back(grp);
    type.push_back(material);
    return id.size() - 1;
  }

  /// Calls visit(array, width) for every per-particle array (width values per particle): the one list of them,
  /// so reserving, reordering and a new array stay in step.
  template <class Visit>
  void for_each_array(Visit&& visit) {
    visit(id, 1);
    visit(x, 3);
    visit(v, 3);
    visit(omega, 3);
    visit(f, 3);
    visit(torque, 3);
    visit(image, 3);
    visit(radius, 1);
    visit(mass, 1);
    visit(mode, 1);
    visit(group, 1);
    visit(type, 1);
  }

  void reserve(std::size_t n) {
    for_each_array([&](auto& a, std::size_t width) { a.reserve(width * n); });
  }

  /// Reorders the first perm.size() particles, every array alike: the new particle i is the old perm[i]
  /// (permute_rows); the particles after them keep their places.
  void permute(const std::vector<std::size_t>& perm) {
    for_each_array([&](auto& a, std::size_t width) { permute_rows(a, perm, width); });
  }

  /// Unwrapped position component k of particle i.
  template <class Box>
  Real unwrapped(std::size_t i, int k, const Box& b) const noexcept {
    return x[3 * i + k] + Real(image[3 * i + k]) * b.length(k);
  }
};

}  // namespace gelmech::dem
