// One consolidation run of a scene, end to end, with its work directory: the law and thermostat the scene needs
// are chosen at compile time per instantiation (run_scene<Law, Thermostat>) or by the scene at run time (run_scene,
// which instantiates only the combinations a scene can name). After each target phi the raw measurement
// (phi_<k>.json), the snapshots (LAMMPS dump and VTK .vtp) and a checkpoint are written to the work directory,
// atomically, and, if the scene asks for them, a trajectory and a time series as the run goes (trajectory.hpp);
// inside a target a checkpoint is written every checkpoint_every seconds of wall time (at the stages' safe points:
// exact, the run is the same with or without them). A run started with resume = true continues from the last
// checkpoint and gives the same results, after verifying the checkpoint and every measurement file (checksums, the
// run's identity: checkpoint.hpp, integrity.hpp).
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gelmech/dem/langevin.hpp"
#include "gelmech/io/atomic_file.hpp"
#include "gelmech/io/lammps_dump.hpp"
#include "gelmech/io/vtk.hpp"
#include "gelmech/protocol/checkpoint.hpp"
#include "gelmech/protocol/consolidation.hpp"
#include "gelmech/protocol/measurement_json.hpp"
#include "gelmech/protocol/run_output.hpp"
#include "gelmech/protocol/scene.hpp"
#include "gelmech/protocol/trajectory.hpp"

namespace gelmech::protocol {

namespace detail {
inline std::string phi_file(std::size_t k) { return "phi_" + std::to_string(k) + ".json"; }
inline std::string snapshot_stem(std::size_t k, double phi) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "snapshot_%zu_phi%.4f", k, phi);
  return buf;
}
}  // namespace detail

/// max_targets: stop after computing this many target phis in this invocation (the rest is left to a resume).
template <class Law, class Thermostat>
run_output run_scene(const scene& sc, const std::filesystem::path& work, bool resume,
                     const progress_callback& progress = {}, std::size_t max_targets = SIZE_MAX) {
  namespace fs = std::filesystem;
  using C = consolidation<Law, Thermostat>;
  const auto t0 = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(work, ec);
  if (ec) throw runtime_error("gelmech::protocol::run_scene: cannot create " + work.string() + ": " + ec.message());
  const fs::path ck = work / "checkpoint.bin";
  const run_identity id = identity_of<Law, Thermostat>(sc);
  run_output out;
  out.parameters = sc;
  std::unique_ptr<C> c;
  std::vector<std::string> checksums;  // of the measurement files written so far, recorded in each checkpoint
  std::optional<std::uint64_t> resumed_step;
  if (resume && fs::exists(ck)) {
    auto saved = read_checkpoint<C>(ck.string(), sc);
    for (std::size_t k = 0; k < saved.state.next_target; ++k)
      out.measurements.push_back(
          read_measurement_file(work / detail::phi_file(k), k, id, saved.measurement_checksums[k]));
    checksums = std::move(saved.measurement_checksums);
    c = std::make_unique<C>(sc, saved.state, progress);
    for (const auto& m : out.measurements) c->note_done(m.costs, m.loading.size() > 3);
    out.resumed_at = saved.state.next_target;
    resumed_step = saved.state.step;
  } else {
    c = std::make_unique<C>(sc, progress);
  }
  trajectory_recorder recorder(sc, work, resumed_step, c->dt());
  using system_type = typename C::system_type;
  if (sc.snapshot_every > 0)
    c->observe(sc.snapshot_every, [&](const system_type& s, const run_sample& r) { recorder.frame(s, r); });
  if (sc.log_every > 0)
    c->observe(sc.log_every, [&](const system_type& s, const run_sample& r) { recorder.log(s, r); });
  if (!resumed_step) c->observe_now("start");  // step 0 (a resumed run has it already)
  out.trajectory = recorder.files();
  out.dt = c->dt();
  out.side = c->side();
  out.wall_speed = sc.wall_speed();
  out.kT = sc.kT();
  const auto lim = c->system().time_step_limit();
  out.dt_critical = lim.dt_critical;
  out.critical_mode = lim.mode;
  out.particles = c->system().state().size();
  // Inside a target, a checkpoint at the first safe point checkpoint_every seconds after the last one: exact (it
  // does not change the run), so a long target interrupted loses at most that much work.
  auto last_checkpoint = std::chrono::steady_clock::now();
  if (sc.checkpoint_every > 0)
    c->on_safe_point([&](const C& run) {
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last_checkpoint).count() < sc.checkpoint_every) return;
      write_checkpoint<C>(ck.string(), sc, run.save(), checksums);
      last_checkpoint = std::chrono::steady_clock::now();
    });
  const std::uint64_t step_start = c->system().step_count();
  std::size_t computed = 0;
  while (!c->finished() && computed++ < max_targets) {
    const std::size_t k = c->next_target();
    phi_measurement m = c->advance();
    if (sc.snapshot) {
      const std::string stem = detail::snapshot_stem(k, m.phi);
      const auto& d = c->system().domain();
      io::write_lammps_dump(work / (stem + ".dump"), m.step, m.snapshot, d, m.snapshot_coordination);
      io::write_vtp(work / (stem + ".vtp"), m.snapshot, m.snapshot_coordination);
    }
    checksums.push_back(write_measurement_file(work / detail::phi_file(k), m, k, id));
    const auto st = c->checkpoint();
    write_checkpoint<C>(ck.string(), sc, st, checksums);
    last_checkpoint = std::chrono::steady_clock::now();
    m.snapshot = {};  // the files hold it
    out.measurements.push_back(std::move(m));
  }
  out.complete = c->finished();
  for (std::size_t k = 0; k < out.measurements.size(); ++k)
    if (sc.snapshot)
      for (const char* ext : {".dump", ".vtp"})
        out.snapshots.push_back(detail::snapshot_stem(k, out.measurements[k].phi) + ext);
  out.steps = c->system().step_count() - step_start;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

/// The scene's own law and thermostat: rolling none / seed / reff, Brownian (Langevin) or not (drag only).
inline run_output run_scene(const scene& sc, const std::filesystem::path& work, bool resume,
                            const progress_callback& progress = {}, std::size_t max_targets = SIZE_MAX) {
  return visit_scene_law(sc.rolling, [&](auto law) {
    using L = typename decltype(law)::type;
    return sc.brownian ? run_scene<L, dem::langevin<double>>(sc, work, resume, progress, max_targets)
                       : run_scene<L, dem::drag<double>>(sc, work, resume, progress, max_targets);
  });
}

}  // namespace gelmech::protocol
