// Yield by the 0.1 % offset method (seed, RESULTS AND DISCUSSION, Mechanical Properties, Figs. 6-7a: "if we set the
// yield strain by the 0.1 % offset method [14], the yield strains are about 0.0183 and 0.023"): the first point
// where the stress-strain curve, piecewise linear between the data, falls to the elastic line shifted by the offset
// strain, sigma = E (eps - eps_offset) + b.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/analysis/elastic_modulus.hpp"
#include "gelmech/analysis/estimate.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::analysis {

enum class offset_yield_status {
  crossed,         ///< the curve reaches the offset line within the data: yield found
  not_reached,     ///< the curve stays above the offset line up to the last point: no yield within the data
  below_line,      ///< no point lies above the offset line (the data do not start in an elastic region)
};

/// The elastic line to offset: slope E and intercept b, with their (co)variances for the error propagation.
template <class Real>
struct elastic_line {
  Real modulus = 0;              ///< E [stress/strain], > 0 (compression counted positive)
  Real intercept = 0;            ///< b [stress]
  Real var_modulus = 0;          ///< se(E)^2
  Real var_intercept = 0;        ///< se(b)^2
  Real cov_modulus_intercept = 0;
};

/// The elastic line of a modulus measurement.
template <class Real>
elastic_line<Real> line_of(const modulus_result<Real>& m) {
  const auto& f = m.fit;
  return {f.slope, f.intercept, f.se_slope * f.se_slope, f.se_intercept * f.se_intercept, f.cov_slope_intercept};
}

template <class Real>
struct offset_yield_result {
  offset_yield_status status = offset_yield_status::not_reached;
  estimate<Real> strain;   ///< yield strain eps_y (NaN unless crossed); error from (E, b) only, by the delta method
  estimate<Real> stress;   ///< yield stress sigma_y at eps_y (NaN unless crossed)
  std::size_t segment = 0; ///< crossing between points segment and segment + 1 (valid when crossed)
  Real offset = 0;         ///< eps_offset used [-]
  elastic_line<Real> line; ///< the line that was offset
  bool yielded() const noexcept { return status == offset_yield_status::crossed; }
};

/// Offset yield of (strain, stress) against `line` shifted by `offset`. Let g(eps) = sigma(eps) - E (eps - offset) - b
/// with sigma linear between the points. From the first point with g > 0 on, the first segment on which g falls to
/// <= 0 holds the crossing; g is linear there, so the crossing is exact for the piecewise-linear curve.
/// Uncertainty: with the segment's slope m, eps_y = (sigma_i - m eps_i + E offset - b)/(E - m), hence
/// d eps_y/dE = (offset - eps_y)/(E - m), d eps_y/db = -1/(E - m), and d sigma_y = m d eps_y.
template <class Real>
offset_yield_result<Real> offset_yield(const std::vector<Real>& strain, const std::vector<Real>& stress,
                                       const elastic_line<Real>& line, detail::nondeduced<Real> offset = Real(0.001)) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::offset_yield";
  detail::require_same_size(where, "stress", stress, "strain", strain);
  detail::require_min_size(where, "strain", strain, 2, "a segment");
  detail::require_increasing(where, "strain", strain);
  detail::require_all_finite(where, "stress", stress);
  require_positive(where, "modulus", line.modulus);
  require_finite(where, "intercept", line.intercept);
  require_nonnegative(where, "var_modulus", line.var_modulus);
  require_nonnegative(where, "var_intercept", line.var_intercept);
  require_finite(where, "cov_modulus_intercept", line.cov_modulus_intercept);
  require_positive(where, "offset", offset);

  constexpr Real nan = std::numeric_limits<Real>::quiet_NaN();
  offset_yield_result<Real> r;
  r.offset = offset;
  r.line = line;
  r.strain = {nan, nan};
  r.stress = {nan, nan};
  const Real E = line.modulus, b = line.intercept;
  auto g = [&](std::size_t i) { return stress[i] - (E * (strain[i] - offset) + b); };
  std::size_t i = 0;
  while (i < strain.size() && !(g(i) > Real(0))) ++i;
  if (i == strain.size()) {
    r.status = offset_yield_status::below_line;
    return r;
  }
  for (++i; i < strain.size(); ++i) {
    const Real g1 = g(i);
    if (g1 > Real(0)) continue;
    const Real g0 = g(i - 1);  // > 0
    const Real t = g0 / (g0 - g1);  // in (0, 1]
    const Real de = strain[i] - strain[i - 1];
    const Real m = (stress[i] - stress[i - 1]) / de;
    const Real ey = strain[i - 1] + t * de;
    const Real sy = stress[i - 1] + t * (stress[i] - stress[i - 1]);
    const Real dE = (offset - ey) / (E - m), db = Real(-1) / (E - m);  // E - m > 0: g decreases on the segment
    const Real var = dE * dE * line.var_modulus + db * db * line.var_intercept + 2 * dE * db * line.cov_modulus_intercept;
    using std::abs;
    using std::sqrt;
    const Real se = sqrt(std::max(var, Real(0)));
    r.status = offset_yield_status::crossed;
    r.segment = i - 1;
    r.strain = {ey, se};
    r.stress = {sy, abs(m) * se};
    return r;
  }
  r.status = offset_yield_status::not_reached;
  return r;
}

/// Offset yield against the line of a modulus measurement (E, b and their covariance from its fit).
template <class Real>
offset_yield_result<Real> offset_yield(const std::vector<Real>& strain, const std::vector<Real>& stress,
                                       const modulus_result<Real>& modulus, detail::nondeduced<Real> offset = Real(0.001)) {
  return offset_yield(strain, stress, line_of(modulus), offset);
}

}  // namespace gelmech::analysis
