// gelmech-consolidate: the seed's consolidation experiment end to end. Builds the scene (a preset, a JSON file,
// command-line overrides), runs the protocol for each attraction F0 and seed (in parallel, one run per job),
// evaluates the analyses and writes the results folder atomically: CSV tables, summary.json, snapshots and figures.
// Interrupted runs continue from their last checkpoint with --resume and give the same results.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#if defined(__linux__)
#include <unistd.h>
#endif

#include <gelmech/io/owned_directory.hpp>
#include <gelmech/protocol/build.hpp>
#include <gelmech/protocol/evaluate.hpp>
#include <gelmech/protocol/report.hpp>
#include <gelmech/protocol/scene.hpp>

#include "../common/program.hpp"
#include "runners.hpp"

#ifndef GELMECH_PLOT_SCRIPT
#define GELMECH_PLOT_SCRIPT ""
#endif
#ifndef GELMECH_INSTALLED_PLOT_SCRIPT
#define GELMECH_INSTALLED_PLOT_SCRIPT ""
#endif

namespace fs = std::filesystem;
using namespace gelmech;
using namespace gelmech_programs;

namespace {

// Progress of all runs on stderr, at most every two seconds. The ETA comes from measured rates: each run reports
// the steps it did and an estimate of those left (protocol::progress_info); its own measured step rate turns them
// into seconds, and the runs still to come are scheduled onto the free jobs (longest first) like the study does.
class progress_board {
 public:
  // prior_steps: the protocol's estimate of each run's steps from its scene alone.
  progress_board(std::vector<std::string> labels, const std::vector<double>& prior_steps, int jobs)
      : labels_(std::move(labels)), runs_(labels_.size()), jobs_(std::max(1, jobs)),
        t0_(std::chrono::steady_clock::now()) {
    for (std::size_t k = 0; k < runs_.size(); ++k) runs_[k].prior = prior_steps[k];
  }
  void start(std::size_t run) {
    std::lock_guard<std::mutex> lock(m_);
    runs_[run].started = seconds_locked();
  }
  void update(std::size_t run, const protocol::progress_info& p) {
    std::lock_guard<std::mutex> lock(m_);
    auto& r = runs_[run];
    if (r.first_steps < 0) {  // the first report of this invocation: steps before it were done earlier (resume)
      r.first_steps = p.steps_done;
      r.first_time = seconds_locked();
    }
    r.done = p.steps_done;
    r.left = p.steps_remaining;
    r.time = seconds_locked();
    r.samples.emplace_back(r.time, r.done);
    while (r.samples.size() > 2 && r.time - r.samples[1].first >= window_seconds) r.samples.pop_front();
    print(run, p.phase, false);
  }
  void finish(std::size_t run, const std::string& what) {
    std::lock_guard<std::mutex> lock(m_);
    runs_[run].finished = true;
    runs_[run].left = 0;
    print(run, what, true);
  }
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  struct run_progress {
    double started = -1, first_time = 0, time = 0, first_steps = -1, done = 0, left = 0, prior = 0;
    bool finished = false;
    std::deque<std::pair<double, double>> samples;  // (time, steps done) over the last window_seconds
  };
  // The step rate is measured over the last half minute: it follows the machine's load (other runs finishing,
  // other programs) rather than the average since the start.
  static constexpr double window_seconds = 30;
  double seconds_locked() const { return seconds(); }
  // Remaining seconds of the study, or < 0 when no rate has been measured yet.
  double eta() const {
    double rate_sum = 0, ratio_sum = 0;
    int rated = 0, active = 0;
    std::vector<double> left;  // seconds left per unfinished run
    for (const auto& r : runs_) {
      if (r.finished || r.first_steps < 0) continue;
      const double dt = r.time - r.samples.front().first, ds = r.done - r.samples.front().second;
      if (dt > 1 && ds > 0) {
        rate_sum += ds / dt;
        ++rated;
      }
      left.push_back(r.left);
      if (r.prior > 0) ratio_sum += (r.done + r.left) / r.prior;
      ++active;
    }
    if (rated == 0) return -1;
    const double rate = rate_sum / rated;  // steps per second of one run on one job
    for (double& l : left) l /= rate;
    // Runs not started yet: their scene's estimate, corrected by how the running runs' estimates compare with
    // their scenes' (the protocol's estimate is a rough one; the running runs have measured better).
    const double ratio = active > 0 && ratio_sum > 0 ? ratio_sum / active : 1.0;
    for (const auto& r : runs_)
      if (!r.finished && r.first_steps < 0) left.push_back(r.prior * ratio / rate);
    // Longest first onto the job slots; the study ends with the last slot.
    std::sort(left.rbegin(), left.rend());
    std::vector<double> slot(static_cast<std::size_t>(jobs_), 0.0);
    for (double t : left) *std::min_element(slot.begin(), slot.end()) += t;
    return *std::max_element(slot.begin(), slot.end());
  }
  void print(std::size_t run, const std::string& phase, bool force) {
    const double now = seconds_locked();
    if (!force && now - last_ < 2.0) return;
    last_ = now;
    double done = 0, total = 0;
    for (const auto& r : runs_) {
      done += r.finished ? 1.0 : (r.done + r.left > 0 ? r.done / (r.done + r.left) : 0.0);
      total += 1;
    }
    char text[64] = "--";
    const double e = eta();
    if (e >= 0) std::snprintf(text, sizeof text, "%.0f s", e);
    std::fprintf(stderr, "[%6.0f s] %5.1f %% done, ETA %s | %s: %s\n", now, 100 * done / total, text,
                 labels_[run].c_str(), phase.c_str());
  }

  std::vector<std::string> labels_;
  std::vector<run_progress> runs_;
  int jobs_;
  std::chrono::steady_clock::time_point t0_;
  double last_ = -1e9;
  std::mutex m_;
};

// The exact value in its shortest round-trip form: two different attractions never share a label (and a folder).
std::string exact(double v) { return gelmech::detail::format_value(v); }

std::string joined(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ",") + exact(x);
  return s;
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
  std::string preset = "default", accuracy_name = "balanced", scene_file, out = "results",
              plot_script = default_data_file(GELMECH_INSTALLED_PLOT_SCRIPT, GELMECH_PLOT_SCRIPT);
  std::vector<std::string> overrides;
  std::vector<double> F0s{0.005, 0.025};
  int seeds = 1, jobs = 2;
  std::size_t stop_after = 0;
  bool resume = false, no_figures = false, keep_work = false, print_scene = false;
  app.add_option("--preset", preset,
                 "default (reduced N, ~1 min on 2 cores) or paper (N = 20000, 30x30x200 D, ~30 min at --accuracy fast)")
      ->check(CLI::IsMember({"default", "paper"}))
      ->capture_default_str();
  app.add_option("--accuracy", accuracy_name,
                 "numerical accuracy: fast, balanced or accurate (docs/accuracy.md: each one's measured error; a "
                 "knob changed by --scene or --set makes the run custom)")
      ->check(CLI::IsMember({"fast", "balanced", "accurate"}))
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
                 "stop each run after this many target phis, keeping <out>.work/ for --resume (0: run to the end)")
      ->check(non_negative_integer());
  app.set_version_flag("--version", std::string("gelmech-consolidate ") + gelmech::version_string);
  app.footer("Exit codes: 0 done; 1 bad input or a failed run; 2 bad command line; 3 stopped early (--stop-after);\n"
             "4 results written but the figure script failed.");
  if (const int rc = gelmech_programs::parse_command_line(app, argc, argv); rc >= 0) return rc;

  try {
    // The scene: preset, then the accuracy preset's knobs, then the file, then --set; which keys were stated
    // explicitly decides the attraction's one source of truth below.
    std::set<std::string> stated;
    protocol::scene base = preset == "paper" ? protocol::paper_preset() : protocol::scene{};
    protocol::apply_accuracy(base, protocol::accuracy_from(accuracy_name));
    if (!scene_file.empty()) base = protocol::read_scene_file(scene_file, base, &stated);
    for (const auto& kv : overrides) protocol::apply_override(base, kv, &stated);
    if (seeds < 1) throw_invalid_argument("gelmech-consolidate", "--seeds", seeds, "must be >= 1");
    if (jobs < 1) throw_invalid_argument("gelmech-consolidate", "--jobs", jobs, "must be >= 1");
    if (F0s.empty()) throw_invalid_argument("gelmech-consolidate", "--F0", "[]", "must name at least one value");
    // F0: an explicit value wins over the default list; an explicit pair that disagrees is an error.
    const bool F0_option = app.count("--F0") > 0, F0_scene = stated.count("F0") > 0;
    if (F0_option && F0_scene && !(F0s.size() == 1 && F0s[0] == base.F0))
      throw_invalid_argument("gelmech-consolidate", "--F0", joined(F0s),
                             ("conflicts with F0 = " + exact(base.F0) +
                              " stated by the scene file or --set; state the attraction once")
                                 .c_str());
    if (F0_scene && !F0_option) F0s = {base.F0};
    for (std::size_t a = 0; a < F0s.size(); ++a)
      for (std::size_t b = 0; b < a; ++b)
        if (F0s[a] == F0s[b])
          throw_invalid_argument("gelmech-consolidate", "--F0", joined(F0s),
                                 ("names " + exact(F0s[a]) + " twice (two runs would share one folder)").c_str());
    std::vector<protocol::scene> scenes;
    std::vector<std::string> labels;
    for (double F0 : F0s)
      for (int s = 0; s < seeds; ++s) {
        protocol::scene sc = base;
        sc.F0 = F0;
        if (base.seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(s))
          throw_invalid_argument("gelmech-consolidate", "seed", base.seed,
                                 ("leaves no room for " + std::to_string(seeds) + " consecutive seeds").c_str());
        sc.seed = base.seed + static_cast<std::uint64_t>(s);
        sc.validate();
        scenes.push_back(sc);
        labels.push_back("F0_" + exact(F0) + "_seed_" + std::to_string(sc.seed));
      }
    // A scene too large for this machine is refused before any allocation (a bare std::bad_alloc says nothing).
#if defined(__linux__)
    {
      const double phys = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
      const double need = protocol::estimated_memory_bytes(base) * double(std::min<std::size_t>(
                                                                      std::size_t(jobs), scenes.size()));
      if (phys > 0 && need > phys) {
        char why[200];
        std::snprintf(why, sizeof why, "needs about %.3g GiB for %zu run(s) at a time (4 KiB per particle), this "
                      "machine has %.3g GiB", need / 1073741824.0, std::min<std::size_t>(std::size_t(jobs),
                      scenes.size()), phys / 1073741824.0);
        throw_invalid_argument("gelmech-consolidate", "n", base.n, why);
      }
    }
#endif
    if (print_scene) {
      std::printf("%s\n", protocol::to_json(scenes.front()).dump(2).c_str());
      return exit_ok;
    }

    // The folders, checked before any simulation: --out is replaced only if gelmech made it (or it is absent or
    // empty); its work folder likewise; --resume needs a work folder to resume from.
    while (out.size() > 1 && out.back() == '/') out.pop_back();
    const fs::path results = fs::path(out).lexically_normal();
    const std::string leaf = results.filename().string();
    if (out.empty() || leaf.empty() || leaf == "." || leaf == "..")
      throw_invalid_argument("gelmech-consolidate", "--out", out, "must name a folder (not '.', '..' or '/')");
    const fs::path work = fs::path(results.string() + ".work");
    io::require_replaceable(results, "gelmech-consolidate", "--out", protocol::is_unmarked_results_folder);
    io::require_replaceable(work, "gelmech-consolidate", "--out's work folder");
    if (resume && io::ownership_of(work) != io::ownership::owned)
      throw_invalid_argument("gelmech-consolidate", "--resume", work.string(),
                             "holds nothing to resume (no work folder of an interrupted study); run without --resume");
    for (const auto& stale : io::remove_stale_stages(results))
      std::fprintf(stderr, "gelmech-consolidate: removed %s, left by a process that no longer runs\n",
                   stale.string().c_str());
    fs::create_directories(work);
    io::mark_owned(work, "work");
    const auto& s0 = scenes.front();
    std::fprintf(stderr,
                 "gelmech-consolidate: %zu run(s), N = %lld, L = %.3f D, H0 = %.3f D, phi targets", scenes.size(),
                 static_cast<long long>(s0.n), s0.box_side(), s0.initial_gap());
    for (double p : s0.phi_targets) std::fprintf(stderr, " %g", p);
    std::fprintf(stderr, ", rolling %s, Brownian %s\n", protocol::to_string(s0.rolling), s0.brownian ? "on" : "off");
    std::fprintf(stderr, "gelmech-consolidate: %s\n", protocol::describe_accuracy(s0).c_str());
    if (resume)
      for (const auto& l : labels)
        if (!fs::exists(work / l / "checkpoint.bin"))
          std::fprintf(stderr, "gelmech-consolidate: %s has no checkpoint (it did not reach its first target): it "
                               "starts from the beginning\n", l.c_str());

    std::vector<double> priors;
    for (const auto& sc : scenes) priors.push_back(gelmech_consolidate::estimated_steps(sc));
    progress_board board(labels, priors, std::min<int>(jobs, static_cast<int>(scenes.size())));
    std::vector<protocol::study_run> runs(scenes.size());
    std::vector<std::string> errors(scenes.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&]() {
      for (std::size_t k; (k = next.fetch_add(1)) < scenes.size();) {
        try {
          runs[k].label = labels[k];
          runs[k].work = work / labels[k];
          board.start(k);
          runs[k].output = gelmech_consolidate::run(
              scenes[k], runs[k].work, resume, [&, k](const protocol::progress_info& p) { board.update(k, p); },
              stop_after > 0 ? stop_after : SIZE_MAX);
          board.finish(k, "done");
        } catch (const std::exception& e) {
          errors[k] = e.what();
          board.finish(k, std::string("failed: ") + e.what());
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
        return exit_error;
      }

    if (std::any_of(runs.begin(), runs.end(), [](const auto& r) { return !r.output.complete; })) {
      std::fprintf(stderr, "stopped after %zu target phi(s) per run as asked; %s keeps the state (--resume)\n",
                   stop_after, work.string().c_str());
      return exit_stopped;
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
        // No shell: the paths go to python3 as arguments, whatever characters they hold.
        const std::string why = run_program({"python3", plot_script, stage.path().string()});
        figures = why.empty();
        figure_note = figures ? "written" : "the plot script " + why;
      }
      if (!figures) std::fprintf(stderr, "warning: figures: %s\n", figure_note.c_str());
    }
    extra["figures"] = figure_note;
    extra["plot_script"] = no_figures ? std::string() : plot_script;
    extra["wall_seconds"] = board.seconds();
    protocol::write_study(stage.path(), runs, extra);  // rewrites the tables and the summary with the figure status
    // Checked again: the folder may have changed during the study.
    io::require_replaceable(results, "gelmech-consolidate", "--out", protocol::is_unmarked_results_folder);
    stage.commit();
    if (!keep_work) fs::remove_all(work);

    // A short report on stdout.
    std::printf("results: %s (%.0f s)\n", results.string().c_str(), board.seconds());
    protocol::print_phi_table(stdout, runs);
    for (const auto& r : runs) {
      const auto& f = r.properties.P_Y;
      if (f.ok)
        std::printf("%s: P_Y ~ phi^%.3f +- %.3f (seed: 3.95); ", r.label.c_str(), f.exponent, f.exponent_se);
      else
        std::printf("%s: P_Y fit: %s; ", r.label.c_str(), f.why.c_str());
      if (r.properties.phi_gel_found) std::printf("phi_gel = %.4f", r.properties.phi_gel);
      std::printf("\n");
    }
    std::printf("%s\n", protocol::describe_accuracy(scenes.front()).c_str());
    if (!figures && !no_figures) return exit_figures_failed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return exit_error;
  }
  return exit_ok;
}
