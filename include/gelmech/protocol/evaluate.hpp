// From the raw measurements of consolidation runs to the seed's properties (RESULTS AND DISCUSSION): per phi the
// contact-number distribution and mean z, the correlation length q (box counting), the elastic modulus and the
// 0.1 % offset yield point of the loading curve, the decompression yield strain, and the load-bearing fraction
// (contacts carrying 95 % of the elastic-energy rise of the first increment); per series the gelation phi (onset of
// a finite modulus) and power laws P_Y(phi), E(phi), q(phi) (-> d_f), alpha(phi), and the fit of Eq. 21.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "gelmech/analysis.hpp"
#include "gelmech/protocol/consolidation.hpp"
#include "gelmech/protocol/run_output.hpp"
#include "gelmech/theory/yield_fit.hpp"

namespace gelmech::protocol {

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// Properties at one target phi of one run.
struct phi_properties {
  double phi_target = nan, phi = nan, gap = nan;
  std::size_t particles = 0;
  double z_mean = nan, z_se = nan;   ///< contacts per free particle (walls included)
  double z_free_mean = nan;          ///< contacts with free particles only
  std::vector<double> z_fraction;    ///< fraction of free particles with z = 0, 1, 2, ...
  double q = nan, q_se = nan;        ///< correlation length [D]
  std::string q_status;
  bool gelled = false;               ///< a finite modulus (at least min_points loading points rising)
  double E = nan, E_se = nan;        ///< modulus from the linear part [k_n / D]
  double strain_zero = nan;          ///< zero-stress strain of the elastic line, -b/E
  std::size_t linear_points = 0;
  double offset_yield_strain = nan, offset_yield_stress = nan;
  double decompression_yield_strain = nan, decompression_yield_stress = nan;
  bool decompression_yielded = false;
  double alpha_contacts = nan, alpha_particles = nan;  ///< load-bearing fractions
  std::size_t holds = 0, holds_unconverged = 0;
  double max_wall_mismatch = nan;    ///< max over converged holds of |s_top - s_bottom| / |s|
  /// The volume fraction along z (analysis::volume_fraction_profile) over the sample's extent, from the lowest free
  /// sphere's bottom to the highest one's top, in bins of about profile_bin_width (at least one): bins + 1 edges
  /// [D] and the bins' phi.
  std::vector<double> profile_edges, profile_phi;
  /// phi of the outer quarters of that extent over phi of its middle half, minus 1: > 0 when the sample is denser
  /// at the walls (a compressed cake), < 0 when looser there, 0 for a homogeneous one.
  double phi_stratification = nan;
};

/// The bin width of phi_properties::profile_phi [D]: two diameters, coarse enough that the layering next to a wall
/// (one diameter) does not dominate a bin, fine enough for a sample of the default scene at phi = 0.34 (13 D tall)
/// to show six bins.
inline constexpr double profile_bin_width = 2.0;

struct series_fit {
  std::string quantity;
  bool ok = false;
  std::string why;  ///< when not ok
  double exponent = nan, exponent_se = nan, prefactor = nan, prefactor_se = nan, r2 = nan;
  std::size_t points = 0;
};

/// One run's properties and its series fits.
struct run_properties {
  std::vector<phi_properties> phis;
  double phi_gel = nan, phi_gel_lo = nan, phi_gel_hi = nan;
  bool phi_gel_found = false;
  series_fit P_Y, E, q, alpha, yield_strain;
  double d_f = nan, d_f_se = nan;
  // Eq. 21 fit (alpha_0 free, the other parameters at the seed's values with the measured mean z)
  bool theory_ok = false;
  std::string theory_why;
  double theory_alpha0 = nan, theory_alpha0_se = nan, theory_z = nan;
  theory::yield_params<double> theory_params{};  ///< the fitted parameter set (valid when theory_ok)
};

namespace detail {

inline series_fit fit_series(const std::string& name, const std::vector<double>& x, const std::vector<double>& y) {
  series_fit f;
  f.quantity = name;
  std::vector<double> xs, ys;
  for (std::size_t k = 0; k < x.size(); ++k)
    if (std::isfinite(x[k]) && std::isfinite(y[k]) && x[k] > 0 && y[k] > 0) {
      xs.push_back(x[k]);
      ys.push_back(y[k]);
    }
  f.points = xs.size();
  if (xs.size() < 3) {
    f.why = "fewer than 3 positive points";
    return f;
  }
  try {
    const auto r = analysis::power_law(xs, ys, name);
    f.ok = true;
    f.exponent = r.exponent.value;
    f.exponent_se = r.exponent.std_error;
    f.prefactor = r.prefactor.value;
    f.prefactor_se = r.prefactor.std_error;
    f.r2 = r.fit.r_squared;
  } catch (const std::exception& e) {
    f.why = e.what();
  }
  return f;
}

}  // namespace detail

inline phi_properties evaluate_phi(const phi_measurement& m, const run_output& run) {
  const scene& sc = run.parameters;
  phi_properties p;
  p.phi_target = m.phi_target;
  p.phi = m.phi;
  p.gap = m.gap;
  p.particles = m.contact_numbers.size();
  // Contact numbers (RESULTS: Fig. 2-4).
  const auto h = analysis::contact_number_distribution<double>(m.contact_numbers);
  p.z_mean = h.mean.value;
  p.z_se = h.mean.std_error;
  p.z_fraction = h.fraction;
  double zf = 0;
  for (int z : m.contact_numbers_free) zf += z;
  p.z_free_mean = m.contact_numbers_free.empty() ? nan : zf / double(m.contact_numbers_free.size());
  // Correlation length by box counting over the gap between the walls' inner surfaces (RESULTS: Fig. 5).
  analysis::region<double> reg;
  reg.lo = {0, 0, 0};
  reg.hi = {run.side, run.side, 0};
  double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
  for (std::size_t i = 0; i < m.positions.size() / 3; ++i) {
    zmin = std::min(zmin, m.positions[3 * i + 2]);
    zmax = std::max(zmax, m.positions[3 * i + 2]);
  }
  // The walls' centre planes are at the extremes of the gap; their inner surfaces half a diameter inside.
  reg.lo[2] = zmin - 0.5;
  reg.hi[2] = zmax + 0.5;
  reg.periodic = {true, true, false};
  // Homogeneity along z over the same extent: the profile and the walls' quarters against the middle half.
  if (!m.positions.empty()) {
    const double lo = reg.lo[2], hi = reg.hi[2], area = run.side * run.side;
    const auto bins = static_cast<std::size_t>(std::max(1.0, std::floor((hi - lo) / profile_bin_width)));
    const auto prof = analysis::volume_fraction_profile(m.positions, {0.5}, lo, hi, bins, area);
    p.profile_edges = prof.edges;
    p.profile_phi = prof.phi;
    const auto q = analysis::volume_fraction_profile(m.positions, {0.5}, lo, hi, 4, area);
    p.phi_stratification = (q.phi[0] + q.phi[3]) / (q.phi[1] + q.phi[2]) - 1;
  }
  try {
    const auto c = analysis::correlation_length(m.positions, reg);
    p.q_status = c.found() ? "crossed" : (c.status == analysis::correlation_status::above_range ? "above_range"
                                          : c.status == analysis::correlation_status::below_range ? "below_range"
                                                                                                   : "no_data");
    if (c.found()) {
      p.q = c.q.value;
      p.q_se = c.q.std_error;
    }
  } catch (const std::exception& e) {
    p.q_status = std::string("error: ") + e.what();
  }
  // Loading curve: modulus and offset yield (RESULTS: Fig. 6-7).
  std::vector<double> eps, sig;
  p.holds = m.loading.size();
  double mismatch = 0;
  for (const auto& q : m.loading) {
    eps.push_back(q.strain);
    sig.push_back(q.sigma());
    if (!q.converged) ++p.holds_unconverged;
    else if (std::abs(q.sigma()) > 0) mismatch = std::max(mismatch, std::abs(q.sigma_top - q.sigma_bottom) / std::abs(q.sigma()));
  }
  for (const auto& pr : m.probes)
    for (const auto& q : pr.unloading) {
      ++p.holds;
      if (!q.converged) ++p.holds_unconverged;
    }
  p.max_wall_mismatch = mismatch;
  p.gelled = eps.size() >= 4 && (sig.back() - sig.front()) > sc.gel_stress;
  if (p.gelled) {
    try {
      const auto lc = analysis::loading_curve(eps, sig, sc.offset);
      p.E = lc.modulus.modulus.value;
      p.strain_zero = lc.modulus.modulus.value != 0 ? -lc.modulus.intercept.value / lc.modulus.modulus.value : 0.0;
      p.E_se = lc.modulus.modulus.std_error;
      p.linear_points = lc.modulus.n_points;
      if (std::isfinite(lc.yield.strain.value)) {
        p.offset_yield_strain = lc.yield.strain.value;
        p.offset_yield_stress = lc.yield.stress.value;
      }
    } catch (const std::exception&) {
      p.gelled = false;
    }
  }
  // Decompression yield: the largest probed strain fully recovered.
  if (p.gelled && !m.probes.empty()) {
    std::vector<double> amp, res, st;
    for (const auto& pr : m.probes) {
      if (!std::isfinite(pr.residual_strain)) break;
      amp.push_back(pr.from_strain);
      // Residual relative to the elastic baseline, the first (smallest) probe's residual: unloading branches of
      // an elastic state end a little off the loading origin, at the same strain for every amplitude.
      res.push_back(pr.residual_strain - m.probes.front().residual_strain);
      st.push_back(pr.unloading.front().sigma());
    }
    if (!amp.empty()) {
      analysis::recovery_options<double> ro;
      ro.rel_tol = 0;
      ro.abs_tol = sc.recovery_tolerance;
      const auto dy = analysis::decompression_yield(amp, res, st, ro);
      p.decompression_yielded = dy.yielded;
      p.decompression_yield_strain = dy.yield_strain;
      p.decompression_yield_stress = dy.yield_stress;
    }
  }
  // Load-bearing fraction: contacts carrying 95 % of the elastic-energy rise of the first increment (RESULTS: Fig. 8).
  // The analysis module's one-call form (contacts matched by their unordered pair of ids: analysis::energy_changes).
  if (p.gelled && !m.energies_after.empty()) {
    std::unordered_map<std::int64_t, std::size_t> index;
    for (std::size_t k = 0; k < m.ids.size(); ++k) index[m.ids[k]] = k;
    const std::size_t n_free = m.ids.size();
    // Endpoints index free particles 0..n_free-1 (the order of m.ids); a wall particle maps to n_free (not counted).
    auto by_slot = [&](std::vector<contact_energy> es) {
      auto slot = [&](std::int64_t id) {
        const auto it = index.find(id);
        return it == index.end() ? n_free : it->second;
      };
      for (auto& e : es) {
        e.i = slot(e.id_i);
        e.j = slot(e.id_j);
      }
      return es;
    };
    std::vector<bool> counted(n_free + 1, true);
    counted[n_free] = false;
    const auto lb = analysis::load_bearing(by_slot(m.energies_before), by_slot(m.energies_after), counted);
    if (lb.loaded) {
      p.alpha_contacts = lb.contact_fraction;
      p.alpha_particles = lb.particle_fraction;
    }
  }
  return p;
}

inline run_properties evaluate_run(const run_output& run) {
  run_properties r;
  for (const auto& m : run.measurements) r.phis.push_back(evaluate_phi(m, run));
  std::vector<double> phi, py, E, Ese, q, alpha, ey;
  for (const auto& p : r.phis) {
    phi.push_back(p.phi);
    py.push_back(p.offset_yield_stress);
    E.push_back(p.gelled ? p.E : 0.0);
    Ese.push_back(p.gelled ? p.E_se : 0.0);
    q.push_back(p.q);
    alpha.push_back(p.alpha_particles);
    ey.push_back(p.offset_yield_strain);
  }
  // Gelation: the first phi from which every modulus is finite (E > 3 se(E)).
  bool increasing = true;
  for (std::size_t k = 1; k < phi.size(); ++k) increasing = increasing && phi[k] > phi[k - 1];
  if (increasing && !phi.empty()) {
    try {
      const auto g = analysis::gelation_onset(phi, E, Ese);
      r.phi_gel_found = g.found && !g.below_data;
      if (g.found && g.below_data) r.phi_gel_hi = phi.front();  // gelled at every phi: only an upper bound
      if (r.phi_gel_found) {
        r.phi_gel = g.phi_g.value;
        r.phi_gel_lo = g.bracket.lo;
        r.phi_gel_hi = g.bracket.hi;
      }
    } catch (const std::exception&) {
    }
  }
  r.P_Y = detail::fit_series("P_Y", phi, py);
  r.E = detail::fit_series("E", phi, E);
  r.q = detail::fit_series("q", phi, q);
  r.alpha = detail::fit_series("alpha", phi, alpha);
  r.yield_strain = detail::fit_series("yield_strain", phi, ey);
  if (r.q.ok) {  // q ~ phi^(-1/(d - d_f)), d = 3
    r.d_f = 3 + 1 / r.q.exponent;
    r.d_f_se = r.q.exponent_se / (r.q.exponent * r.q.exponent);
  }
  // Eq. 21 with alpha_0 free; z = the measured mean over the gelled phis; d_f, d_1, a at the seed's values.
  std::vector<double> fp, fy;
  double zsum = 0;
  for (const auto& p : r.phis)
    if (std::isfinite(p.offset_yield_stress) && p.offset_yield_stress > 0) {
      fp.push_back(p.phi);
      fy.push_back(p.offset_yield_stress);
      zsum += p.z_mean;
    }
  if (fp.size() >= 2) {
    try {
      theory::yield_params<double> y;
      y.F0 = run.parameters.F0;
      y.mu = run.parameters.mu;
      y.k_t = run.parameters.kt;
      y.rolling.mu_r = run.parameters.mu_r;
      y.m = run.parameters.rolling == rolling_model::none ? 1 : 2;
      y.z = zsum / double(fp.size());
      const auto f = theory::fit_yield_stress(fp, fy, y, theory::fit_alpha_prefactor);
      r.theory_ok = f.converged;
      r.theory_params = f.params;
      r.theory_alpha0 = f.values(0);
      r.theory_alpha0_se = f.std_errors(0);
      r.theory_z = y.z;
      if (!f.converged) r.theory_why = "the fit did not converge";
    } catch (const std::exception& e) {
      r.theory_why = e.what();
    }
  } else {
    r.theory_why = "fewer than 2 phis with a yield stress";
  }
  return r;
}

}  // namespace gelmech::protocol
