// Speed/accuracy of sigma_33 (Eq. 17-20): closed form against quadrature of its defining integrand.
// Each iteration evaluates sigma_33 once, cycling over 16 strains from 0.5 e_c to 100 e_c (two bands: m = 2 with
// mu_r != mu, so quadrature integrates 3 to 5 pieces), so the reported time is ns per evaluation. Counters:
//   rel_err  the largest |value - ref| / ref over the 16 strains, ref = the closed form in long double (tested to
//            ~1 ulp of long double against mpmath: it is exact at double's resolution)
//   evals    integrand evaluations per sigma_33 (0 for the closed form)
// Run: ./build/bench/theory/bench_theory --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "gelmech/theory.hpp"

namespace th = gelmech::theory;

namespace {

template <class T>
th::stress_params<T> params() {
  th::stress_params<T> p;  // Table I at particle level (lever D/2), K = 1, rolling band distinct from sliding band
  p.k_n = T(1);
  p.k_t = T(1);
  p.mu = T(0.5);
  p.F0 = T(0.005);
  p.q = T(0.5);
  p.n_c = T(1);
  p.z_c = T(4);
  p.alpha = T(0.5);
  p.m = 2;
  p.mu_r = T(0.3);
  return p;
}

const std::vector<double>& strains() {
  static const std::vector<double> e = [] {
    const double ec = th::onset_strain(params<double>());
    std::vector<double> v;
    for (int i = 0; i < 16; ++i) v.push_back(ec * 0.5 * std::pow(200.0, i / 15.0));
    return v;
  }();
  return e;
}

const std::vector<long double>& references() {
  static const std::vector<long double> r = [] {
    std::vector<long double> v;
    for (double e : strains()) v.push_back(th::sigma33(params<long double>(), static_cast<long double>(e)));
    return v;
  }();
  return r;
}

// Accuracy over the strain set (outside the timed loop), then the timed loop cycling through the strains.
template <class Eval>
void run(benchmark::State& state, Eval eval) {
  const auto& e = strains();
  const auto& ref = references();
  double worst = 0, evals = 0;
  for (std::size_t i = 0; i < e.size(); ++i) {
    std::size_t n = 0;
    const double v = eval(e[i], n);
    worst = std::max(worst, double(std::fabs((long double)v - ref[i]) / ref[i]));
    evals += double(n);
  }
  std::size_t i = 0, n = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(eval(e[i], n));
    i = (i + 1) & 15u;
  }
  state.counters["rel_err"] = worst;
  state.counters["evals"] = evals / double(e.size());
  state.SetItemsProcessed(state.iterations());
}

double tol_of(const benchmark::State& state) { return std::pow(10.0, -double(state.range(0))); }

void BM_theory_sigma33_closed(benchmark::State& state) {
  const th::stress_params<double> p = params<double>();
  run(state, [&](double e, std::size_t& n) {
    n = 0;
    return th::sigma33(p, e);
  });
}
BENCHMARK(BM_theory_sigma33_closed);

void BM_theory_sigma33_boost(benchmark::State& state) {  // adaptive Gauss-Kronrod 15, range(0) = -log10(tol)
  const th::stress_params<double> p = params<double>();
  const th::gauss_kronrod_integrator<double, 15> gk{tol_of(state), 1000};
  run(state, [&](double e, std::size_t& n) {
    const th::quadrature_result<double> r = th::sigma33_quadrature(p, e, gk);
    n = r.evaluations;
    return r.value;
  });
}
BENCHMARK(BM_theory_sigma33_boost)->DenseRange(4, 14, 2);

// The same integrator on [0, pi/2] without splitting at the band edges: what the kinks cost.
void BM_theory_sigma33_boost_unsplit(benchmark::State& state) {
  const th::stress_params<double> p = params<double>();
  const th::gauss_kronrod_integrator<double, 15> gk{tol_of(state), 1000};
  const std::vector<double> whole{0.0, th::detail::half_pi<double>()};
  run(state, [&](double e, std::size_t& n) {
    const th::sigma33_integrand<double> f(p, e);
    const th::quadrature_result<double> r = th::integrate_piecewise(f, whole, gk);
    n = r.evaluations;
    return r.value;
  });
}
BENCHMARK(BM_theory_sigma33_boost_unsplit)->DenseRange(4, 14, 2);

void BM_theory_sigma33_boost_tanh_sinh(benchmark::State& state) {
  const th::stress_params<double> p = params<double>();
  const th::tanh_sinh_integrator<double> ts(tol_of(state));
  run(state, [&](double e, std::size_t& n) {
    const th::quadrature_result<double> r = th::sigma33_quadrature(p, e, ts);
    n = r.evaluations;
    return r.value;
  });
}
BENCHMARK(BM_theory_sigma33_boost_tanh_sinh)->DenseRange(4, 14, 2);

#if defined(GELMECH_HAVE_GSL)
void BM_theory_sigma33_gsl(benchmark::State& state) {  // QAG with the 21-point rule
  const th::stress_params<double> p = params<double>();
  th::gsl_qag_integrator g;
  g.tolerance = tol_of(state);
  run(state, [&](double e, std::size_t& n) {
    const th::quadrature_result<double> r = th::sigma33_quadrature(p, e, g);
    n = r.evaluations;
    return r.value;
  });
}
BENCHMARK(BM_theory_sigma33_gsl)->DenseRange(4, 14, 2);
#endif

}  // namespace

BENCHMARK_MAIN();
