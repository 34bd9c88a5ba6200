// One stepwise loading curve analysed in one call: the elastic modulus of its initial linear part and the 0.1 %
// offset yield against that line (seed, RESULTS AND DISCUSSION, Mechanical Properties, Figs. 6-7). A convenience
// for protocol drivers over elastic_modulus and offset_yield; the decompression yield is decompression_yield.
#pragma once

#include <vector>

#include "gelmech/analysis/detail/checks.hpp"
#include "gelmech/analysis/elastic_modulus.hpp"
#include "gelmech/analysis/offset_yield.hpp"

namespace gelmech::analysis {

template <class Real>
struct loading_curve_result {
  modulus_result<Real> modulus;      ///< E and the linear region
  offset_yield_result<Real> yield;   ///< offset yield against E (eps - offset) + b
};

/// elastic_modulus(strain, stress, opt), then offset_yield(strain, stress, that modulus, offset). Errors are those
/// of the two functions (named after them).
template <class Real>
loading_curve_result<Real> loading_curve(const std::vector<Real>& strain, const std::vector<Real>& stress,
                                         detail::nondeduced<Real> offset = Real(0.001),
                                         const modulus_options<Real>& opt = {}) {
  loading_curve_result<Real> r;
  r.modulus = elastic_modulus(strain, stress, opt);
  r.yield = offset_yield(strain, stress, r.modulus, offset);
  return r;
}

}  // namespace gelmech::analysis
