// The strain left after unloading one compression cycle: where the unloading branch of a stepwise decompression
// falls back to the stress of the relaxed state (seed, SIMULATION PROCEDURE: "the network is decompressed by moving
// the walls outward in a stepwise manner to ensure that all the strain is recovered"). The input of
// decompression_yield.
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/core/error.hpp"

namespace gelmech::analysis {

/// A measured curve: strain and stress at each step, in the order measured (compression positive).
template <class Real>
struct stress_strain_curve {
  std::vector<Real> strain;  ///< [-]
  std::vector<Real> stress;  ///< [stress], e.g. sigma D/k_n
};

template <class Real>
struct residual_strain_result {
  Real amplitude = 0;     ///< strain[0]: where unloading starts (the largest strain of the cycle) [-]
  Real peak_stress = 0;   ///< stress[0]: the stress at the amplitude [stress]
  Real residual = 0;      ///< strain where the branch's stress falls to the baseline [-]
  bool extrapolated = false;  ///< the branch stays above the baseline: the last segment's line was extended
  std::size_t segment = 0;    ///< the crossing (or extrapolated) segment: points segment and segment + 1
};

/// Residual strain of an unloading branch: strain strictly decreasing from the amplitude strain[0], stress at each
/// step, stress[0] > baseline (the network is loaded when unloading starts). The stress, linear between the
/// points, first reaches `baseline` (the stress of the relaxed state the cycle started from, 0 by default) on
/// segment k: residual = eps_k + t (eps_{k+1} - eps_k), t = (sigma_k - baseline)/(sigma_k - sigma_{k+1}). A
/// bonded network goes into tension past that strain, a detached wall reads 0: either way the crossing is found.
/// If the branch ends above the baseline, the last segment is extrapolated (extrapolated = true); it must then
/// unload (stress falling with strain), otherwise gelmech::invalid_argument names the last stress.
template <class Real>
residual_strain_result<Real> residual_strain(const std::vector<Real>& strain, const std::vector<Real>& stress,
                                             detail::nondeduced<Real> baseline = Real(0)) {
  detail::check_real<Real>();
  constexpr const char* where = "gelmech::analysis::residual_strain";
  detail::require_same_size(where, "stress", stress, "strain", strain);
  detail::require_min_size(where, "strain", strain, 2, "an unloading segment");
  detail::require_all_finite(where, "strain", strain);
  detail::require_all_finite(where, "stress", stress);
  require_finite(where, "baseline", baseline);
  for (std::size_t i = 1; i < strain.size(); ++i)
    if (!(strain[i] < strain[i - 1])) {
      const std::string req = "must be < " + detail::indexed("strain", i - 1) + " = " +
                              gelmech::detail::format_value(strain[i - 1]) + " (an unloading branch decreases strictly)";
      throw_invalid_argument(where, detail::indexed("strain", i).c_str(), strain[i], req.c_str());
    }
  if (!(stress[0] > baseline)) {
    const std::string req = "must be > baseline = " + gelmech::detail::format_value(baseline) +
                            " (the network must be loaded when unloading starts)";
    throw_invalid_argument(where, "stress[0]", stress[0], req.c_str());
  }
  residual_strain_result<Real> r;
  r.amplitude = strain[0];
  r.peak_stress = stress[0];
  const std::size_t n = strain.size();
  std::size_t k = 1;
  while (k < n && stress[k] > baseline) ++k;  // k: first point at or below the baseline (n: none)
  if (k == n) {
    r.extrapolated = true;
    k = n - 1;
    if (!(stress[k] < stress[k - 1])) {
      const std::string req = "must be < " + detail::indexed("stress", k - 1) + " = " +
                              gelmech::detail::format_value(stress[k - 1]) +
                              " to extrapolate the branch to the baseline (it ends above it)";
      throw_invalid_argument(where, detail::indexed("stress", k).c_str(), stress[k], req.c_str());
    }
  }
  const Real g0 = stress[k - 1] - baseline, g1 = stress[k] - baseline;  // g0 > 0; g1 <= 0 unless extrapolated
  const Real t = g0 / (g0 - g1);                                        // in (0, 1], or > 1 extrapolated
  r.segment = k - 1;
  r.residual = strain[k - 1] + t * (strain[k] - strain[k - 1]);
  return r;
}

/// The same for a stress_strain_curve.
template <class Real>
residual_strain_result<Real> residual_strain(const stress_strain_curve<Real>& branch,
                                             detail::nondeduced<Real> baseline = Real(0)) {
  return residual_strain(branch.strain, branch.stress, baseline);
}

}  // namespace gelmech::analysis
