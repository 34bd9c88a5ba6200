// Yield from the decompression test (seed, SIMULATION PROCEDURE: "the network is decompressed by moving the walls
// outward in a stepwise manner to ensure that all the strain is recovered. The critical value beyond which the
// entire strain is not recovered is the yield strain and the corresponding stress is the yield stress"): from the
// residual strains of cycles of increasing amplitude, or from the unloading branches themselves.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/analysis/estimate.hpp"
#include "gelmech/analysis/residual_strain.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::analysis {

/// An amplitude eps_a counts as fully recovered when |residual strain| <= max(abs_tol, rel_tol eps_a).
template <class Real>
struct recovery_options {
  Real rel_tol = Real(0.01);  ///< allowed unrecovered part as a fraction of the amplitude [-]
  Real abs_tol = 0;           ///< allowed residual strain regardless of the amplitude [-] (e.g. the relaxation noise)
};

template <class Real>
struct decompression_yield_result {
  bool yielded = false;        ///< some amplitude was not fully recovered
  bool any_recovered = false;  ///< the smallest amplitude was fully recovered
  std::size_t last_recovered = 0;     ///< index of the yield amplitude (valid when any_recovered)
  std::size_t first_unrecovered = 0;  ///< index of the first amplitude not recovered (valid when yielded)
  Real yield_strain = 0;   ///< the largest amplitude fully recovered before the first that is not (NaN if none)
  Real yield_stress = 0;   ///< the stress at yield_strain (NaN if none or no stresses were given)
  interval<Real> strain_bracket;  ///< [yield_strain, first unrecovered amplitude]: the yield strain lies inside
  interval<Real> stress_bracket;  ///< the stresses at the two ends (NaN without stresses)
  std::vector<Real> amplitudes;          ///< the amplitudes, as given or read from the branches
  std::vector<Real> residual_strains;    ///< the residual strains, as given or measured on the branches
  std::vector<Real> recovered_fraction;  ///< 1 - residual/amplitude, per amplitude
  std::vector<bool> recovered;           ///< the criterion, per amplitude
  std::vector<bool> extrapolated;        ///< per branch: its residual was extrapolated (empty without branches)
};

/// Yield from compression-decompression cycles of increasing amplitude. amplitudes (strain, > 0, strictly
/// increasing), residual_strains (strain left after unloading, finite) and optional stresses (the stress reached
/// at each amplitude; empty: none). The yield amplitude is the last of the initial run of recovered amplitudes:
/// an amplitude recovered again after a failure is not counted (the network has already deformed plastically).
/// If every amplitude is recovered, yielded = false and yield_strain is the largest amplitude (a lower bound;
/// strain_bracket.hi = +inf). If the first is not, yield_strain = NaN and strain_bracket = [0, amplitudes[0]].
template <class Real>
decompression_yield_result<Real> decompression_yield(const std::vector<Real>& amplitudes,
                                                     const std::vector<Real>& residual_strains,
                                                     const std::vector<Real>& stresses = {},
                                                     const recovery_options<Real>& opt = {}) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::decompression_yield";
  detail::require_min_size(where, "amplitudes", amplitudes, 1, "at least one cycle");
  detail::require_same_size(where, "residual_strains", residual_strains, "amplitudes", amplitudes);
  if (!stresses.empty()) detail::require_same_size(where, "stresses", stresses, "amplitudes", amplitudes);
  detail::require_increasing(where, "amplitudes", amplitudes);
  detail::require_all_positive(where, "amplitudes", amplitudes);
  detail::require_all_finite(where, "residual_strains", residual_strains);
  detail::require_all_finite(where, "stresses", stresses);
  require_nonnegative(where, "rel_tol", opt.rel_tol);
  require_nonnegative(where, "abs_tol", opt.abs_tol);

  using std::abs;
  constexpr Real nan = std::numeric_limits<Real>::quiet_NaN();
  constexpr Real inf = std::numeric_limits<Real>::infinity();
  const std::size_t n = amplitudes.size();
  decompression_yield_result<Real> r;
  r.amplitudes = amplitudes;
  r.residual_strains = residual_strains;
  r.recovered_fraction.resize(n);
  r.recovered.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    r.recovered_fraction[i] = Real(1) - residual_strains[i] / amplitudes[i];
    r.recovered[i] = abs(residual_strains[i]) <= std::max(opt.abs_tol, opt.rel_tol * amplitudes[i]);
  }
  std::size_t k = 0;
  while (k < n && r.recovered[k]) ++k;  // k = first not recovered (n: none)
  auto stress_at = [&](std::size_t i) { return stresses.empty() ? nan : stresses[i]; };
  r.yielded = k < n;
  r.any_recovered = k > 0;
  r.first_unrecovered = r.yielded ? k : n;
  r.last_recovered = r.any_recovered ? k - 1 : 0;
  r.yield_strain = r.any_recovered ? amplitudes[k - 1] : nan;
  r.yield_stress = r.any_recovered ? stress_at(k - 1) : nan;
  r.strain_bracket = {r.any_recovered ? amplitudes[k - 1] : Real(0), r.yielded ? amplitudes[k] : inf};
  r.stress_bracket = {r.any_recovered ? stress_at(k - 1) : (stresses.empty() ? nan : Real(0)),
                      r.yielded ? stress_at(k) : (stresses.empty() ? nan : inf)};
  return r;
}

/// The same from recovered fractions f (residual strain = (1 - f) amplitude).
template <class Real>
decompression_yield_result<Real> decompression_yield_from_fractions(const std::vector<Real>& amplitudes,
                                                                    const std::vector<Real>& recovered_fractions,
                                                                    const std::vector<Real>& stresses = {},
                                                                    const recovery_options<Real>& opt = {}) {
  constexpr const char* where = "gelmech::analysis::decompression_yield_from_fractions";
  detail::require_same_size(where, "recovered_fractions", recovered_fractions, "amplitudes", amplitudes);
  detail::require_all_finite(where, "recovered_fractions", recovered_fractions);
  std::vector<Real> residual(amplitudes.size());
  for (std::size_t i = 0; i < amplitudes.size(); ++i) residual[i] = (Real(1) - recovered_fractions[i]) * amplitudes[i];
  return decompression_yield(amplitudes, residual, stresses, opt);
}

/// The same from the unloading branches of the cycles (strain strictly decreasing from the amplitude; see
/// residual_strain): amplitude = branch.strain[0], residual = residual_strain(branch, baseline), stress at the
/// amplitude = branch.stress[0]. The branches' amplitudes must increase strictly.
template <class Real>
decompression_yield_result<Real> decompression_yield(const std::vector<stress_strain_curve<Real>>& unloading_branches,
                                                     const recovery_options<Real>& opt = {},
                                                     detail::nondeduced<Real> baseline = Real(0)) {
  constexpr const char* where = "gelmech::analysis::decompression_yield";
  detail::require_min_size(where, "unloading_branches", unloading_branches, 1, "at least one cycle");
  std::vector<Real> amp, residual, peak;
  std::vector<bool> extrapolated;
  for (std::size_t c = 0; c < unloading_branches.size(); ++c) {
    const auto& b = unloading_branches[c];
    const residual_strain_result<Real> rs = residual_strain(b, baseline);
    if (c > 0 && !(rs.amplitude > amp.back())) {
      const std::string name = "unloading_branches[" + std::to_string(c) + "].strain[0]";
      const std::string req = "must be > the previous amplitude " + gelmech::detail::format_value(amp.back()) +
                              " (amplitudes must increase strictly)";
      throw_invalid_argument(where, name.c_str(), rs.amplitude, req.c_str());
    }
    amp.push_back(rs.amplitude);
    residual.push_back(rs.residual);
    peak.push_back(rs.peak_stress);
    extrapolated.push_back(rs.extrapolated);
  }
  decompression_yield_result<Real> r = decompression_yield(amp, residual, peak, opt);
  r.extrapolated = std::move(extrapolated);
  return r;
}

}  // namespace gelmech::analysis
