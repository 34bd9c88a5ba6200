// The lane form of a contact law (contact/lanes.hpp) against the scalar law: every lane must be the scalar
// result bit for bit (force, both torques, the updated history), over random contacts that stick, slide, reach
// the rolling cap, carry zero or tiny histories, and histories far out of the tangent plane (the square-root
// branch of the rotation). With FMA contraction (-march=native builds) the two forms may round differently; the
// comparison then allows 1e-12 relative.
// Packs of 4 and 8 doubles exceed SSE2's registers: legal, but GCC notes how they would cross an ABI boundary.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "gelmech/contact.hpp"

#if GELMECH_HAS_LANES

namespace {

using namespace gelmech::contact;

template <class Real>
bool same(Real a, Real b) {
#if defined(__FMA__)
  return a == b || std::abs(a - b) <= Real(1e-12) * std::max(std::abs(a), std::abs(b)) ||
         std::abs(a - b) < std::numeric_limits<Real>::min();
#else
  return std::memcmp(&a, &b, sizeof(Real)) == 0;  // bitwise, signed zeros included
#endif
}

template <class Real>
struct sample {
  pair_state<Real> s;
  std::vector<Real> history;
};

// A random contact: n uniform on the sphere, overlap up to 2 % of the radii, spins and velocities such that the
// springs load by up to a few times their caps per step, histories of every kind.
template <class Real, class Law>
sample<Real> random_sample(std::mt19937_64& rng, int kind) {
  std::uniform_real_distribution<double> u(-1, 1), pos(0, 1);
  sample<Real> c;
  auto& s = c.s;
  vec3<double> n;
  do n = vec3<double>(u(rng), u(rng), u(rng)); while (n.squaredNorm() < 1e-2 || n.squaredNorm() > 1);
  n.normalize();
  s.n = n.cast<Real>();
  s.radius_i = Real(0.5 * (0.8 + 0.4 * pos(rng)));
  s.radius_j = Real(0.5 * (0.8 + 0.4 * pos(rng)));
  s.delta = Real(0.02 * pos(rng) * (s.radius_i + s.radius_j));
  s.r = s.radius_i + s.radius_j - s.delta;
  s.rsq = s.r * s.r;
  const Real mi = Real(1 + pos(rng)), mj = Real(1 + pos(rng));
  s.m_eff = mi * mj / (mi + mj);
  s.r_eff = s.radius_i * s.radius_j / (s.radius_i + s.radius_j);
  const double sv = kind == 0 ? 1e-4 : 0.05;
  s.v_rel = vec3<Real>(Real(sv * u(rng)), Real(sv * u(rng)), Real(sv * u(rng)));
  s.omega_i = vec3<Real>(Real(sv * u(rng)), Real(sv * u(rng)), Real(sv * u(rng)));
  s.omega_j = vec3<Real>(Real(sv * u(rng)), Real(sv * u(rng)), Real(sv * u(rng)));
  s.dt = Real(0.05);
  c.history.assign(Law::history_size, Real(0));
  for (std::size_t h = 0; h < Law::history_size; ++h) {
    switch (kind % 5) {
      case 0: c.history[h] = 0; break;                                    // a new contact
      case 1: c.history[h] = Real(1e-3 * u(rng)); break;                  // sticking
      case 2: c.history[h] = Real(0.05 * u(rng)); break;                  // beyond the caps: sliding, rolling
      case 3: c.history[h] = Real(1e-160 * u(rng)); break;                // |h|^2 underflows (double) / 0 (float)
      default: c.history[h] = Real(2e-3 * u(rng)); break;
    }
  }
  if (kind % 5 == 4 && Law::history_size >= 3) {  // a spring far out of the tangent plane: x >= 1e-4
    for (int d = 0; d < 3; ++d) c.history[d] += Real(1e-3) * s.n[d];
  }
  return c;
}

template <class Law, int W>
void check_lanes(const typename Law::params& params, int samples) {
  using Real = typename Law::real;
  using P = lanes::pack<Real, W>;
  const auto coeffs = Law::mix(params);
  std::mt19937_64 rng(12345 + W);
  int compared = 0;
  for (int batch = 0; batch < samples; ++batch) {
    std::array<sample<Real>, W> in;
    for (int l = 0; l < W; ++l) in[l] = random_sample<Real, Law>(rng, (batch * W + l) % 7);
    // scalar reference
    std::array<force_torque<Real>, W> ref;
    std::array<std::vector<Real>, W> ref_hist;
    for (int l = 0; l < W; ++l) {
      ref_hist[l] = in[l].history;
      Law::template apply<true>(coeffs, in[l].s, ref_hist[l].data(), ref[l]);
    }
    // lanes
    std::array<pair_state<Real>, W> states;
    std::array<std::vector<Real>, W> hist;
    Real* hp[W];
    for (int l = 0; l < W; ++l) {
      states[l] = in[l].s;
      hist[l] = in[l].history;
      hist[l].push_back(0);  // no zero-size vector: data() must be usable
      hp[l] = hist[l].data();
    }
    const lane_state<Real, W> s = to_lanes<Real, W>(states.data());
    lane_out<Real, W> out;
    Law::template apply_lanes<W>(coeffs, s, hp, out);
    for (int l = 0; l < W; ++l) {
      for (int d = 0; d < 3; ++d) {
        const lanes::v3<P>* got[3] = {&out.force, &out.torque_i, &out.torque_j};
        const vec3<Real>* want[3] = {&ref[l].force, &ref[l].torque_i, &ref[l].torque_j};
        for (int q = 0; q < 3; ++q) {
          const Real g = d == 0 ? got[q]->x[l] : d == 1 ? got[q]->y[l] : got[q]->z[l];
          if (!same(g, (*want[q])[d])) {
            FAIL_CHECK("lane ", l, " of batch ", batch, " (kind ", (batch * W + l) % 7, ", sliding ", ref[l].sliding,
                       ", rolling ", ref[l].rolling, "): output ", q, " component ", d, " is ", g,
                       ", scalar law ", (*want[q])[d]);
          }
        }
      }
      for (std::size_t h = 0; h < Law::history_size; ++h)
        if (!same(hist[l][h], ref_hist[l][h]))
          FAIL_CHECK("lane ", l, " of batch ", batch, ": history ", h, " is ", hist[l][h], ", scalar law ",
                     ref_hist[l][h]);
      ++compared;
    }
  }
  CHECK(compared == samples * W);
}

template <class Real>
typename seed_law<Real>::params seed_params() {
  typename seed_law<Real>::params p;
  p.normal.k_n = 1;
  p.cohesion.F0 = Real(0.005);
  p.damping.gamma_n = Real(0.6);
  p.tangential = {Real(1), Real(0.5)};
  p.rolling.mu_r = Real(0.5);
  return p;
}

}  // namespace

TEST_CASE("contact::lanes: the seed law's lane form is bitwise the scalar law (double, float, 1, 2, 4, 8 lanes)") {
  static_assert(seed_law<double>::lanes_supported);
  check_lanes<seed_law<double>, 1>(seed_params<double>(), 3000);
  check_lanes<seed_law<double>, 2>(seed_params<double>(), 2000);
  check_lanes<seed_law<double>, 4>(seed_params<double>(), 1000);
  check_lanes<seed_law<double>, 8>(seed_params<double>(), 500);
  check_lanes<seed_law<float>, 4>(seed_params<float>(), 1000);
  check_lanes<seed_law<float>, 8>(seed_params<float>(), 500);
}

TEST_CASE("contact::lanes: the other lane-capable laws (LIGGGHTS' rolling lever, tangential damping, no pieces)") {
  using reff = law<normal::hooke<double>, cohesion::constant<double>, damping::viscous<double>,
                   tangential::cundall_strack<double, seed_reff_rolling_convention>,
                   rolling::epsd2<double, seed_reff_rolling_convention>>;
  static_assert(reff::lanes_supported);
  reff::params pr;
  pr.normal.k_n = 1;
  pr.cohesion.F0 = 0.025;
  pr.damping = {0.6, 0.3};  // tangential damping on: it enters the trial force and the cap rewrite
  pr.tangential = {0.7, 0.3};
  pr.rolling.mu_r = 0.2;
  check_lanes<reff, 4>(pr, 1000);

  using hooke_only = law<normal::hooke<double>>;
  static_assert(hooke_only::lanes_supported && hooke_only::history_size == 0);
  hooke_only::params ph;
  ph.normal.k_n = 2;
  check_lanes<hooke_only, 2>(ph, 500);

  using sliding_only = law<normal::hooke<double>, cohesion::none<double>, damping::none<double>,
                           tangential::cundall_strack<double>>;
  sliding_only::params ps;
  ps.normal.k_n = 1;
  ps.tangential = {2.0 / 7.0, 0.5};
  check_lanes<sliding_only, 4>(ps, 1000);
}

// A user convention: the seed's model with the engines' cap, |F_n^e + F_n^d| (with viscous damping the cap then
// differs from k_n delta on every moving contact: the law's per-lane |.| branch of the lane form).
struct seed_with_engine_cap : seed_convention {
  static constexpr cap_normal_force cap = cap_normal_force::elastic_damping_abs;
  static constexpr const char* name = "seed-with-engine-cap";
};

TEST_CASE("contact::lanes: a user convention with the |F_n^e + F_n^d| cap (the lane form's per-lane |.|)") {
  using capped = law<normal::hooke<double>, cohesion::constant<double>, damping::viscous<double>,
                     tangential::cundall_strack<double, seed_with_engine_cap>,
                     rolling::epsd2<double, seed_with_engine_cap>>;
  static_assert(capped::lanes_supported);
  capped::params pc;
  pc.normal.k_n = 1;
  pc.cohesion.F0 = 0.025;
  pc.damping = {2.0, 0.3};  // strong damping: F_n^e + F_n^d changes sign on fast approaches, so |.| matters
  pc.tangential = {0.7, 0.3};
  pc.rolling.mu_r = 0.2;
  check_lanes<capped, 2>(pc, 1000);
  check_lanes<capped, 4>(pc, 1000);
}

// Compile-time only (a failure stops the build): the engines' conventions keep the scalar path; the DEM tests
// check at run time that their systems evaluate one contact per call (dem::system::lanes_in_use()).
static_assert(!liggghts_law<double>::lanes_supported, "LIGGGHTS' convention has no lane form");
static_assert(!lammps_law<double>::lanes_supported, "LAMMPS' convention has no lane form");

#endif  // GELMECH_HAS_LANES
