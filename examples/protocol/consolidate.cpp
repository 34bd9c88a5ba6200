// gelmech-consolidate: the seed's consolidation experiment end to end. Builds the scene (a preset, a JSON file,
// command-line overrides), runs the protocol for each attraction F0 and seed (in parallel, one run per job),
// evaluates the analyses and writes the results folder atomically: CSV tables, summary.json, snapshots and figures.
// Interrupted runs continue from their last checkpoint with --resume and give the same results.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#if defined(__linux__)
#include <unistd.h>
#endif

#include <gelmech/protocol/evaluate.hpp>
#include <gelmech/protocol/report.hpp>
#include <gelmech/protocol/scene.hpp>

#include "runners.hpp"

#ifndef GELMECH_PLOT_SCRIPT
#define GELMECH_PLOT_SCRIPT ""
#endif

namespace fs = std::filesystem;
using namespace gelmech;

namespace {

// Progress of all runs on stderr, at most every two seconds, with an ETA from the mean fraction done.
class progress_board {
 public:
  explicit progress_board(std::vector<std::string> labels)
      : labels_(std::move(labels)), done_(labels_.size(), 0.0), t0_(std::chrono::steady_clock::now()) {}
  void update(std::size_t run, double fraction, const std::string& phase, bool force = false) {
    std::lock_guard<std::mutex> lock(m_);
    done_[run] = fraction;
    const double now = seconds();
    if (!force && now - last_ < 2.0) return;
    last_ = now;
    double f = 0;
    for (double d : done_) f += d;
    f /= double(done_.size());
    char eta[64] = "--";
    if (f > 0.01) std::snprintf(eta, sizeof eta, "%.0f s", now * (1 - f) / f);
    std::fprintf(stderr, "[%6.0f s] %5.1f %% done, ETA %s | %s: %s\n", now, 100 * f, eta, labels_[run].c_str(),
                 phase.c_str());
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  std::vector<std::string> labels_;
  std::vector<double> done_;
  std::chrono::steady_clock::time_point t0_;
  double last_ = -1e9;
  std::mutex m_;
};

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
#if defined(__linux__)
  // Runs share the cores (--jobs) and often the machine: libgomp's spinning barriers then slow two threads down
  // by an order of magnitude (docs/dem.md, Threads). libgomp reads OMP_WAIT_POLICY when it is loaded, so the
  // program sets it and re-executes itself once, unless the caller chose a policy.
  if (std::getenv("OMP_WAIT_POLICY") == nullptr) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);  // returns only on failure: then run as we are
  }
#endif
  CLI::App app{"gelmech-consolidate: the seed's consolidation experiment (flocculation, stepwise compression and\n"
               "decompression at each target phi, the structural analyses) with CSV/JSON/figure/snapshot results"};
  std::string preset = "default", scene_file, out = "results", plot_script = GELMECH_PLOT_SCRIPT;
  std::vector<std::string> overrides;
  std::vector<double> F0s{0.005, 0.025};
  int seeds = 1, jobs = 2;
  std::size_t stop_after = 0;
  bool resume = false, no_figures = false, keep_work = false, print_scene = false;
  app.add_option("--preset", preset, "default (reduced N, ~3 min on 2 cores) or paper (N = 20000, 30x30x200 D)")
      ->check(CLI::IsMember({"default", "paper"}))
      ->capture_default_str();
  app.add_option("--scene", scene_file, "JSON scene file (keys as in --print-scene) applied over the preset");
  app.add_option("--set", overrides, "override one scene parameter, key=value (repeatable), e.g. --set n=2000");
  app.add_option("--F0", F0s, "attractions F0/(k_n D), one run each (Table I: 0.005 0.025)")
      ->delimiter(',')
      ->capture_default_str();
  app.add_option("--seeds", seeds, "seeds per attraction (mean and spread over them)")->capture_default_str();
  app.add_option("--out", out, "results folder (replaced atomically when the study completes)")->capture_default_str();
  app.add_option("--jobs", jobs, "runs in parallel")->capture_default_str();
  app.add_flag("--resume", resume, "continue interrupted runs from their checkpoints in <out>.work/");
  app.add_flag("--keep-work", keep_work, "keep <out>.work/ (checkpoints, raw measurements) after success");
  app.add_flag("--no-figures", no_figures, "do not draw the PNG figures");
  app.add_option("--plot-script", plot_script, "figure script (python3 + matplotlib)")->capture_default_str();
  app.add_flag("--print-scene", print_scene, "print the resolved scene as JSON and exit");
  app.add_option("--stop-after", stop_after,
                 "stop each run after this many target phis, keeping <out>.work/ for --resume (0: run to the end)");
  CLI11_PARSE(app, argc, argv);

  try {
    protocol::scene base = preset == "paper" ? protocol::paper_preset() : protocol::scene{};
    if (!scene_file.empty()) base = protocol::read_scene_file(scene_file, base);
    for (const auto& kv : overrides) protocol::apply_override(base, kv);
    if (seeds < 1) throw_invalid_argument("gelmech-consolidate", "--seeds", seeds, "must be >= 1");
    if (jobs < 1) throw_invalid_argument("gelmech-consolidate", "--jobs", jobs, "must be >= 1");
    if (F0s.empty()) throw_invalid_argument("gelmech-consolidate", "--F0", "[]", "must name at least one value");
    std::vector<protocol::scene> scenes;
    std::vector<std::string> labels;
    for (double F0 : F0s)
      for (int s = 0; s < seeds; ++s) {
        protocol::scene sc = base;
        sc.F0 = F0;
        sc.seed = base.seed + static_cast<std::uint64_t>(s);
        sc.validate();
        scenes.push_back(sc);
        labels.push_back("F0_" + fmt(F0) + "_seed_" + std::to_string(sc.seed));
      }
    if (print_scene) {
      std::printf("%s\n", protocol::to_json(scenes.front()).dump(2).c_str());
      return 0;
    }
    while (!out.empty() && out.back() == '/') out.pop_back();
    const fs::path results(out), work = fs::path(out + ".work");
    fs::create_directories(work);
    const auto& s0 = scenes.front();
    std::fprintf(stderr,
                 "gelmech-consolidate: %zu run(s), N = %lld, L = %.3f D, H0 = %.3f D, phi targets", scenes.size(),
                 static_cast<long long>(s0.n), s0.box_side(), s0.initial_gap());
    for (double p : s0.phi_targets) std::fprintf(stderr, " %g", p);
    std::fprintf(stderr, ", rolling %s, Brownian %s\n", protocol::to_string(s0.rolling), s0.brownian ? "on" : "off");

    progress_board board(labels);
    std::vector<protocol::study_run> runs(scenes.size());
    std::vector<std::string> errors(scenes.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
      for (std::size_t k; (k = next.fetch_add(1)) < scenes.size();) {
        try {
          runs[k].label = labels[k];
          runs[k].work = work / labels[k];
          runs[k].output = gelmech_consolidate::run(
              scenes[k], runs[k].work, resume,
              [&, k](const std::string& phase, double f, std::uint64_t) { board.update(k, f, phase); },
              stop_after > 0 ? stop_after : SIZE_MAX);
          board.update(k, 1.0, "done", true);
        } catch (const std::exception& e) {
          errors[k] = e.what();
          board.update(k, 1.0, std::string("failed: ") + e.what(), true);
        }
      }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < std::min<int>(jobs, static_cast<int>(scenes.size())); ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    for (std::size_t k = 0; k < errors.size(); ++k)
      if (!errors[k].empty()) {
        std::fprintf(stderr, "error: run %s: %s\n(completed phis are kept in %s; rerun with --resume)\n",
                     labels[k].c_str(), errors[k].c_str(), work.string().c_str());
        return 1;
      }

    if (std::any_of(runs.begin(), runs.end(), [](const auto& r) { return !r.output.complete; })) {
      std::fprintf(stderr, "stopped after %zu target phi(s) per run as asked; %s keeps the state (--resume)\n",
                   stop_after, work.string().c_str());
      return 3;
    }
    for (auto& r : runs) r.properties = protocol::evaluate_run(r.output);
    io::staged_directory stage(results);
    nlohmann::json extra;
    extra["command"] = [&] {
      std::string c;
      for (int i = 0; i < argc; ++i) c += (i ? " " : "") + std::string(argv[i]);
      return c;
    }();
    extra["wall_seconds"] = board.seconds();
    protocol::write_study(stage.path(), runs, extra);
    bool figures = false;
    std::string figure_note = "not requested";
    if (!no_figures) {
      if (plot_script.empty() || !fs::exists(plot_script)) {
        figure_note = "plot script not found: " + plot_script;
      } else {
        const std::string cmd = "python3 '" + plot_script + "' '" + stage.path().string() + "'";
        const int rc = std::system(cmd.c_str());
        figures = rc == 0;
        figure_note = figures ? "written" : "the plot script failed (exit " + std::to_string(rc) + ")";
      }
      if (!figures) std::fprintf(stderr, "warning: figures: %s\n", figure_note.c_str());
    }
    extra["figures"] = figure_note;
    extra["wall_seconds"] = board.seconds();
    protocol::write_study(stage.path(), runs, extra);  // rewrites the tables and the summary with the figure status
    stage.commit();
    if (!keep_work) fs::remove_all(work);

    // A short report on stdout.
    std::printf("results: %s (%.0f s)\n", results.string().c_str(), board.seconds());
    std::printf("%-22s %8s %7s %10s %10s %10s %10s %8s\n", "run", "phi", "z", "E", "eps_y", "P_Y", "q", "alpha");
    for (const auto& r : runs)
      for (const auto& p : r.properties.phis)
        std::printf("%-22s %8.4f %7.3f %10.4g %10.4g %10.4g %10.4g %8.4f\n", r.label.c_str(), p.phi, p.z_mean, p.E,
                    p.offset_yield_strain, p.offset_yield_stress, p.q, p.alpha_particles);
    for (const auto& r : runs) {
      const auto& f = r.properties.P_Y;
      if (f.ok)
        std::printf("%s: P_Y ~ phi^%.3f +- %.3f (seed: 3.95); ", r.label.c_str(), f.exponent, f.exponent_se);
      else
        std::printf("%s: P_Y fit: %s; ", r.label.c_str(), f.why.c_str());
      if (r.properties.phi_gel_found) std::printf("phi_gel = %.4f", r.properties.phi_gel);
      std::printf("\n");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
