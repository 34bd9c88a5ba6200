// The results folder of a consolidation study: CSV tables (properties per phi, stress-strain points, contact-number
// distributions, power-law fits, the fitted Eq. 21 curve, seed aggregates), a JSON summary, and the snapshots of
// each run, all written into a staged directory that replaces the old folder only when complete (io::staged_directory).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "gelmech/io/atomic_file.hpp"
#include "gelmech/io/csv.hpp"
#include "gelmech/io/owned_directory.hpp"
#include "gelmech/io/vtk.hpp"
#include "gelmech/protocol/accuracy.hpp"
#include "gelmech/protocol/columns.hpp"
#include "gelmech/protocol/evaluate.hpp"
#include "gelmech/protocol/run_output.hpp"
#include "gelmech/theory/yield_stress.hpp"
#include "gelmech/core/version.hpp"

namespace gelmech::protocol {

/// One run of a study: its label (e.g. "F0=0.005 seed=1"), work directory and results.
struct study_run {
  std::string label;
  std::filesystem::path work;
  run_output output;
  run_properties properties;
};

namespace detail {
inline nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
inline nlohmann::json to_json(const series_fit& f) {
  return {{"quantity", f.quantity}, {"ok", f.ok},         {"why", f.why},
          {"exponent", num(f.exponent)}, {"exponent_se", num(f.exponent_se)}, {"prefactor", num(f.prefactor)},
          {"prefactor_se", num(f.prefactor_se)}, {"r2", num(f.r2)}, {"points", f.points}};
}
/// A column's value as a CSV cell (flags and counts as numbers, as the tables have always had them).
inline io::csv_table::cell to_cell(const column_value& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  return as_real(v);
}
/// ... and as JSON (NaN as null).
inline nlohmann::json to_json(const column_value& v) {
  if (const auto* d = std::get_if<double>(&v)) return num(*d);
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  if (const auto* n = std::get_if<std::uint64_t>(&v)) return *n;
  return std::get<std::string>(v);
}
inline double mean_of(const std::vector<double>& v) {
  double s = 0;
  std::size_t n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      s += x;
      ++n;
    }
  return n ? s / double(n) : nan;
}
inline double spread_of(const std::vector<double>& v) {  // sample standard deviation
  const double m = mean_of(v);
  double s = 0;
  std::size_t n = 0;
  for (double x : v)
    if (std::isfinite(x)) {
      s += (x - m) * (x - m);
      ++n;
    }
  return n > 1 ? std::sqrt(s / double(n - 1)) : nan;
}
}  // namespace detail

/// The console table of a study: one line per run and target phi with the columns that have a console format
/// (phi_columns(): phi, z, E, eps_y, P_Y, q, alpha).
inline void print_phi_table(std::FILE* out, const std::vector<study_run>& runs) {
  const auto cols = console_columns();
  std::fprintf(out, "%-22s", "run");
  for (const auto* c : cols) std::fprintf(out, " %*s", c->console.width, c->console.label);
  std::fprintf(out, "\n");
  for (const auto& r : runs)
    for (std::size_t k = 0; k < r.properties.phis.size(); ++k) {
      std::fprintf(out, "%-22s", r.label.c_str());
      for (const auto* c : cols) {
        std::fprintf(out, " ");
        std::fprintf(out, c->console.format, as_real(c->get(r.properties.phis[k], r.output.measurements[k])));
      }
      std::fprintf(out, "\n");
    }
}

/// The files and folders write_study and the figure script put into a results folder.
inline const std::vector<std::string>& results_folder_entries() {
  static const std::vector<std::string> names{
      "properties.csv", "stress_strain.csv", "contact_numbers.csv", "fits.csv",     "theory_curve.csv",
      "aggregate.csv",  "costs.csv",         "summary.json",        "snapshots",    "figures",
      "trajectories",   "flocculation.csv",  "profiles.csv",        io::owner_marker};
  return names;
}

/// A results folder of gelmech 0.1 before it marked its folders: only the entries write_study and the figure script
/// make, and a summary.json that names a gelmech version. (Such a folder may be replaced like a marked one.)
inline bool is_unmarked_results_folder(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto& known = results_folder_entries();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (std::find(known.begin(), known.end(), it->path().filename().string()) == known.end()) return false;
  if (ec) return false;
  std::ifstream in(dir / "summary.json");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  return !j.is_discarded() && j.is_object() && j.contains("gelmech_version");
}

/// The accuracy of a run's results as JSON: the preset its knobs amount to and, for a preset, the bounds the
/// accuracy study measured for it (per quantity rms and largest difference from `accurate`, and the chaos floor).
inline nlohmann::json accuracy_json(const scene& sc) {
  nlohmann::json j;
  const accuracy a = accuracy_of(sc);
  j["preset"] = to_string(a);
  j["description"] = describe_accuracy(sc);
  const accuracy_bounds* b = bounds_of(a);
  if (b == nullptr) {
    j["bounds"] = nullptr;
    return j;
  }
  j["study"] = b->study;
  j["cost_vs_accurate"] = b->cost_vs_accurate;
  nlohmann::json q = nlohmann::json::object();
  for (const auto& x : b->quantities)
    q[x.quantity] = {{"relative", x.relative},         {"rms", detail::num(x.rms)},
                     {"systematic", detail::num(x.systematic)}, {"bias", detail::num(x.bias)},
                     {"bias_se", detail::num(x.bias_se)},      {"max_abs", detail::num(x.max_abs)},
                     {"shifted", x.shifted()}};
  j["bounds"] = q;
  return j;
}

/// Writes the tables, the summary and the snapshots into dir (an existing, empty staging directory), and marks it as
/// a folder gelmech made (io::mark_owned), so a later study may replace it.
inline void write_study(const std::filesystem::path& dir, const std::vector<study_run>& runs,
                        const nlohmann::json& extra_summary = {}) {
  namespace fs = std::filesystem;
  using io::csv_table;
  std::vector<std::string> props_header{"run", "F0", "seed", "rolling"};
  for (const auto& c : phi_columns()) props_header.push_back(c.name);
  csv_table props("properties", props_header);
  csv_table ss("stress_strain", {"run", "F0", "seed", "phi_target", "phi", "branch", "strain", "sigma", "sigma_top",
                                 "sigma_bottom", "hold_steps", "converged"});
  csv_table zd("contact_numbers", {"run", "F0", "seed", "phi_target", "phi", "z", "fraction"});
  csv_table prof("profiles", {"run", "F0", "seed", "phi_target", "phi", "z_lo", "z_hi", "phi_local"});
  csv_table fits("fits", {"run", "F0", "seed", "quantity", "ok", "exponent", "exponent_se", "prefactor",
                          "prefactor_se", "r2", "points", "why"});
  csv_table curve("theory_curve", {"run", "F0", "seed", "phi", "P_Y_model", "yield_strain_model"});
  // Where the work went, per run and target (steps are deterministic; seconds are this machine's wall time, and
  // for the targets before a --resume those of the interrupted invocation).
  csv_table costs("costs", {"run", "F0", "seed", "phi_target", "particles", "compress_steps", "relax_steps",
                            "move_steps", "hold_steps", "probe_steps", "compress_s", "relax_s", "move_s", "hold_s",
                            "probe_s", "total_steps", "total_s"});
  // The flocculation stage's samples, per run that had one (the table is written only if a run did).
  csv_table floc("flocculation", {"run", "F0", "seed", "time", "step", "z_mean", "largest_cluster", "clusters",
                                  "spans", "extent_z"});
  nlohmann::json summary;
  summary["gelmech_version"] = std::to_string(GELMECH_VERSION_MAJOR) + "." + std::to_string(GELMECH_VERSION_MINOR) +
                               "." + std::to_string(GELMECH_VERSION_PATCH);
  summary["runs"] = nlohmann::json::array();
  for (const auto& r : runs) {
    const auto& o = r.output;
    const auto& sc = o.parameters;
    const double F0 = sc.F0;
    const auto seed = static_cast<double>(sc.seed);
    nlohmann::json js;
    js["label"] = r.label;
    js["scene"] = to_json(sc);
    js["derived"] = {{"L", o.side}, {"H0", sc.initial_gap()}, {"V0", o.wall_speed}, {"kT", o.kT}, {"dt", o.dt},
                     {"dt_critical", o.dt_critical}, {"critical_mode", o.critical_mode},
                     {"gilabert_number", sc.gilabert_number()}, {"particles_total", o.particles}};
    js["accuracy"] = accuracy_json(sc);
    js["seconds"] = o.seconds;
    js["steps"] = o.steps;
    js["resumed_at_target"] = o.resumed_at;
    auto phis = nlohmann::json::array();
    for (std::size_t k = 0; k < r.properties.phis.size(); ++k) {
      const auto& p = r.properties.phis[k];
      const auto& m = o.measurements[k];
      std::vector<csv_table::cell> row{r.label, F0, seed, std::string(to_string(sc.rolling))};
      nlohmann::json pj;
      for (const auto& c : phi_columns()) {
        const column_value v = c.get(p, m);
        row.push_back(detail::to_cell(v));
        if (c.in_summary) pj[c.name] = detail::to_json(v);
      }
      props.add_row(std::move(row));
      for (const auto& q : m.loading)
        ss.add_row({r.label, F0, seed, p.phi_target, p.phi, std::string("loading"), q.strain, q.sigma(), q.sigma_top,
                    q.sigma_bottom, double(q.hold_steps), double(q.converged)});
      for (std::size_t b = 0; b < m.probes.size(); ++b)
        for (const auto& q : m.probes[b].unloading)
          ss.add_row({r.label, F0, seed, p.phi_target, p.phi, "unloading_" + std::to_string(b), q.strain, q.sigma(),
                      q.sigma_top, q.sigma_bottom, double(q.hold_steps), double(q.converged)});
      const auto& c = m.costs;
      costs.add_row({r.label, F0, seed, p.phi_target, double(o.particles), double(c.compress.steps),
                     double(c.relax.steps), double(c.moves.steps), double(c.holds.steps), double(c.probes.steps),
                     c.compress.seconds, c.relax.seconds, c.moves.seconds, c.holds.seconds, c.probes.seconds,
                     double(c.steps()), c.seconds()});
      for (std::size_t z = 0; z < p.z_fraction.size(); ++z)
        zd.add_row({r.label, F0, seed, p.phi_target, p.phi, double(z), p.z_fraction[z]});
      for (std::size_t b = 0; b < p.profile_phi.size(); ++b)
        prof.add_row({r.label, F0, seed, p.phi_target, p.phi, p.profile_edges[b], p.profile_edges[b + 1],
                      p.profile_phi[b]});
      phis.push_back(pj);
    }
    js["phis"] = phis;
    if (!o.measurements.empty() && !o.measurements.front().flocculation_end.empty()) {
      const auto& m0 = o.measurements.front();
      nlohmann::json spanning_at = nullptr;  // the first sample at which the largest cluster spans the box
      for (const auto& f : m0.flocculation) {
        floc.add_row({r.label, F0, seed, f.time, double(f.step), f.z_mean, f.largest, double(f.clusters),
                      double(f.spans), f.extent_z});
        if (f.spans && spanning_at.is_null()) spanning_at = f.time;
      }
      const auto& last = m0.flocculation.back();
      js["flocculation"] = {{"end", m0.flocculation_end}, {"time", last.time},
                            {"steps", m0.costs.flocculate.steps}, {"seconds", m0.costs.flocculate.seconds},
                            {"z_mean", last.z_mean}, {"largest_cluster", last.largest},
                            {"spanning_at", spanning_at}};
    }
    const auto& rp = r.properties;
    js["phi_gel"] = {{"found", rp.phi_gel_found}, {"value", detail::num(rp.phi_gel)},
                     {"bracket", {detail::num(rp.phi_gel_lo), detail::num(rp.phi_gel_hi)}}};
    js["fits"] = nlohmann::json::array();
    for (const series_fit* f : {&rp.P_Y, &rp.E, &rp.q, &rp.alpha, &rp.yield_strain}) {
      js["fits"].push_back(detail::to_json(*f));
      fits.add_row({r.label, F0, seed, f->quantity, double(f->ok), f->exponent, f->exponent_se, f->prefactor,
                    f->prefactor_se, f->r2, double(f->points), f->why});
    }
    js["d_f"] = {{"value", detail::num(rp.d_f)}, {"se", detail::num(rp.d_f_se)}};
    js["theory_fit"] = {{"ok", rp.theory_ok}, {"why", rp.theory_why}, {"alpha_0", detail::num(rp.theory_alpha0)},
                        {"alpha_0_se", detail::num(rp.theory_alpha0_se)}, {"z", detail::num(rp.theory_z)}};
    if (rp.theory_ok) {
      double lo = 1, hi = 0;
      for (const auto& p : rp.phis)
        if (std::isfinite(p.phi)) {
          lo = std::min(lo, p.phi);
          hi = std::max(hi, p.phi);
        }
      for (int k = 0; k <= 40 && hi > lo; ++k) {
        const double phi = lo * std::pow(hi / lo, k / 40.0);
        const auto y = theory::yield_at(rp.theory_params, phi);
        curve.add_row({r.label, F0, seed, phi, y.stress, y.strain});
      }
    }
    // Snapshots: copied from the work directory, with a ParaView series file.
    if (!o.snapshots.empty()) {
      const fs::path sd = dir / "snapshots" / fs::path(r.work).filename();
      fs::create_directories(sd);
      std::vector<io::pvd_entry> series;
      for (const auto& f : o.snapshots) {
        fs::copy_file(r.work / f, sd / f, fs::copy_options::overwrite_existing);
        if (f.size() > 4 && f.substr(f.size() - 4) == ".vtp") {  // timestep = the phi of the state (k if none)
          const std::size_t k = series.size();
          const double phi = k < o.measurements.size() ? o.measurements[k].phi : std::nan("");
          series.push_back({std::isfinite(phi) ? phi : double(k), f});
        }
      }
      if (!series.empty()) io::write_pvd(sd / "series.pvd", series);
      js["snapshots"] = (fs::path("snapshots") / fs::path(r.work).filename()).string();
    }
    // The trajectory and time series (scene keys snapshot_every, log_every): copied whole.
    if (!o.trajectory.empty()) {
      const fs::path td = dir / "trajectories" / fs::path(r.work).filename();
      fs::create_directories(td);
      for (const auto& f : o.trajectory)
        fs::copy(r.work / f, td / f, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
      js["trajectory"] = (fs::path("trajectories") / fs::path(r.work).filename()).string();
    }
    summary["runs"].push_back(js);
  }
  // Aggregates over seeds: per (F0, rolling, phi target) mean and sample standard deviation.
  csv_table agg("aggregate", {"F0", "rolling", "phi_target", "runs", "phi", "z_mean", "z_spread", "E", "E_spread",
                              "P_Y", "P_Y_spread", "yield_strain", "yield_strain_spread", "q", "q_spread",
                              "alpha", "alpha_spread"});
  std::map<std::tuple<double, std::string, double>, std::vector<const phi_properties*>> groups;
  for (const auto& r : runs)
    for (const auto& p : r.properties.phis)
      groups[{r.output.parameters.F0, to_string(r.output.parameters.rolling), p.phi_target}].push_back(&p);
  for (const auto& [key, ps] : groups) {
    auto col = [&](double phi_properties::*f) {
      std::vector<double> v;
      for (const auto* p : ps) v.push_back(p->*f);
      return v;
    };
    agg.add_row({std::get<0>(key), std::get<1>(key), std::get<2>(key), double(ps.size()),
                 detail::mean_of(col(&phi_properties::phi)), detail::mean_of(col(&phi_properties::z_mean)),
                 detail::spread_of(col(&phi_properties::z_mean)), detail::mean_of(col(&phi_properties::E)),
                 detail::spread_of(col(&phi_properties::E)), detail::mean_of(col(&phi_properties::offset_yield_stress)),
                 detail::spread_of(col(&phi_properties::offset_yield_stress)),
                 detail::mean_of(col(&phi_properties::offset_yield_strain)),
                 detail::spread_of(col(&phi_properties::offset_yield_strain)), detail::mean_of(col(&phi_properties::q)),
                 detail::spread_of(col(&phi_properties::q)), detail::mean_of(col(&phi_properties::alpha_particles)),
                 detail::spread_of(col(&phi_properties::alpha_particles))});
  }
  for (auto it = extra_summary.begin(); extra_summary.is_object() && it != extra_summary.end(); ++it)
    summary[it.key()] = it.value();
  // The accuracy of the results, in the summary and above the header of every table: one line if every run has
  // the same preset, else one per run.
  std::vector<std::string> accuracy_lines;
  for (const auto& r : runs) {
    const std::string line = describe_accuracy(r.output.parameters);
    if (std::find(accuracy_lines.begin(), accuracy_lines.end(), line) == accuracy_lines.end())
      accuracy_lines.push_back(line);
  }
  if (accuracy_lines.size() > 1) {
    accuracy_lines.clear();
    for (const auto& r : runs) accuracy_lines.push_back(r.label + ": " + describe_accuracy(r.output.parameters));
  }
  if (!runs.empty()) summary["accuracy"] = accuracy_lines.size() == 1 ? accuracy_json(runs.front().output.parameters)
                                                                     : nlohmann::json(accuracy_lines);
  for (csv_table* t : {&props, &ss, &zd, &prof, &fits, &curve, &agg, &costs, &floc})
    for (const auto& line : accuracy_lines) t->comment(line);
  props.save(dir / "properties.csv");
  ss.save(dir / "stress_strain.csv");
  zd.save(dir / "contact_numbers.csv");
  prof.save(dir / "profiles.csv");
  fits.save(dir / "fits.csv");
  curve.save(dir / "theory_curve.csv");
  agg.save(dir / "aggregate.csv");
  costs.save(dir / "costs.csv");
  if (floc.rows() > 0) floc.save(dir / "flocculation.csv");
  io::write_file_atomically(dir / "summary.json", [&](std::ostream& os) { os << summary.dump(2) << '\n'; });
  io::mark_owned(dir, "results");
}

}  // namespace gelmech::protocol
