// analysis: structure - the contact-number histogram (by hand), box counting of Poisson points (q = (4/rho)^(1/3),
// with the scatter over realisations checked against the reported error), a deterministic Vicsek fractal
// (d_f = ln 7/ln 3) packed into space-filling lattices of flocs at several phi, and the fractal-dimension fit.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "gelmech/analysis.hpp"
#include "support.hpp"

using namespace gelmech;
using namespace gelmech::analysis;
using analysis_test::message_of;

TEST_CASE_TEMPLATE("analysis::contact_number_distribution: hand-built list", T, float, double) {
  const std::vector<int> z{0, 1, 1, 2, 3, 3, 3, 4, 6, 5};
  std::vector<bool> counted(10, true);
  counted[9] = false;  // a wall particle
  const auto h = contact_number_distribution<T>(z, counted);
  // counted z: 0 1 1 2 3 3 3 4 6: n = 9, sum 23, sum z^2 = 85, SS = 85 - 23^2/9 = 236/9
  CHECK(h.n == 9);
  CHECK(h.counts == std::vector<std::size_t>{1, 2, 1, 3, 1, 0, 1});
  CHECK(h.fraction[3] == doctest::Approx(3.0 / 9));
  CHECK(h.mean.value == doctest::Approx(23.0 / 9));
  CHECK(h.std_dev == doctest::Approx(std::sqrt(236.0 / 9 / 8)));
  CHECK(h.mean.std_error == doctest::Approx(std::sqrt(236.0 / 9 / 8) / 3));
  T total = 0;
  for (const T f : h.fraction) total += f;
  CHECK(total == doctest::Approx(1));
  // without the isolated particle: n = 8, mean 23/8, SS = 85 - 23^2/8 = 151/8
  const auto g = contact_number_distribution<T>(z, counted, false);
  CHECK(g.n == 8);
  CHECK(g.counts[0] == 0);
  CHECK(g.mean.value == doctest::Approx(23.0 / 8));
  CHECK(g.std_dev == doctest::Approx(std::sqrt(151.0 / 8 / 7)));
  // from dem::particles: the free ones are counted
  dem::particles<T> ps;
  for (std::int64_t i = 0; i < 10; ++i)
    ps.add(i + 1, {T(i), 0, 0}, T(0.5), T(1), i == 9 ? dem::motion::frozen : dem::motion::free);
  CHECK(contact_number_distribution(ps, z).counts == h.counts);
  CHECK(message_of([&] { contact_number_distribution<T>(std::vector<int>{1, -1}); }) ==
        "gelmech::analysis::contact_number_distribution: z[1] = -1 must be >= 0");
  CHECK(std::isnan(contact_number_distribution<T>(std::vector<int>{}).mean.value));
}

namespace {

std::vector<double> poisson_points(double rho, double L, double H, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::poisson_distribution<long> count(rho * L * L * H);
  std::uniform_real_distribution<double> u(0, 1);
  const long n = count(g);
  std::vector<double> x;
  for (long i = 0; i < n; ++i) {
    x.push_back(L * u(g));
    x.push_back(L * u(g));
    x.push_back(H * u(g));
  }
  return x;
}

}  // namespace

TEST_CASE("analysis::correlation_length: Poisson points, q = (4/rho)^(1/3), scatter = reported error") {
  // Poisson counts in a cube of side l: variance = mean = rho l^3, so std/mean = (rho l^3)^(-1/2) = 0.5 at
  // l^3 = 4/rho. rho = 0.5 in 20 x 20 x 30: q = 2, 1500 cubes there, se(ln q) ~ 0.5/sqrt(1500) = 1.3 %.
  // Checks over 40 realisations: each within 5 se; the mean of ln(q/q_exact) within 4 sd/sqrt(40) (the O(1/M)
  // bias of a ratio of sample moments is ~1e-3, far below); the sd of ln q within 40 % of the mean reported se
  // (the sd of 40 samples scatters by 11 %; the reported se ignores the correlation of neighbouring sides,
  // measured ratio 0.92)
  const double rho = 0.5, L = 20, H = 30, qe = std::cbrt(4 / rho);
  region<double> reg{{0, 0, 0}, {L, L, H}, {true, true, false}};
  const int reps = 40;
  double s1 = 0, s2 = 0, se = 0;
  for (int r = 0; r < reps; ++r) {
    const auto res = correlation_length(poisson_points(rho, L, H, 1000 + r), reg);
    REQUIRE(res.found());
    const double d = std::log(res.q.value / qe), e = res.q.std_error / res.q.value;
    CHECK(std::abs(d) <= 5 * e);
    s1 += d;
    s2 += d * d;
    se += e;
    // the bracketing points straddle the threshold
    CHECK(res.curve[res.bracket].ratio >= 0.5);
    CHECK(res.curve[res.bracket + 1].ratio < 0.5);
  }
  const double mean = s1 / reps, sd = std::sqrt(s2 / reps - mean * mean);
  MESSAGE("ln(q/q_exact): mean " << mean << ", sd " << sd << ", mean reported se " << se / reps);
  CHECK(std::abs(mean) <= 4 * sd / std::sqrt(double(reps)));
  CHECK(sd / (se / reps) == doctest::Approx(1).epsilon(0.4));
}

TEST_CASE("analysis::correlation_length: curve points, wrapping, statuses, input checks") {
  const double L = 20, H = 30;
  const auto x = poisson_points(0.5, L, H, 5);
  region<double> reg{{0, 0, 0}, {L, L, H}, {true, true, false}};
  box_counting_options<double> o;
  o.sides = {4.0, 2.0, 1.0};  // any order
  const auto r = correlation_length(x, reg, o);
  REQUIRE(r.curve.size() == 3);
  CHECK(r.curve[0].side == 1);
  CHECK(r.curve[2].grid == std::array<std::size_t, 3>{5, 5, 7});  // floor(20/4), floor(30/4)
  CHECK(r.curve[2].cubes == 175);
  CHECK(r.particles == x.size() / 3);
  CHECK(r.global_density == doctest::Approx(double(x.size() / 3) / (L * L * H)));
  // mean content at l = 1: all 12000 unit cubes tile the region exactly
  CHECK(r.curve[0].mean == doctest::Approx(double(x.size() / 3) / 12000));
  // periodic axes are wrapped: shifting x by whole box lengths changes nothing
  auto y = x;
  for (std::size_t i = 0; i < y.size(); i += 3) {
    y[i] += 3 * L;
    y[i + 1] -= L;
  }
  const auto s = correlation_length(y, reg, o);
  for (std::size_t k = 0; k < 3; ++k) CHECK(s.curve[k].std_dev == r.curve[k].std_dev);
  // centres outside the bounded axis are ignored
  auto z = x;
  z.insert(z.end(), {1.0, 1.0, -0.5, 1.0, 1.0, H + 0.5});
  CHECK(correlation_length(z, reg, o).particles == r.particles);
  // above the range: only small sides, the ratio stays > 0.5
  o.sides = {0.5, 0.8, 1.0};
  CHECK(correlation_length(x, reg, o).status == correlation_status::above_range);
  // a simple-cubic lattice tiled by aligned cubes: every cube holds the same number, ratio 0 < 0.5 from the start
  std::vector<double> lat;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) lat.insert(lat.end(), {i + 0.5, j + 0.5, k + 0.5});
  region<double> cube{{0, 0, 0}, {10, 10, 10}, {true, true, false}};
  o.sides = {1.0, 2.0, 5.0};
  const auto c = correlation_length(lat, cube, o);
  CHECK(c.status == correlation_status::below_range);
  CHECK(c.curve[0].ratio == 0);
  // volume weighting: for equal spheres the ratio is the same
  const std::vector<double> w(x.size() / 3, 0.5236);
  o.sides = {1.0, 2.0, 4.0};
  const auto v = correlation_length(x, reg, o, w);
  CHECK(v.curve[1].ratio == doctest::Approx(correlation_length(x, reg, o).curve[1].ratio));
  CHECK(message_of([&] { correlation_length(std::vector<double>{1, 2}, reg); }).find("x.size() = 2") != std::string::npos);
  o.sides = {1.0, -2.0};
  CHECK(message_of([&] { correlation_length(x, reg, o); }).find("sides[1] = -2") != std::string::npos);
  region<double> flat{{0, 0, 0}, {L, L, 0}, {true, true, false}};
  CHECK(message_of([&] { correlation_length(x, flat); }).find("region length along z = 0") != std::string::npos);
}

namespace {

// Sites of a level-k Vicsek fractal in {0, ..., 3^k - 1}^3: of each 3 x 3 x 3 block keep the centre and the six
// face centres (sub-cubes with at least two coordinates equal to 1): 7 of 27, d_f = ln 7 / ln 3.
std::vector<std::array<int, 3>> vicsek(int k) {
  std::vector<std::array<int, 3>> s{{0, 0, 0}};
  for (int l = 0; l < k; ++l) {
    std::vector<std::array<int, 3>> next;
    for (const auto& p : s)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          for (int c = 0; c < 3; ++c)
            if ((a == 1) + (b == 1) + (c == 1) >= 2) next.push_back({3 * p[0] + a, 3 * p[1] + b, 3 * p[2] + c});
    s.swap(next);
  }
  return s;
}

}  // namespace

TEST_CASE("analysis::correlation_length and fractal_dimension: Vicsek flocs packed at several phi give d_f") {
  // Unit spheres on the sites of a level-k Vicsek floc (size xi = 3^k), flocs on a 3 x 3 x 3 periodic lattice:
  // phi = (pi/6) (7/27)^k. q/xi tends to a constant as k grows (the particle scale vanishes relative to xi), so
  // q ~ xi ~ phi^(-1/(3 - d_f)). Sides are fractions of xi (41 per decade-fraction, 0.1 xi ... xi), so each level
  // sees the same cube grid in units of xi. Measured: q/xi = 0.624, 0.617, 0.614 for k = 3, 4, 5 (its remaining
  // drift, ~0.4 per level, is the finite-k bias), d_f = 1.762 against ln 7/ln 3 = 1.7712.
  // Tolerance 0.03 on d_f: three times that bias. (k = 2 is not yet self-similar: q/xi = 0.75; a 2 x 2 x 2
  // lattice of flocs aliases with the cube grid and crosses 0.5 twice - see docs/analysis.md.)
  std::vector<double> phis, qs, ratios;
  const int nf = 3;
  for (int k = 3; k <= 5; ++k) {
    const auto s = vicsek(k);
    int xi = 1;
    for (int l = 0; l < k; ++l) xi *= 3;
    std::vector<double> x;
    x.reserve(s.size() * nf * nf * nf * 3);
    for (int fx = 0; fx < nf; ++fx)
      for (int fy = 0; fy < nf; ++fy)
        for (int fz = 0; fz < nf; ++fz)
          for (const auto& p : s)
            x.insert(x.end(), {fx * xi + p[0] + 0.5, fy * xi + p[1] + 0.5, fz * xi + p[2] + 0.5});
    const double Lb = nf * xi;
    region<double> reg{{0, 0, 0}, {Lb, Lb, Lb}, {true, true, false}};
    box_counting_options<double> o;
    for (int j = 0; j <= 40; ++j) o.sides.push_back(xi * std::pow(10.0, -1.0 + j / 40.0));
    const auto r = correlation_length(x, reg, o);
    REQUIRE(r.found());
    CHECK(r.crossings == 1);
    const double phi = double(s.size()) * 3.14159265358979 / 6 / (double(xi) * xi * xi);
    phis.push_back(phi);
    qs.push_back(r.q.value);
    ratios.push_back(r.q.value / xi);
  }
  MESSAGE("q/xi = " << ratios[0] << ", " << ratios[1] << ", " << ratios[2]);
  CHECK(ratios[2] == doctest::Approx(ratios[0]).epsilon(0.03));
  const auto f = fractal_dimension(phis, qs);
  REQUIRE(f.valid);
  MESSAGE("d_f = " << f.d_f.value << " +- " << f.d_f.std_error);
  CHECK(std::abs(f.d_f.value - std::log(7.0) / std::log(3.0)) <= 0.03);
  CHECK(f.d_f_ci.contains(f.d_f.value));
}

TEST_CASE_TEMPLATE("analysis::fractal_dimension: exact power law, interval mapping, invalid cases", T, float, double) {
  // the seed's q ~ phi^(-1.55): d_f = 3 - 1/1.55 = 2.3548 (the seed quotes "2.3")
  std::vector<T> phi, q;
  for (int i = 0; i < 6; ++i) {
    phi.push_back(T(0.1) + T(0.05) * T(i));
    q.push_back(T(2) * std::pow(phi.back(), T(-1.55)));
  }
  const auto f = fractal_dimension(phi, q);
  REQUIRE(f.valid);
  // log-space fit of rounded data: ~10 ulps (observed); 256 ulps relative
  CHECK(analysis_test::close_ulps(f.s.value, 1.55L, 256));
  CHECK(analysis_test::close_ulps(f.d_f.value, 3 - 1 / 1.55L, 256));
  CHECK(f.law.quantity == "q");
  // noisy: the interval of d_f is that of b mapped through d + 1/b
  q[2] *= T(1.05);
  q[4] *= T(0.96);
  const auto g = fractal_dimension(phi, q, T(3), T(0.9));
  CHECK(g.d_f_ci.lo == doctest::Approx(3 + 1 / g.law.exponent_ci.hi));
  CHECK(g.d_f_ci.hi == doctest::Approx(3 + 1 / g.law.exponent_ci.lo));
  CHECK(g.d_f_ci.contains(g.d_f.value));
  CHECK(g.d_f.std_error == doctest::Approx(g.s.std_error / (g.s.value * g.s.value)));
  // q growing with phi: no fractal dimension
  std::vector<T> up(q.rbegin(), q.rend());
  CHECK(!fractal_dimension(phi, up).valid);
  CHECK(std::isnan(fractal_dimension(phi, up).d_f.value));
}
