// The measured quantities of one target phi, each described once (name, unit, meaning, how to get it, where it
// appears): properties.csv, the summary's per-phi entries and the console table are all written from this list, so a
// new quantity is one phi_properties field, its computation in evaluate_phi and one line here.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "gelmech/protocol/consolidation.hpp"
#include "gelmech/protocol/evaluate.hpp"

namespace gelmech::protocol {

/// A column's value: a real number (NaN where not measured), a yes/no, a count or a word.
using column_value = std::variant<double, bool, std::uint64_t, std::string>;

/// A column's value as a number: flags as 1/0, counts as themselves, a word as NaN (the CSV and console form).
inline double as_real(const column_value& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* b = std::get_if<bool>(&v)) return double(*b);
  if (const auto* n = std::get_if<std::uint64_t>(&v)) return double(*n);
  return std::numeric_limits<double>::quiet_NaN();
}

/// How a column shows in the console table after a study (no label: not shown).
struct console_format {
  int position = 0;             ///< place in the table, 1, 2, ... (0: not shown)
  const char* label = nullptr;  ///< the heading, e.g. "eps_y"
  int width = 0;                ///< printf field width
  const char* format = nullptr; ///< printf conversion for the (real) value, e.g. "%10.4g"
};

/// One measured quantity of a target phi.
struct phi_column {
  const char* name;         ///< CSV heading and JSON key
  const char* unit;         ///< in the reduced units (D, m, k_n); "-" for a pure number, "" for a flag or a word
  const char* meaning;      ///< one line, for the docs and the API reference
  column_value (*get)(const phi_properties&, const phi_measurement&);  ///< its value for one target phi
  bool in_summary = false;  ///< also in summary.json's runs[].phis[]
  console_format console{};
};

/// Every column of properties.csv after its run columns (run, F0, seed, rolling), in order.
inline const std::vector<phi_column>& phi_columns() {
  using P = phi_properties;
  using M = phi_measurement;
  using u64 = std::uint64_t;
  static const std::vector<phi_column> columns{
      {"phi_target", "-", "the target volume fraction", [](const P& p, const M&) -> column_value { return p.phi_target; },
       true},
      {"phi", "-", "the volume fraction reached (free particles between the walls' inner surfaces)",
       [](const P& p, const M&) -> column_value { return p.phi; }, true, {1, "phi", 8, "%8.4f"}},
      {"gap", "D", "the distance between the walls' inner surfaces",
       [](const P& p, const M&) -> column_value { return p.gap; }},
      {"z_mean", "-", "contacts per free particle (walls included)",
       [](const P& p, const M&) -> column_value { return p.z_mean; }, true, {2, "z", 7, "%7.3f"}},
      {"z_se", "-", "standard error of z_mean", [](const P& p, const M&) -> column_value { return p.z_se; }},
      {"z_free_mean", "-", "contacts per free particle with other free particles",
       [](const P& p, const M&) -> column_value { return p.z_free_mean; }},
      {"q", "D", "correlation length (box counting)", [](const P& p, const M&) -> column_value { return p.q; }, true,
       {6, "q", 10, "%10.4g"}},
      {"q_se", "D", "standard error of q", [](const P& p, const M&) -> column_value { return p.q_se; }},
      {"q_status", "", "how the box counting ended", [](const P& p, const M&) -> column_value { return p.q_status; }},
      {"gelled", "", "a finite modulus (enough loading points rising)",
       [](const P& p, const M&) -> column_value { return p.gelled; }, true},
      {"E", "k_n/D", "elastic modulus from the linear part of the loading curve",
       [](const P& p, const M&) -> column_value { return p.E; }, true, {3, "E", 10, "%10.4g"}},
      {"E_se", "k_n/D", "standard error of E", [](const P& p, const M&) -> column_value { return p.E_se; }, true},
      {"strain_zero", "-", "zero-stress strain of the elastic line, -b/E",
       [](const P& p, const M&) -> column_value { return p.strain_zero; }},
      {"linear_points", "", "loading points in the linear part",
       [](const P& p, const M&) -> column_value { return u64(p.linear_points); }},
      {"yield_strain_offset", "-", "0.1 % offset yield strain",
       [](const P& p, const M&) -> column_value { return p.offset_yield_strain; }, true, {4, "eps_y", 10, "%10.4g"}},
      {"yield_stress_offset", "k_n/D", "0.1 % offset yield stress P_Y",
       [](const P& p, const M&) -> column_value { return p.offset_yield_stress; }, true, {5, "P_Y", 10, "%10.4g"}},
      {"yield_strain_decompression", "-", "yield strain from the decompression probes",
       [](const P& p, const M&) -> column_value { return p.decompression_yield_strain; }, true},
      {"yield_stress_decompression", "k_n/D", "yield stress from the decompression probes",
       [](const P& p, const M&) -> column_value { return p.decompression_yield_stress; }},
      {"decompression_yielded", "", "a probe did not recover its residual strain",
       [](const P& p, const M&) -> column_value { return p.decompression_yielded; }},
      {"alpha_contacts", "-", "load-bearing fraction of the contacts (95 % of the energy rise)",
       [](const P& p, const M&) -> column_value { return p.alpha_contacts; }, true},
      {"alpha_particles", "-", "load-bearing fraction of the free particles",
       [](const P& p, const M&) -> column_value { return p.alpha_particles; }, true, {7, "alpha", 8, "%8.4f"}},
      {"holds", "", "equilibrium holds of the loading", [](const P& p, const M&) -> column_value { return u64(p.holds); }},
      {"holds_unconverged", "", "holds that reached max_hold_steps",
       [](const P& p, const M&) -> column_value { return u64(p.holds_unconverged); }, true},
      {"max_wall_mismatch", "-", "largest relative difference of the two wall stresses over the converged holds",
       [](const P& p, const M&) -> column_value { return p.max_wall_mismatch; }},
      {"relax_steps", "", "steps of the relaxation before the test",
       [](const P&, const M& m) -> column_value { return u64(m.relax_steps); }},
      {"relaxed", "", "the relaxation met relax_stress", [](const P&, const M& m) -> column_value { return m.relaxed; }},
      {"phi_stratification", "-",
       "phi of the outer quarters of the sample's height over phi of its middle half, minus 1",
       [](const P& p, const M&) -> column_value { return p.phi_stratification; }, true},
  };
  return columns;
}

/// The columns of the console table, in its order.
inline std::vector<const phi_column*> console_columns() {
  std::vector<const phi_column*> out;
  for (const auto& c : phi_columns())
    if (c.console.position > 0) out.push_back(&c);
  std::sort(out.begin(), out.end(),
            [](const phi_column* a, const phi_column* b) { return a->console.position < b->console.position; });
  return out;
}

}  // namespace gelmech::protocol
