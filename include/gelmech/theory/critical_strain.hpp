// The critical strain of Eq. (15): below e_c the quadratic (14) has no real root and no contact slides.
// Written as e_c = 2 mu F0 (mubar + hypot(mubar, 1)) / (k_t L), i.e. 4 mu F0 (mubar + hypot(mubar,1)) / (k_t D)
// at particle level, instead of the printed 4 mu F0 / (k_t D (sqrt(mubar^2+1) - mubar)), which cancels as
// mubar -> infinity (the two are equal: (h - mubar)(h + mubar) = 1 with h = hypot(mubar, 1)). Evaluated in
// double-word arithmetic so that e_o - e_c can be formed exactly near the double root (sliding_band.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "gelmech/theory/contact.hpp"
#include "gelmech/theory/detail/double_word.hpp"

namespace gelmech::theory {

namespace detail {
/// Eq. (15) on validated parameters, in double-word arithmetic: e_c to ~eps^2 as hi + lo, so that callers can form
/// e_o - e_c without the rounding error of e_c (which near the double root of Eq. 14 would be amplified by
/// kappa = e_c/(e_o - e_c)). hypot(mubar, 1) = sqrt(mubar^2 + 1), or mubar + 1/(2 mubar) once mubar > 1/eps (the
/// next term is below eps^2 mubar), which also keeps mubar^2 from overflowing.
///
/// Every input is split exactly into a mantissa in [1/2, 1) and a power of two (frexp); the products and quotients
/// are formed on the mantissas and the powers added as integers, and the result is scaled once at the end
/// (ldexp). So no intermediate over- or underflows (mu = k_n = k_t = 1e200, F0 = 1e-200 gives 8, not NaN), a
/// result beyond the range is +inf or rounds to zero as the true value does, and in the normal range the values
/// are bitwise those of the unscaled evaluation (scaling by powers of two is exact).
template <class Real>
dword<Real> critical_strain_dw(const contact_params<Real>& p) {
  using std::frexp;
  using std::ldexp;
  if (p.mu == Real(0) || p.F0 == Real(0)) return {Real(0), Real(0)};
  int e_mu = 0, e_n = 0, e_t = 0, e_F = 0, e_L = 0;
  const Real m_mu = frexp(p.mu, &e_mu), m_n = frexp(p.k_n, &e_n), m_t = frexp(p.k_t, &e_t);
  const Real m_F = frexp(p.F0, &e_F), m_L = frexp(p.lever, &e_L);
  // mubar = mbm 2^E, mbm in [1/4, 1)
  const dword<Real> mbm = dw_div(two_prod(m_mu, m_n), dw(m_t));
  const long E = long(e_mu) + long(e_n) - long(e_t);
  // g = mubar + hypot(mubar, 1) = gm 2^G
  constexpr long digits = std::numeric_limits<Real>::digits;
  dword<Real> gm{};
  long G = 0;
  if (E > digits + 2) {
    // mubar > 2^(digits+1): g = 2 mubar (1 + 1/(4 mubar^2) + ...), the correction below eps^2 relative
    gm = dword<Real>{Real(2) * mbm.hi, Real(2) * mbm.lo};
    G = E;
  } else if (E < -(digits + 2)) {
    // mubar < 2^-(digits+2): g = 1 + mubar + mubar^2/2 + ..., mubar^2 below eps^2
    gm = dw_add(dw(Real(1)), dword<Real>{ldexp(mbm.hi, int(std::max<long>(E, -4 * digits - 64))), Real(0)});
  } else {
    const dword<Real> mubar{ldexp(mbm.hi, int(E)), ldexp(mbm.lo, int(E))};  // exact: |E| <= digits + 2
    const dword<Real> h = (mubar.hi > Real(1) / std::numeric_limits<Real>::epsilon())
                              ? dw_add(mubar, dw(Real(0.5) / mubar.hi))
                              : dw_sqrt(dw_add(dw_mul(mubar, mubar), dw(Real(1))));
    gm = dw_add(mubar, h);
  }
  // 2 mu F0 / (k_t L) = pm 2^P
  const dword<Real> pm = dw_div(two_prod(Real(2) * m_mu, m_F), two_prod(m_t, m_L));
  const long P = long(e_mu) + long(e_F) - long(e_t) - long(e_L);
  const dword<Real> r = dw_mul(pm, gm);
  const long X = std::max<long>(std::min<long>(P + G, 1L << 20), -(1L << 20));  // ldexp saturates far before
  dword<Real> out{ldexp(r.hi, int(X)), ldexp(r.lo, int(X))};
  if (!std::isfinite(out.hi)) out.lo = Real(0);  // beyond the range: +inf, and no inf - inf downstream
  return out;
}
}  // namespace detail

/// Eq. (15): e_c = 2 mu F0 (mubar + hypot(mubar, 1)) / (k_t L) [-]. e_c = 0 when F0 = 0 or mu = 0; +inf when the
/// true value exceeds the largest Real. Error: <= 0.5 ulp + O(eps^2) (double-word evaluation, rounded once) in the
/// normal range, at any magnitude of the inputs; see docs/theory.md.
template <class Real>
Real critical_strain(const contact_params<Real>& p) {
  validate("gelmech::theory::critical_strain", p);
  return detail::critical_strain_dw(p).hi;
}

}  // namespace gelmech::theory
