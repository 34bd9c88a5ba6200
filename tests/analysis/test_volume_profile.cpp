// analysis: the volume-fraction profile - each sphere's slab volumes against the spherical-cap closed form
// (V_cap(h) = pi h^2 (3R - h) / 3, an independent route to the same volume), a profile of random polydisperse
// spheres that integrates to their volume, a lattice of layers whose bins hold one layer each, and bad input.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "gelmech/analysis.hpp"
#include "support.hpp"

using namespace gelmech::analysis;
using analysis_test::message_of;

namespace {

constexpr long double pi_l = 3.14159265358979323846264338327950288L;

// The volume of a sphere (centre c, radius R) below the plane t, by the cap formula in long double.
long double below(long double c, long double R, long double t) {
  const long double h = std::clamp(t - (c - R), 0.0L, 2 * R);
  return pi_l * h * h * (3 * R - h) / 3;
}

}  // namespace

TEST_CASE_TEMPLATE("analysis::sphere_slab_volume: equals the difference of two caps", T, float, double) {
  const T tol = T(16) * std::numeric_limits<T>::epsilon();
  for (T c : {T(0.37), T(-1.2), T(2.5)})
    for (T R : {T(0.5), T(0.8)})
      for (T a = T(-2.5); a < T(3); a += T(0.35))
        for (T w : {T(1e-3), T(0.2), T(0.7), T(2), T(5)}) {
          const T b = a + w;
          const long double ref = below(c, R, b) - below(c, R, a);
          const long double got = sphere_slab_volume(c, R, a, b);
          const long double scale = 4 * pi_l * R * R * R / 3;
          CAPTURE(c);
          CAPTURE(a);
          CAPTURE(w);
          CHECK(std::abs(got - ref) <= tol * scale);
        }
  CHECK(sphere_slab_volume(T(0), T(1), T(2), T(3)) == T(0));  // apart
  CHECK(sphere_slab_volume(T(0), T(1), T(0.5), T(0.5)) == T(0));  // an empty slab
}

TEST_CASE("analysis::volume_fraction_profile: random polydisperse spheres integrate to their volume") {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(0, 10), uz(-3, 25), ur(0.3, 0.9);
  const std::size_t n = 500;
  std::vector<double> x(3 * n), r(n);
  long double inside = 0;  // the volume between the planes 0 and 20, by caps
  for (std::size_t i = 0; i < n; ++i) {
    x[3 * i] = ux(rng);
    x[3 * i + 1] = ux(rng);
    x[3 * i + 2] = uz(rng);
    r[i] = ur(rng);
    inside += below(x[3 * i + 2], r[i], 20) - below(x[3 * i + 2], r[i], 0);
  }
  for (std::size_t bins : {1u, 7u, 40u, 333u}) {
    CAPTURE(bins);
    const auto p = volume_fraction_profile(x, r, 0.0, 20.0, bins, 100.0);
    REQUIRE(p.phi.size() == bins);
    REQUIRE(p.edges.size() == bins + 1);
    CHECK(p.edges.front() == 0.0);
    CHECK(p.edges.back() == 20.0);
    long double sum = 0;
    for (std::size_t k = 0; k < bins; ++k) sum += (long double)p.phi[k] * 100 * (p.edges[k + 1] - p.edges[k]);
    CHECK(std::abs(sum - inside) <= 1e-12L * inside);
    CHECK(std::abs((long double)p.volume - inside) <= 1e-12L * inside);
  }
  // along x: the same spheres in 10 bins of [0, 10] with cross-section 10 x 28 (radius vectors and the axis used)
  const auto px = volume_fraction_profile(x, r, 0.0, 10.0, 10, 280.0, 0);
  long double all = 0, ref = 0;
  for (std::size_t i = 0; i < n; ++i) ref += below(x[3 * i], r[i], 10) - below(x[3 * i], r[i], 0);
  for (double v : px.phi) all += (long double)v * 280;
  CHECK(std::abs(all - ref) <= 1e-12L * ref);
}

TEST_CASE("analysis::volume_fraction_profile: a lattice of layers, one per bin") {
  // 5 layers of 4 x 4 unit spheres (D = 1) at z = 0.5, 1.5, ... in a 4 x 4 box: each bin of width 1 holds one layer,
  // phi = 16 (pi/6) / 16 = pi/6; bins of width 2.5 average the layers they cut.
  std::vector<double> x;
  for (int l = 0; l < 5; ++l)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) x.insert(x.end(), {i + 0.5, j + 0.5, l + 0.5});
  const auto p = volume_fraction_profile(x, {0.5}, 0.0, 5.0, 5, 16.0);
  for (double v : p.phi) CHECK(v == doctest::Approx(double(pi_l / 6)).epsilon(1e-14));
  const auto q = volume_fraction_profile(x, {0.5}, 0.0, 5.0, 2, 16.0);
  for (double v : q.phi) CHECK(v == doctest::Approx(double(pi_l / 6)).epsilon(1e-14));
  // half of the bottom layer below the range: the first bin holds half a layer
  const auto h = volume_fraction_profile(x, {0.5}, 0.5, 5.5, 5, 16.0);
  CHECK(h.phi[0] == doctest::Approx(double(pi_l / 6)).epsilon(1e-14));  // upper half of layer 0 + lower half of layer 1
  CHECK(h.phi[4] == doctest::Approx(double(pi_l / 12)).epsilon(1e-14));  // the upper half of layer 4 only
}

TEST_CASE("analysis::volume_fraction_profile: bad input is named") {
  const std::vector<double> x{1, 1, 1, 2, 2, 2};
  CHECK(message_of([&] { volume_fraction_profile(x, {0.5}, 0.0, 1.0, 0, 1.0); }).find("bins = 0") != std::string::npos);
  CHECK(message_of([&] { volume_fraction_profile(x, {0.5}, 1.0, 1.0, 3, 1.0); }).find("hi = 1 must be > lo = 1") !=
        std::string::npos);
  CHECK(message_of([&] { volume_fraction_profile(x, {0.5}, 0.0, 1.0, 3, 0.0); }).find("area = 0") != std::string::npos);
  CHECK(message_of([&] { volume_fraction_profile(x, {0.5, 0.5, 0.5}, 0.0, 1.0, 3, 1.0); })
            .find("radius.size() = 3 must be 1 or the number of spheres, 2") != std::string::npos);
  CHECK(message_of([&] { volume_fraction_profile(x, {0.5, -1.0}, 0.0, 1.0, 3, 1.0); }).find("radius[1] = -1") !=
        std::string::npos);
  CHECK(message_of([&] { volume_fraction_profile(x, {0.5}, 0.0, 1.0, 3, 1.0, 3); }).find("axis = 3") !=
        std::string::npos);
  auto bad = x;
  bad[5] = std::numeric_limits<double>::infinity();
  CHECK(message_of([&] { volume_fraction_profile(bad, {0.5}, 0.0, 1.0, 3, 1.0); }).find("x[5]") != std::string::npos);
}
