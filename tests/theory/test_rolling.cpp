// theory: rolling resistance, Eq. (16) with Eq. (1)-(4). The torque criterion is evaluated literally
// (M^r = k_r delta_theta against mu_r (D/2) F_N) and compared with the library's reduction to Eq. (15).
#include <doctest/doctest.h>

#include <cmath>

#include "gelmech/theory/rolling.hpp"
#include "gelmech/theory/sliding_band.hpp"
#include "support.hpp"

using namespace gelmech::theory;
using theory_test::message_of;
using theory_test::ulps;

namespace {
// Eq. (1)-(4), (16) literally, in long double: does the contact at theta roll at strain e_o?
// delta_theta = s / (D/2) (the seed: s = (D/2) delta_theta), k_r delta_theta > mu_r (D/2) (k_n delta + F0).
bool rolls_literally(long double k_n, long double k_r, long double mu_r, long double F0, long double D, long double e_o,
                     long double theta) {
  const long double R = D / 2;
  const long double delta = R * e_o * std::cos(theta) * std::cos(theta);
  const long double s = R * e_o * std::sin(theta) * std::cos(theta);
  const long double dtheta = s / R;
  return k_r * dtheta > mu_r * R * (k_n * delta + F0);
}
}  // namespace

TEST_CASE_TEMPLATE("theory::rolling: Eq. (16) critical angle equals T_r D / (2 k_r)", T, float, double, long double) {
  const contact_params<T> c = particle_contact(T(1), T(1), T(0.5), T(0.005), T(1));
  const rolling_params<T> r{T(0.5), T(1)};
  const T k_r = rolling_stiffness(c, r);
  CHECK(ulps(k_r, 0.25L) <= 1);  // Eq. (3): k_t D^2 / 4
  for (T delta : {T(0), T(1e-4), T(3e-3)}) {
    const long double T_r = 0.5L * (1.0L * delta + (long double)T(0.005));
    CHECK(ulps(rolling_critical_angle(c, r, delta), T_r * 1.0L / (2 * (long double)k_r)) <= 4);  // 4-5 roundings
  }
}

// The rolling band from rolling_as_sliding is where the literal torque criterion holds, for k_r != k_t D^2/4 and
// mu_r != mu too (angles within 1e-3 of the band width of an edge are skipped: they are the edges' own business).
TEST_CASE_TEMPLATE("theory::rolling: the rolling band is where k_r delta_theta > mu_r (D/2) F_N", T, float, double,
                   long double) {
  const T D = T(1);
  for (T kr_ratio : {T(0.25), T(1), T(3)}) {
    for (T mu_r : {T(0.1), T(0.5), T(2)}) {
      const contact_params<T> c = particle_contact(T(1), T(0.8), T(0.5), T(0.005), D);
      const rolling_params<T> r{mu_r, kr_ratio};
      const T ecr = rolling_critical_strain(c, r);
      for (T factor : {T(0.9), T(1.2), T(5)}) {
        const T e_o = factor * ecr;
        const sliding_band<T> b = sliding_band_at(rolling_as_sliding(c, r), e_o);
        CHECK(b.sliding == (factor > T(1)));
        for (int i = 1; i < 200; ++i) {
          const T theta = T(i) * detail::half_pi<T>() / T(200);
          if (b.sliding && (std::abs(theta - b.theta_lo) < T(1e-3) * b.width ||
                            std::abs(theta - b.theta_hi) < T(1e-3) * b.width))
            continue;
          CHECK(rolls_literally(c.k_n, rolling_stiffness(c, r), mu_r, c.F0, D, e_o, theta) == b.contains(theta));
        }
      }
    }
  }
}

TEST_CASE_TEMPLATE("theory::rolling: mu_r = mu and k_r = k_t D^2/4 roll and slide together", T, float, double,
                   long double) {
  const contact_params<T> c = particle_contact(T(1), T(1), T(0.5), T(0.005), T(1));
  CHECK(rolling_critical_strain(c, rolling_params<T>{T(0.5), T(1)}) == critical_strain(c));
  const yield_onset<T> y = network_yield_strain(c, rolling_params<T>{T(0.5), T(1)}, 2);
  CHECK_FALSE(y.by_rolling);
  CHECK(y.strain == critical_strain(c));
  // with weaker rolling friction the network yields by rolling first; m = 1 ignores the rolling spring
  const yield_onset<T> y2 = network_yield_strain(c, rolling_params<T>{T(0.2), T(1)}, 2);
  CHECK(y2.by_rolling);
  CHECK(y2.strain < critical_strain(c));
  CHECK(y2.strain == y2.rolling_strain);
  const yield_onset<T> y1 = network_yield_strain(c, rolling_params<T>{T(0.2), T(1)}, 1);
  CHECK_FALSE(y1.by_rolling);
  CHECK(y1.strain == critical_strain(c));
  CHECK(std::isinf(y1.rolling_strain));
}

TEST_CASE("theory::rolling: invalid input names function, parameter and value") {
  const contact_params<double> c{1, 1, 0.5, 0.005, 0.5};
  CHECK(message_of([&] { rolling_critical_strain(c, rolling_params<double>{-0.1, 1}); }) ==
        "gelmech::theory::rolling_as_sliding: mu_r = -0.1 must be finite and >= 0");
  CHECK(message_of([&] { rolling_stiffness(c, rolling_params<double>{0.5, 0}); }) ==
        "gelmech::theory::rolling_stiffness: kr_ratio = 0 must be finite and > 0");
  CHECK(message_of([&] { network_yield_strain(c, rolling_params<double>{0.5, 1}, 3); }) ==
        "gelmech::theory::network_yield_strain: m = 3 must be 1 (sliding only) or 2 (rolling and sliding)");
  CHECK(message_of([&] { rolling_critical_angle(c, rolling_params<double>{0.5, 1}, -1e-3); }) ==
        "gelmech::theory::rolling_critical_angle: delta = -0.001 must be finite and >= 0");
}
