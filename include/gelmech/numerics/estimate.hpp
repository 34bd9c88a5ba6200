// A measured value with its standard error, and a confidence interval: the currency of every fit and analysis result.
#pragma once

namespace gelmech::numerics {

/// A value and its (one-sigma) standard error, both in the value's units. std_error = 0 means "exact for these
/// inputs" (e.g. a fit through noise-free points), not "unknown"; unknown errors are NaN.
template <class Real>
struct estimate {
  Real value = 0;
  Real std_error = 0;
};

/// A closed interval [lo, hi] (a confidence interval or a bracket).
template <class Real>
struct interval {
  Real lo = 0;
  Real hi = 0;
  bool contains(Real x) const noexcept { return x >= lo && x <= hi; }
  Real width() const noexcept { return hi - lo; }
};

}  // namespace gelmech::numerics
