// Power laws y = A x^b of the consolidation measurements against phi (seed, RESULTS AND DISCUSSION):
// P_Y(phi) (Fig. 9, slope 3.95), E(phi) (Fig. 7b), q(phi) (Fig. 5, exponent -1.55) and alpha(phi) (THEORY, after
// Eq. 21: alpha = 3.3 phi^(4/3)). Thin wrappers over numerics::power_law (the fit with its name and Student-t
// confidence intervals) that check the input under the quantity's names.
#pragma once

#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/analysis/estimate.hpp"
#include "gelmech/numerics/power_law.hpp"

namespace gelmech::analysis {

using numerics::power_law;
using numerics::power_law_result;
using numerics::student_t_factor;

/// P_Y(phi): compressive yield stress against volume fraction.
template <class Real>
power_law_result<Real> yield_stress_law(const std::vector<Real>& phi, const std::vector<Real>& yield_stress,
                                        detail::nondeduced<Real> level = Real(0.95)) {
  detail::check_power_law_input("gelmech::analysis::yield_stress_law", "phi", phi, "yield_stress", yield_stress);
  return power_law(phi, yield_stress, "P_Y", level);
}

/// E(phi): elastic modulus in uniaxial compression against volume fraction.
template <class Real>
power_law_result<Real> modulus_law(const std::vector<Real>& phi, const std::vector<Real>& modulus,
                                   detail::nondeduced<Real> level = Real(0.95)) {
  detail::check_power_law_input("gelmech::analysis::modulus_law", "phi", phi, "modulus", modulus);
  return power_law(phi, modulus, "E", level);
}

/// q(phi): correlation length against volume fraction (for d_f see fractal_dimension).
template <class Real>
power_law_result<Real> correlation_length_law(const std::vector<Real>& phi, const std::vector<Real>& q,
                                              detail::nondeduced<Real> level = Real(0.95)) {
  detail::check_power_law_input("gelmech::analysis::correlation_length_law", "phi", phi, "q", q);
  return power_law(phi, q, "q", level);
}

/// alpha(phi): load-bearing fraction against volume fraction.
template <class Real>
power_law_result<Real> load_bearing_law(const std::vector<Real>& phi, const std::vector<Real>& alpha,
                                        detail::nondeduced<Real> level = Real(0.95)) {
  detail::check_power_law_input("gelmech::analysis::load_bearing_law", "phi", phi, "alpha", alpha);
  return power_law(phi, alpha, "alpha", level);
}

}  // namespace gelmech::analysis
