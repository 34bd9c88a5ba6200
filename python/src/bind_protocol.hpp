// gelmech.protocol: the consolidation experiment. A Scene is protocol::scene, read and written through the
// library's own JSON (protocol::apply_json: its keys, types, ranges and "did you mean"); run() is the program's
// runner dispatch (gelmech_consolidate::run, examples/protocol/runners.hpp: protocol::run_scene for the scene's law
// and thermostat) with the GIL released; read_run() reads a work folder through the same resume path (checkpoint and
// measurement files verified); evaluate() is protocol::evaluate_run, write_results() protocol::write_study.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gelmech/io/atomic_file.hpp"
#include "gelmech/io/owned_directory.hpp"
#include "gelmech/protocol/accuracy.hpp"
#include "gelmech/protocol/build.hpp"
#include "gelmech/protocol/evaluate.hpp"
#include "gelmech/protocol/report.hpp"
#include "gelmech/protocol/scene.hpp"

#include "runners.hpp"  // examples/protocol: the program's runners, linked from its object library

#include "common.hpp"

namespace gelmech_py {

namespace pr = gelmech::protocol;

/// Applies a dict of scene values through the library's reader and validates the result; on an error the scene is
/// left as it was.
inline void update_scene(pr::scene& s, const py::handle& values) {
  pr::scene t = s;
  pr::apply_json(t, to_json(values));
  t.validate();
  s = std::move(t);
}

/// A run's output with the work folder it was read from or written to.
struct run_result {
  pr::run_output output;
  std::string work;
};

inline py::dict stress_points(const std::vector<pr::stress_point>& ps) {
  std::vector<double> strain, top, bottom, sigma;
  std::vector<std::uint64_t> hold;
  std::vector<bool> conv;
  for (const auto& p : ps) {
    strain.push_back(p.strain);
    top.push_back(p.sigma_top);
    bottom.push_back(p.sigma_bottom);
    sigma.push_back(p.sigma());
    hold.push_back(p.hold_steps);
    conv.push_back(p.converged);
  }
  py::dict d;
  d["strain"] = to_array(strain);
  d["sigma"] = to_array(sigma);
  d["sigma_top"] = to_array(top);
  d["sigma_bottom"] = to_array(bottom);
  d["hold_steps"] = to_array(hold);
  d["converged"] = to_array(conv);
  return d;
}

inline py::dict energies_dict(const std::vector<pr::contact_energy>& es) {
  std::vector<std::int64_t> i, j;
  std::vector<double> n, t, r;
  for (const auto& e : es) {
    i.push_back(e.id_i);
    j.push_back(e.id_j);
    n.push_back(e.normal);
    t.push_back(e.tangential);
    r.push_back(e.rolling);
  }
  py::dict d;
  d["id_i"] = to_array(i);
  d["id_j"] = to_array(j);
  d["normal"] = to_array(n);
  d["tangential"] = to_array(t);
  d["rolling"] = to_array(r);
  return d;
}

inline py::dict measurement_dict(const pr::phi_measurement& m) {
  py::dict d;
  d["phi_target"] = m.phi_target;
  d["phi"] = m.phi;
  d["gap"] = m.gap;
  d["step"] = m.step;
  d["relax_steps"] = m.relax_steps;
  d["relaxed"] = m.relaxed;
  d["ids"] = to_array(m.ids);
  d["positions"] = to_array_n3(m.positions);
  d["contact_numbers"] = to_array(m.contact_numbers);
  d["contact_numbers_free"] = to_array(m.contact_numbers_free);
  d["loading"] = stress_points(m.loading);
  py::list probes;
  for (const auto& p : m.probes) {
    py::dict q;
    q["from_strain"] = p.from_strain;
    q["unloading"] = stress_points(p.unloading);
    q["residual_strain"] = p.residual_strain;
    q["recovered"] = p.recovered;
    probes.append(q);
  }
  d["probes"] = probes;
  d["energies_before"] = energies_dict(m.energies_before);
  d["energies_after"] = energies_dict(m.energies_after);
  py::dict costs;
  auto stage = [](const pr::stage_cost& c) {
    py::dict s;
    s["steps"] = c.steps;
    s["seconds"] = c.seconds;
    return s;
  };
  costs["compress"] = stage(m.costs.compress);
  costs["relax"] = stage(m.costs.relax);
  costs["moves"] = stage(m.costs.moves);
  costs["holds"] = stage(m.costs.holds);
  costs["probes"] = stage(m.costs.probes);
  costs["flocculate"] = stage(m.costs.flocculate);
  d["costs"] = costs;
  // The flocculation stage (the first target of a scene with flocculate_time > 0; else empty arrays and "").
  py::dict f;
  std::vector<double> time, z, largest, extent;
  std::vector<std::uint64_t> step, clusters;
  std::vector<std::uint8_t> spans;
  for (const auto& s : m.flocculation) {
    time.push_back(s.time);
    step.push_back(s.step);
    z.push_back(s.z_mean);
    largest.push_back(s.largest);
    clusters.push_back(s.clusters);
    spans.push_back(s.spans ? 1 : 0);
    extent.push_back(s.extent_z);
  }
  f["time"] = to_array(time);
  f["step"] = to_array(step);
  f["z_mean"] = to_array(z);
  f["largest"] = to_array(largest);
  f["clusters"] = to_array(clusters);
  f["spans"] = to_array(spans);
  f["extent_z"] = to_array(extent);
  f["end"] = m.flocculation_end;
  d["flocculation"] = f;
  return d;
}

inline py::dict series_dict(const pr::series_fit& f) {
  py::dict d;
  d["quantity"] = f.quantity;
  d["ok"] = f.ok;
  d["why"] = f.why;
  d["exponent"] = f.exponent;
  d["exponent_se"] = f.exponent_se;
  d["prefactor"] = f.prefactor;
  d["prefactor_se"] = f.prefactor_se;
  d["r2"] = f.r2;
  d["points"] = f.points;
  return d;
}

inline py::dict properties_dict(const pr::run_properties& r) {
  py::list phis;
  for (const auto& p : r.phis) {
    py::dict d;
    d["phi_target"] = p.phi_target;
    d["phi"] = p.phi;
    d["gap"] = p.gap;
    d["particles"] = p.particles;
    d["z_mean"] = p.z_mean;
    d["z_se"] = p.z_se;
    d["z_free_mean"] = p.z_free_mean;
    d["z_fraction"] = to_array(p.z_fraction);
    d["q"] = p.q;
    d["q_se"] = p.q_se;
    d["q_status"] = p.q_status;
    d["gelled"] = p.gelled;
    d["E"] = p.E;
    d["E_se"] = p.E_se;
    d["strain_zero"] = p.strain_zero;
    d["linear_points"] = p.linear_points;
    d["offset_yield_strain"] = p.offset_yield_strain;
    d["offset_yield_stress"] = p.offset_yield_stress;
    d["decompression_yield_strain"] = p.decompression_yield_strain;
    d["decompression_yield_stress"] = p.decompression_yield_stress;
    d["decompression_yielded"] = p.decompression_yielded;
    d["alpha_contacts"] = p.alpha_contacts;
    d["alpha_particles"] = p.alpha_particles;
    d["holds"] = p.holds;
    d["holds_unconverged"] = p.holds_unconverged;
    d["max_wall_mismatch"] = p.max_wall_mismatch;
    phis.append(d);
  }
  py::dict d;
  d["phis"] = phis;
  d["phi_gel"] = r.phi_gel;
  d["phi_gel_bracket"] = py::make_tuple(r.phi_gel_lo, r.phi_gel_hi);
  d["phi_gel_found"] = r.phi_gel_found;
  d["P_Y"] = series_dict(r.P_Y);
  d["E"] = series_dict(r.E);
  d["q"] = series_dict(r.q);
  d["alpha"] = series_dict(r.alpha);
  d["yield_strain"] = series_dict(r.yield_strain);
  d["d_f"] = r.d_f;
  d["d_f_se"] = r.d_f_se;
  d["theory_ok"] = r.theory_ok;
  d["theory_why"] = r.theory_why;
  d["theory_alpha0"] = r.theory_alpha0;
  d["theory_alpha0_se"] = r.theory_alpha0_se;
  d["theory_z"] = r.theory_z;
  d["theory_params"] = r.theory_params;
  return d;
}

inline void bind_protocol(py::module_& top) {
  py::module_ m = top.def_submodule("protocol", "The consolidation experiment (docs/protocol.md, docs/python.md)");

  py::class_<pr::scene> sc(m, "Scene",
                           "Every parameter of a consolidation run (docs/protocol.md, Scene). Scene(values=None, *, "
                           "preset='default', accuracy=None, **keys): the preset ('default' or 'paper'), then the "
                           "accuracy preset ('fast', 'balanced', 'accurate'), then the dict `values`, then the keywords, "
                           "each read by the library's scene reader and validated. Keys are attributes; setting one "
                           "(or update(dict) for several at once) validates the scene and leaves it unchanged on error.");
  sc.def(py::init([](const py::object& values, const std::string& preset, std::optional<std::string> accuracy,
                     const py::kwargs& keys) {
           pr::scene s;
           if (preset == "paper") s = pr::paper_preset();
           else if (preset != "default")
             throw_invalid_argument("gelmech.protocol.Scene", "preset", preset.c_str(), "must be default or paper");
           if (accuracy) pr::apply_accuracy(s, pr::accuracy_from(*accuracy));
           if (!values.is_none()) pr::apply_json(s, to_json(values));
           pr::apply_json(s, to_json(keys));
           s.validate();
           return s;
         }),
         py::arg("values") = py::none(), py::kw_only(), py::arg("preset") = "default",
         py::arg("accuracy") = py::none())
      .def_static("from_file", [](const std::string& path) {
        pr::scene s = pr::read_scene_file(path);
        s.validate();
        return s;
      }, py::arg("path"), "A JSON scene file (keys as in keys()) over the defaults.")
      .def_static("keys", &pr::scene_keys, "The scene's keys.")
      .def("update", [](pr::scene& s, const py::dict& values) { update_scene(s, values); }, py::arg("values"),
           "Sets several keys at once, then validates (unchanged on error).")
      .def("override", [](pr::scene& s, const std::string& kv) {
        pr::scene t = s;
        pr::apply_override(t, kv);
        t.validate();
        s = std::move(t);
      }, py::arg("key_value"), "One 'key=value' override, as gelmech-consolidate --set.")
      .def("set_accuracy", [](pr::scene& s, const std::string& name) { pr::apply_accuracy(s, pr::accuracy_from(name)); },
           py::arg("name"), "Sets the nine numerical knobs of an accuracy preset (fast, balanced, accurate).")
      .def("validate", &pr::scene::validate)
      .def("to_dict", [](const pr::scene& s) { return from_json(pr::to_json(s)); })
      .def("to_json", [](const pr::scene& s, int indent) { return pr::to_json(s).dump(indent); }, py::arg("indent") = 2)
      .def("copy", [](const pr::scene& s) { return s; })
      .def("__eq__", [](const pr::scene& a, const pr::scene& b) { return pr::to_json(a) == pr::to_json(b); })
      .def("__repr__", [](const pr::scene& s) { return "Scene(" + pr::to_json(s).dump() + ")"; })
      .def_property_readonly("accuracy", [](const pr::scene& s) { return pr::to_string(pr::accuracy_of(s)); },
                             "fast, balanced, accurate or custom (from the knobs' values)")
      .def("describe_accuracy", &pr::describe_accuracy, "The accuracy preset and its measured bounds, as the program prints them.")
      .def("box_side", &pr::scene::box_side, "L [D]")
      .def("initial_gap", &pr::scene::initial_gap, "H0 [D]")
      .def("gap_at", &pr::scene::gap_at, py::arg("phi"), "H at phi [D]")
      .def("wall_speed", &pr::scene::wall_speed, "V0 [D/t]")
      .def("gilabert_number", &pr::scene::gilabert_number)
      .def("kT", &pr::scene::kT, "[k_n D^2]")
      .def("estimated_steps", &gelmech_consolidate::estimated_steps, "The protocol's estimate of the run's steps.")
      .def("estimated_memory_bytes", &pr::estimated_memory_bytes);
  for (const std::string& key : pr::scene_keys()) {
    sc.def_property(
        key.c_str(), [key](const pr::scene& s) { return from_json(pr::to_json(s).at(key)); },
        [key](pr::scene& s, const py::object& v) {
          py::dict d;
          d[py::str(key)] = v;
          update_scene(s, d);
        });
  }

  py::class_<run_result>(m, "RunOutput", "What one run produced (protocol::run_output) and its work folder.")
      .def_property_readonly("scene", [](const run_result& r) { return r.output.parameters; })
      .def_property_readonly("work", [](const run_result& r) { return r.work; })
      .def_property_readonly("dt", [](const run_result& r) { return r.output.dt; })
      .def_property_readonly("dt_critical", [](const run_result& r) { return r.output.dt_critical; })
      .def_property_readonly("critical_mode", [](const run_result& r) { return r.output.critical_mode; })
      .def_property_readonly("side", [](const run_result& r) { return r.output.side; })
      .def_property_readonly("wall_speed", [](const run_result& r) { return r.output.wall_speed; })
      .def_property_readonly("kT", [](const run_result& r) { return r.output.kT; })
      .def_property_readonly("particles", [](const run_result& r) { return r.output.particles; })
      .def_property_readonly("steps", [](const run_result& r) { return r.output.steps; },
                             "steps of this invocation")
      .def_property_readonly("seconds", [](const run_result& r) { return r.output.seconds; })
      .def_property_readonly("resumed_at", [](const run_result& r) { return r.output.resumed_at; })
      .def_property_readonly("complete", [](const run_result& r) { return r.output.complete; })
      .def_property_readonly("snapshots", [](const run_result& r) { return r.output.snapshots; })
      .def("__len__", [](const run_result& r) { return r.output.measurements.size(); })
      .def_property_readonly("measurements", [](const run_result& r) {
        py::list l;
        for (const auto& mm : r.output.measurements) l.append(measurement_dict(mm));
        return l;
      }, "The raw measurement per target phi reached (dicts of numbers and NumPy arrays; a new list per access).")
      .def("measurement", [](const run_result& r, std::size_t k) {
        if (k >= r.output.measurements.size())
          throw_invalid_argument("gelmech.protocol.RunOutput.measurement", "k", k,
                                 ("must be < " + std::to_string(r.output.measurements.size())).c_str());
        return measurement_dict(r.output.measurements[k]);
      }, py::arg("k"))
      .def("evaluate", [](const run_result& r) {
        pr::run_properties p;
        {
          py::gil_scoped_release nogil;
          p = pr::evaluate_run(r.output);
        }
        return properties_dict(p);
      }, "protocol::evaluate_run: per phi z, q, E, yield points, alpha; per run phi_gel, power laws, the Eq. 21 fit.")
      .def("__repr__", [](const run_result& r) {
        return "RunOutput(work='" + r.work + "', phis=" + std::to_string(r.output.measurements.size()) + "/" +
               std::to_string(r.output.parameters.phi_targets.size()) + ", complete=" +
               (r.output.complete ? "True" : "False") + ")";
      });

  m.def(
      "run",
      [](const pr::scene& given, const std::string& work, bool resume, std::optional<std::size_t> max_targets,
         const py::object& progress) {
        const pr::scene scene = given;  // a copy: another Python thread may change `given` while the GIL is released
        scene.validate();
        // Called by the run at every stage: reports to `progress` (if given) and lets Ctrl-C stop the run (the work
        // folder then keeps the last target's checkpoint: resume=True continues).
        pr::progress_callback cb = [&progress](const pr::progress_info& p) {
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          if (!progress.is_none()) {
            py::dict d;
            d["phase"] = p.phase;
            d["steps_done"] = p.steps_done;
            d["steps_remaining"] = p.steps_remaining;
            d["step"] = p.step;
            d["fraction"] = p.fraction();
            progress(d);
          }
        };
        auto r = std::make_unique<run_result>();
        r->work = work;
        {
          py::gil_scoped_release nogil;
          r->output = gelmech_consolidate::run(scene, work, resume, cb, max_targets ? *max_targets : SIZE_MAX);
        }
        return r;
      },
      py::arg("scene"), py::arg("work"), py::kw_only(), py::arg("resume") = false, py::arg("max_targets") = py::none(),
      py::arg("progress") = py::none(),
      "Runs the consolidation experiment of `scene` (gelmech-consolidate's runner for its law and thermostat), "
      "writing raw measurements, snapshots and a checkpoint to the folder `work` after each target phi. "
      "resume=True continues from its checkpoint (verified) and gives the same results; max_targets stops after that "
      "many targets (complete = False). progress(dict) is called at every stage. The GIL is released; Ctrl-C stops "
      "the run with KeyboardInterrupt.");
  m.def(
      "read_run",
      [](const pr::scene& given, const std::string& work) {
        namespace fs = std::filesystem;
        const pr::scene scene = given;
        if (!fs::exists(fs::path(work) / "checkpoint.bin"))
          throw_invalid_argument("gelmech.protocol.read_run", "work", work.c_str(),
                                 "holds no checkpoint.bin (no target of a run of this scene was completed there)");
        auto r = std::make_unique<run_result>();
        r->work = work;
        py::gil_scoped_release nogil;
        r->output = gelmech_consolidate::run(scene, work, true, {}, 0);  // the resume path, computing nothing
        return r;
      },
      py::arg("scene"), py::arg("work"),
      "The measurements a run of `scene` left in `work` (checkpoint and measurement files verified against the scene, "
      "as a resume does), without computing anything.");
  m.def(
      "write_results",
      [](const std::string& out, const py::dict& runs) {
        constexpr const char* where = "gelmech.protocol.write_results";
        std::vector<pr::study_run> study;
        for (auto kv : runs) {
          pr::study_run s;
          s.label = py::str(kv.first).cast<std::string>();
          const auto& r = kv.second.cast<const run_result&>();
          s.work = r.work;
          s.output = r.output;
          study.push_back(std::move(s));
        }
        if (study.empty()) throw_invalid_argument(where, "runs", "{}", "must hold at least one run");
        py::gil_scoped_release nogil;
        for (auto& s : study) s.properties = pr::evaluate_run(s.output);
        gelmech::io::require_replaceable(out, where, "out", pr::is_unmarked_results_folder);
        gelmech::io::staged_directory stage(out);
        pr::write_study(stage.path(), study);
        gelmech::io::require_replaceable(out, where, "out", pr::is_unmarked_results_folder);
        stage.commit();
      },
      py::arg("out"), py::arg("runs"),
      "The results folder of gelmech-consolidate (CSV tables, summary.json; no figures: run scripts/plot_results.py "
      "on it) for runs {label: RunOutput}, written atomically; `out` is replaced only if gelmech made it.");
}

}  // namespace gelmech_py
