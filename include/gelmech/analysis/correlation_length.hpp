// Correlation length by box counting (seed, RESULTS AND DISCUSSION, Particle arrangement, Fig. 5, after Masschaele
// et al. [13] and Seto et al. [10]: "the particle density was determined in cubical boxes of increasing lengths ...
// the correlation length corresponds to the box size where the ratio of the standard deviation of the local density
// and the global density is 0.5"). Each side l tiles the region with a centred grid of floor(L_d / l) cubes per
// axis; a particle belongs to the cube holding its centre (no splitting of particles that straddle faces); the ratio
// is std/mean of the cube contents.
#pragma once

#include <boost/math/constants/constants.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/analysis/estimate.hpp"
#include "gelmech/analysis/region.hpp"
#include "gelmech/core/error.hpp"
#include "gelmech/dem/particles.hpp"

namespace gelmech::analysis {

/// What a cube's content is: the number of centres (number density) or the summed particle volume (volume fraction).
/// For monodisperse spheres the two give the same ratio; they differ only for polydisperse packings.
enum class density_measure { number, volume };

template <class Real>
struct box_counting_options {
  std::vector<Real> sides;            ///< cube sides [D], any order; empty: default_count sides, log-spaced from
                                      ///< half the mean spacing (V/N)^(1/3) to half the shortest region length
  std::size_t default_count = 40;
  std::size_t min_cubes = 8;          ///< sides giving fewer cubes are left out of the curve
  Real threshold = Real(0.5);         ///< q is where the ratio falls to this value
  bool relative_to_global = false;    ///< ratio = std / (global density l^3) instead of std / mean over the cubes
};

/// One point of the box-counting curve.
template <class Real>
struct box_count {
  Real side = 0;                  ///< l [D]
  std::array<std::size_t, 3> grid{};  ///< cubes per axis
  std::size_t cubes = 0;          ///< M
  Real mean = 0;                  ///< mean content per cube (centres, or volume [D^3])
  Real std_dev = 0;               ///< sample standard deviation over the cubes (M - 1)
  Real ratio = 0;                 ///< std_dev / mean
  Real ratio_global = 0;          ///< std_dev / (global density l^3)
  Real se_log_ratio = 0;          ///< standard error of ln(ratio used), cubes taken as independent samples
};

enum class correlation_status {
  crossed,      ///< the ratio falls through the threshold between two sides: q found
  above_range,  ///< the ratio stays >= threshold up to the largest side: q is larger than the range
  below_range,  ///< the ratio is below the threshold already at the smallest side (and never falls through it)
  no_data,      ///< no side gives min_cubes cubes with particles in them
};

template <class Real>
struct correlation_length_result {
  correlation_status status = correlation_status::no_data;
  estimate<Real> q;              ///< correlation length [D] (NaN unless crossed)
  std::size_t bracket = 0;       ///< q lies between curve[bracket] and curve[bracket + 1]
  std::size_t crossings = 0;     ///< downward crossings of the threshold (> 1: a noisy curve; the first is used)
  Real threshold = 0;
  Real global_density = 0;       ///< total content of the region / its volume [1/D^3 or -]
  std::size_t particles = 0;     ///< particles inside the region
  std::vector<box_count<Real>> curve;
  bool found() const noexcept { return status == correlation_status::crossed; }
};

/// Box counting over centres x (xyz interleaved, as dem::particles::x) with optional weights (empty: 1 each,
/// i.e. number density). Periodic axes are wrapped into the region; centres outside a bounded axis are ignored.
/// q: the first side pair with ratio_k >= threshold > ratio_{k+1}, interpolated linearly on log-log axes (on
/// log-linear axes if ratio_{k+1} = 0). Its error: se(ln q) = se(ln ratio) at q / |d ln ratio / d ln l|, with
/// var(ln s/m) = var(s^2)/(4 s^4) + s^2/(M m^2) - m_3/(M s^2 m), var(s^2) = (m_4 - s^4 (M-3)/(M-1))/M (the
/// large-M moments of the sample mean and variance; cubes of a correlated structure are not independent, so for
/// gels this is a lower bound).
template <class Real>
correlation_length_result<Real> correlation_length(const std::vector<Real>& x, const region<Real>& reg,
                                                   const box_counting_options<Real>& opt = {},
                                                   const std::vector<Real>& weights = {}) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::correlation_length";
  if (x.size() % 3 != 0) throw_invalid_argument(where, "x.size()", x.size(), "must be a multiple of 3 (xyz per particle)");
  const std::size_t np = x.size() / 3;
  if (!weights.empty() && weights.size() != np) {
    const std::string req = "must be 0 or x.size()/3 = " + std::to_string(np);
    throw_invalid_argument(where, "weights.size()", weights.size(), req.c_str());
  }
  reg.validate(where);
  detail::require_all_finite(where, "x", x);
  detail::require_all_nonnegative(where, "weights", weights);
  detail::require_all_positive(where, "sides", opt.sides);
  require_positive(where, "threshold", opt.threshold);
  if (opt.min_cubes < 2) throw_invalid_argument(where, "min_cubes", opt.min_cubes, "must be >= 2 (a standard deviation)");

  using std::floor;
  using std::log;
  using std::sqrt;
  constexpr Real nan = std::numeric_limits<Real>::quiet_NaN();
  // wrap into the region once, drop centres outside bounded axes
  std::vector<Real> p;
  std::vector<Real> w;
  p.reserve(x.size());
  Real total = 0;
  for (std::size_t i = 0; i < np; ++i) {
    std::array<Real, 3> c{};
    bool inside = true;
    for (int d = 0; d < 3; ++d) {
      Real v = x[3 * i + d];
      if (reg.periodic[d]) {
        const Real L = reg.length(d);
        v -= L * floor((v - reg.lo[d]) / L);
        if (v >= reg.hi[d]) v -= L;  // rounding at the upper edge
        if (v < reg.lo[d]) v = reg.lo[d];
      } else if (v < reg.lo[d] || v >= reg.hi[d]) {
        inside = false;
      }
      c[d] = v;
    }
    if (!inside) continue;
    p.insert(p.end(), c.begin(), c.end());
    const Real wi = weights.empty() ? Real(1) : weights[i];
    w.push_back(wi);
    total += wi;
  }
  correlation_length_result<Real> r;
  r.threshold = opt.threshold;
  r.particles = w.size();
  r.global_density = total / reg.volume();
  r.q = {nan, nan};

  std::vector<Real> sides = opt.sides;
  if (sides.empty() && r.particles > 0) {
    const Real lmin = Real(0.5) * std::cbrt(reg.volume() / Real(r.particles));
    const Real lmax = Real(0.5) * std::min({reg.length(0), reg.length(1), reg.length(2)});
    const std::size_t k = std::max<std::size_t>(opt.default_count, 2);
    if (lmax > lmin)
      for (std::size_t j = 0; j < k; ++j)
        sides.push_back(lmin * std::pow(lmax / lmin, Real(j) / Real(k - 1)));
  }
  std::sort(sides.begin(), sides.end());
  sides.erase(std::unique(sides.begin(), sides.end()), sides.end());

  constexpr Real fuzz = 8 * std::numeric_limits<Real>::epsilon();  // L = 3 l must give 3 cubes despite rounding
  std::vector<Real> content;
  for (const Real l : sides) {
    box_count<Real> b;
    b.side = l;
    std::array<Real, 3> origin{};
    std::size_t M = 1;
    for (int d = 0; d < 3; ++d) {
      const Real L = reg.length(d);
      b.grid[d] = static_cast<std::size_t>(floor(L / l * (1 + fuzz)));
      origin[d] = reg.lo[d] + (L - Real(b.grid[d]) * l) / 2;
      M *= b.grid[d];
    }
    if (M < opt.min_cubes) continue;
    b.cubes = M;
    content.assign(M, Real(0));
    for (std::size_t i = 0; i < w.size(); ++i) {
      std::size_t idx[3];
      bool in = true;
      for (int d = 0; d < 3 && in; ++d) {
        const Real u = floor((p[3 * i + d] - origin[d]) / l);
        if (u < Real(0) || u >= Real(b.grid[d])) in = false;
        else idx[d] = static_cast<std::size_t>(u);
      }
      if (in) content[idx[0] + b.grid[0] * (idx[1] + b.grid[1] * idx[2])] += w[i];
    }
    Real m = 0;
    for (const Real c : content) m += c;
    m /= Real(M);
    if (!(m > Real(0))) continue;
    Real c2 = 0, c3 = 0, c4 = 0;
    for (const Real c : content) {
      const Real dv = c - m, d2 = dv * dv;
      c2 += d2;
      c3 += d2 * dv;
      c4 += d2 * d2;
    }
    c2 /= Real(M);
    c3 /= Real(M);
    c4 /= Real(M);
    const Real s2 = c2 * Real(M) / Real(M - 1);
    b.mean = m;
    b.std_dev = sqrt(s2);
    b.ratio = b.std_dev / m;
    b.ratio_global = b.std_dev / (r.global_density * l * l * l);
    if (s2 > Real(0)) {
      const Real var_s2 = std::max(Real(0), (c4 - s2 * s2 * Real(M - 3) / Real(M - 1)) / Real(M));
      Real v = var_s2 / (4 * s2 * s2);
      if (!opt.relative_to_global) v += s2 / (Real(M) * m * m) - c3 / (Real(M) * s2 * m);
      b.se_log_ratio = sqrt(std::max(v, Real(0)));
    } else {
      b.se_log_ratio = 0;
    }
    r.curve.push_back(b);
  }
  if (r.curve.empty()) return r;

  auto ratio = [&](std::size_t k) { return opt.relative_to_global ? r.curve[k].ratio_global : r.curve[k].ratio; };
  const Real thr = opt.threshold;
  bool first = true;
  for (std::size_t k = 0; k + 1 < r.curve.size(); ++k) {
    if (!(ratio(k) >= thr && ratio(k + 1) < thr)) continue;
    ++r.crossings;
    if (!first) continue;
    first = false;
    r.bracket = k;
    const Real l0 = log(r.curve[k].side), l1 = log(r.curve[k + 1].side);
    const Real r0 = ratio(k), r1 = ratio(k + 1);
    const Real se0 = r.curve[k].se_log_ratio, se1 = r.curve[k + 1].se_log_ratio;
    Real t, se_lnq;
    if (r1 > Real(0)) {  // log-log
      const Real slope = (log(r1) - log(r0)) / (l1 - l0);
      t = (log(thr) - log(r0)) / (log(r1) - log(r0));
      se_lnq = ((1 - t) * se0 + t * se1) / std::abs(slope);
    } else {  // ratio 0 (a perfectly uniform tiling): linear in the ratio
      const Real slope = (r1 - r0) / (l1 - l0);
      t = (r0 - thr) / (r0 - r1);
      se_lnq = thr * se0 / std::abs(slope);
    }
    const Real lq = l0 + t * (l1 - l0);
    using std::exp;
    r.q = {exp(lq), exp(lq) * se_lnq};
  }
  if (r.crossings > 0) {
    r.status = correlation_status::crossed;
  } else {
    bool all_above = true;
    for (std::size_t k = 0; k < r.curve.size(); ++k) all_above = all_above && ratio(k) >= thr;
    r.status = all_above ? correlation_status::above_range : correlation_status::below_range;
  }
  return r;
}

/// Box counting over the free particles of `ps` (wall layers excluded), by number or by particle volume.
template <class Real>
correlation_length_result<Real> correlation_length(const dem::particles<Real>& ps, const region<Real>& reg,
                                                   const box_counting_options<Real>& opt = {},
                                                   density_measure measure = density_measure::number) {
  std::vector<Real> x, w;
  x.reserve(ps.x.size());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.mode[i] != dem::motion::free) continue;
    for (int d = 0; d < 3; ++d) x.push_back(ps.x[3 * i + d]);
    if (measure == density_measure::volume) {
      const Real R = ps.radius[i];
      w.push_back(Real(4) / Real(3) * boost::math::constants::pi<Real>() * R * R * R);
    }
  }
  return correlation_length(x, reg, opt, w);
}

}  // namespace gelmech::analysis
