// dem: the seed law's tangential and rolling springs as oscillators, against their analytic frequencies and decay
// (an oracle outside the law: the lane and scalar forms are otherwise only checked against each other). A pair of
// equal spheres (D = 1.4, m = 1.3, I = 0.4 m R^2) held in contact by the attraction at delta = F0/k_n, with
// k_t != k_n and every coefficient distinct, is set oscillating in one mode at small amplitude (far below the
// Coulomb and rolling caps):
//   tangential: opposite velocities along the tangent. The contact slip u obeys
//     u'' + w (gamma_t m_eff u' + k_t u) = 0 with the inverse mass w = 1/m_i + 1/m_j + a^2/I_i + a^2/I_j,
//     a = R - delta/2 the lever to the contact point (the seed convention's, as LIGGGHTS': slip velocity and
//     torque both use it): w = (2 + 5 a^2/R^2)/m, about 7/m (each spin adds a^2/I ~ 2.5/m; equal spheres spin
//     alike, so the rolling spring stays unloaded);
//   rolling: opposite spins about the tangent, no slip; theta'' = -k_r (1/I_i + 1/I_j) theta with the seed's
//     k_r = k_t (2 R_eff)^2 = k_t R^2: omega_r^2 = 5 k_t/m, undamped (the seed has no rolling damping).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "dem/scenes.hpp"

using namespace gelmech;

namespace {

constexpr double R = 0.7, m = 1.3, k_n = 1.7, k_t = 0.6, F0 = 0.02, gamma_n = 0.8;
constexpr double a = R - 0.5 * F0 / k_n;                  // lever to the contact point at the static overlap
constexpr double w_t = (2 + 5 * (a / R) * (a / R)) / m;  // inverse mass of the tangential mode

struct signal {
  std::vector<double> t, y;
};

/// Runs the pair for `steps` steps of dt and samples y = probe(system) after every step.
template <class Probe>
signal run_pair(double gamma_t, double v0, double w0, double dt, std::size_t steps, Probe probe) {
  using L = contact::seed_law<double>;
  const L::params lp{{k_n}, {F0}, {gamma_n, gamma_t}, {k_t, 20.0}, {50.0}};  // mu, mu_r: caps far away
  dem::particles<double> ps;
  const double d = 2 * R - F0 / k_n;  // at the static overlap
  ps.add(1, {0, 0, 0}, R, m, dem::motion::free, 0, {0, 0, -v0}, {0, w0, 0});
  ps.add(2, {d, 0, 0}, R, m, dem::motion::free, 0, {0, 0, v0}, {0, -w0, 0});
  dem::settings<double> st;
  st.dt = dt;
  st.skin = 0.2;
  dem::system<L> sys(ps, gelmech_test::open_box<double>(), lp, st);
  signal s;
  for (std::size_t k = 1; k <= steps; ++k) {
    sys.step();
    s.t.push_back(double(k) * dt);
    s.y.push_back(probe(sys));
  }
  return s;
}

/// Upward zero crossings, linearly interpolated.
std::vector<double> crossings(const signal& s) {
  std::vector<double> c;
  for (std::size_t k = 1; k < s.y.size(); ++k)
    if (s.y[k - 1] < 0 && s.y[k] >= 0) c.push_back(s.t[k - 1] + (s.t[k] - s.t[k - 1]) * (-s.y[k - 1]) / (s.y[k] - s.y[k - 1]));
  return c;
}

/// Largest |y| between consecutive upward crossings (one per period), at the time of that maximum.
std::vector<std::pair<double, double>> peaks(const signal& s, const std::vector<double>& c) {
  std::vector<std::pair<double, double>> out;
  std::size_t k = 0;
  for (std::size_t p = 0; p + 1 < c.size(); ++p) {
    double best = 0, at = 0;
    for (; k < s.t.size() && s.t[k] < c[p + 1]; ++k)
      if (s.t[k] >= c[p] && std::abs(s.y[k]) > best) best = std::abs(s.y[k]), at = s.t[k];
    out.emplace_back(at, best);
  }
  return out;
}

double mean_period(const std::vector<double>& c) { return (c.back() - c.front()) / double(c.size() - 1); }

}  // namespace

TEST_CASE("dem::pair: the tangential spring rings at sqrt(w k_t - beta^2) and decays at beta = w gamma_t m_eff / 2") {
  const double gamma_t = 0.05, beta = w_t * gamma_t * (m / 2) / 2;
  const double omega_d = std::sqrt(w_t * k_t - beta * beta), period = 2 * M_PI / omega_d;
  const double dt = period / 400;
  // The tangential force on sphere 1 along the slip direction z (the normal is x to within 1e-4 rad).
  const auto s = run_pair(gamma_t, 1e-4, 0.0, dt, static_cast<std::size_t>(12 * period / dt), [](const auto& sys) {
    double fz = 0;
    sys.for_each_contact([&](std::size_t, std::size_t, const auto&, const auto& f, const double*) { fz = f[2]; });
    return fz;
  });
  const auto c = crossings(s);
  REQUIRE(c.size() >= 10);
  // Velocity Verlet's frequency error is (omega dt)^2 / 24 = 1e-5 here; measured 3.9e-4 (the damping's
  // half-step lag and the normal mode's weak coupling); 1e-3 keeps the lever test below distinct.
  const double T = mean_period(c);
  CHECK(std::abs(T / period - 1) <= 1e-3);
  // The lever matters: the full radius R instead of a (w = 7/m) gives a period 0.56 % shorter; no spin at all
  // (w = 2/m) one 1.86 times longer.
  CHECK(std::abs(T - 2 * M_PI / std::sqrt(7 * k_t / m - beta * beta)) > 4e-3 * T);
  CHECK(std::abs(T - 2 * M_PI / std::sqrt(2 * k_t / m - beta * beta)) > 0.5 * T);
  // Decay: ln(peak) against time, least squares over ten periods.
  const auto pk = peaks(s, c);
  REQUIRE(pk.size() >= 8);
  double st = 0, sy = 0, stt = 0, sty = 0;
  for (const auto& [t, y] : pk) {
    st += t, sy += std::log(y), stt += t * t, sty += t * std::log(y);
  }
  const double n = double(pk.size());
  const double slope = (n * sty - st * sy) / (n * stt - st * st);
  CHECK(std::abs(-slope / beta - 1) <= 5e-3);  // measured 8e-4; the full-radius lever would be off by 1.2 %
}

TEST_CASE("dem::pair: the seed's rolling spring k_r = k_t R^2 rings at sqrt(5 k_t/m), undamped") {
  const double omega_r = std::sqrt(5 * k_t / m), period = 2 * M_PI / omega_r;
  const double dt = period / 400;
  // Sphere 1's spin about y; no tangential damping, so nothing but the normal mode (at rest) could take energy.
  const auto s = run_pair(0.0, 0.0, 1e-4, dt, static_cast<std::size_t>(20 * period / dt),
                          [](const auto& sys) { return sys.state().omega[3 * sys.index_of(1) + 1]; });
  const auto c = crossings(s);
  REQUIRE(c.size() >= 18);
  const double T = mean_period(c);
  CHECK(std::abs(T / period - 1) <= 1e-4);  // Verlet's (omega dt)^2 / 24 = 1e-5, measured 1.0e-5
  // LIGGGHTS' lever R_eff = R/2 would give k_r = k_t R^2/4: twice the period.
  CHECK(std::abs(T - 2 * period) > 0.5 * period);
  const auto pk = peaks(s, c);
  REQUIRE(pk.size() >= 16);
  for (const auto& [t, y] : pk) {
    CAPTURE(t);
    CHECK(std::abs(y / 1e-4 - 1) <= 1e-4);  // kept over 20 periods (measured <= 2.1e-7; sampling alone: 3e-5)
  }
}
