// gelmech-test-knobs: the cost and the error of the test stage's settings, measured on identical states. Runs the
// consolidation experiment on a base scene; at every target phi, after the compression and the free-wall
// relaxation, the relaxed state is saved and tested once per variant (a set of scene keys that only the test
// reads: the equilibrium criterion, the hold method, the increments, the probes, the time step of the test), each
// from that same state; then the base run goes on with its own test. Comparing the variants state by state leaves
// out the chaos of the compression, which in whole runs hides a knob's effect below the seed scatter
// (docs/accuracy.md). Writes <out>/tests.csv: per run, target and variant, the measured properties and the test's
// steps and seconds.
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <gelmech/core/version.hpp>
#include <gelmech/io/atomic_file.hpp>
#include <gelmech/io/csv.hpp>
#include <gelmech/protocol/consolidation.hpp>
#include <gelmech/protocol/evaluate.hpp>
#include <gelmech/protocol/scene.hpp>

#include "../common/program.hpp"

using namespace gelmech;
using namespace gelmech_programs;

namespace {

struct variant {
  std::string name;
  nlohmann::json set;
};

// Keys a variant may change: those the test stage reads (every other key shapes the state being tested).
const std::vector<std::string>& test_keys() {
  static const std::vector<std::string> keys{
      "strain_increment", "max_test_strain", "beyond_yield", "offset", "probe_every", "unload_increment",
      "recovery_tolerance", "increment_speed", "test_damp", "equilibrium_rtol", "equilibrium_atol",
      "equilibrium_window", "max_hold_steps", "hold_method", "dt_fraction", "skin", "threads", "gel_stress"};
  return keys;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"gelmech-test-knobs: the test stage's settings compared on identical relaxed states"};
  app.set_version_flag("--version", std::string("gelmech-test-knobs ") + gelmech::version_string);
  app.footer("Exit codes: 0 done; 1 bad input or a failed run; 2 bad command line.");
  std::string variants_file, out = "test_knobs";
  std::vector<std::string> overrides;
  std::vector<double> F0s{0.005, 0.025};
  int seeds = 3, jobs = 2;
  app.add_option("--variants", variants_file,
                 "JSON: {\"variants\": [{\"name\": ..., \"set\": {key: value, ...}}, ...]} (test-stage keys only)")
      ->required();
  app.add_option("--set", overrides, "override one key of the base scene, key=value (repeatable)");
  app.add_option("--F0", F0s, "attractions")->delimiter(',')->capture_default_str();
  app.add_option("--seeds", seeds, "seeds per attraction")->capture_default_str();
  app.add_option("--jobs", jobs, "runs in parallel")->capture_default_str();
  app.add_option("--out", out, "folder for tests.csv")->capture_default_str();
  if (const int rc = gelmech_programs::parse_command_line(app, argc, argv); rc >= 0) return rc;
  try {
    if (seeds < 1) throw_invalid_argument("gelmech-test-knobs", "--seeds", seeds, "must be >= 1");
    if (jobs < 1) throw_invalid_argument("gelmech-test-knobs", "--jobs", jobs, "must be >= 1");
    std::ifstream in(variants_file);
    const auto spec = nlohmann::json::parse(in, nullptr, false, true);
    if (spec.is_discarded() || !spec.contains("variants") || !spec["variants"].is_array())
      throw_invalid_argument("gelmech-test-knobs", "--variants", variants_file, "is not a JSON file with variants");
    std::vector<variant> vs;
    for (const auto& v : spec["variants"]) {
      variant x{v.at("name").get<std::string>(), v.value("set", nlohmann::json::object())};
      for (auto it = x.set.begin(); it != x.set.end(); ++it)
        if (std::find(test_keys().begin(), test_keys().end(), it.key()) == test_keys().end())
          throw_invalid_argument("gelmech-test-knobs", "variant key", it.key(),
                                 ("of variant " + x.name + " is not read by the test stage").c_str());
      vs.push_back(std::move(x));
    }
    protocol::scene base;
    for (const auto& kv : overrides) protocol::apply_override(base, kv);
    if (base.rolling != protocol::rolling_model::seed || !base.brownian)
      throw_invalid_argument("gelmech-test-knobs", "scene", "rolling/brownian",
                             "must be the seed's (rolling = seed, brownian = true)");
    std::vector<protocol::scene> runs;
    for (double F0 : F0s)
      for (int s = 0; s < seeds; ++s) {
        protocol::scene sc = base;
        sc.F0 = F0;
        sc.seed = base.seed + static_cast<std::uint64_t>(s);
        sc.snapshot = 0;
        sc.validate();
        runs.push_back(sc);
      }
    using law = protocol::consolidation_law<contact::seed_convention>;
    using run_t = protocol::consolidation<law, dem::langevin<double>>;
    io::csv_table table("tests", {"run", "F0", "seed", "phi_target", "variant", "phi", "z_mean", "gelled", "E",
                                  "yield_strain_offset", "yield_stress_offset", "yield_strain_decompression",
                                  "alpha_particles", "holds", "holds_unconverged", "test_steps", "test_seconds"});
    std::mutex m_table;
    std::vector<std::string> errors(runs.size());
    std::atomic<std::size_t> next{0};
    auto worker = [&] {
      for (std::size_t k; (k = next.fetch_add(1)) < runs.size();) {
        try {
          const auto& sc = runs[k];
          const std::string label = "F0_" + gelmech::detail::format_value(sc.F0) + "_seed_" + std::to_string(sc.seed);
          run_t c(sc);
          while (!c.finished()) {
            protocol::phi_measurement m = c.prepare();
            const auto st = c.save();
            for (const auto& v : vs) {
              protocol::scene sv = sc;
              protocol::apply_json(sv, v.set);
              run_t cv(sv, st);
              protocol::phi_measurement mv = m;
              cv.complete(mv);
              protocol::run_output ro;
              ro.parameters = sv;
              ro.side = sv.box_side();
              const auto p = protocol::evaluate_phi(mv, ro);
              const double steps = double(mv.costs.steps()), secs = mv.costs.seconds();
              std::lock_guard<std::mutex> lock(m_table);
              table.add_row({label, sc.F0, double(sc.seed), m.phi_target, v.name, p.phi, p.z_mean, double(p.gelled),
                             p.E, p.offset_yield_strain, p.offset_yield_stress, p.decompression_yield_strain,
                             p.alpha_particles, double(p.holds), double(p.holds_unconverged), steps, secs});
              std::fprintf(stderr, "%s phi %.3g %-18s E %.4g eps_y %.4g steps %.0f (%.1f s)\n", label.c_str(),
                           m.phi_target, v.name.c_str(), p.E, p.offset_yield_strain, steps, secs);
            }
            c.complete(m);
          }
        } catch (const std::exception& e) {
          errors[k] = e.what();
        }
      }
    };
    std::vector<std::thread> pool;
    for (int j = 0; j < std::min<int>(jobs, static_cast<int>(runs.size())); ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    for (std::size_t k = 0; k < errors.size(); ++k)
      if (!errors[k].empty()) {
        std::fprintf(stderr, "error: run %zu: %s\n", k, errors[k].c_str());
        return exit_error;
      }
    std::filesystem::create_directories(out);
    table.save(std::filesystem::path(out) / "tests.csv");
    std::printf("wrote %s/tests.csv (%zu runs x %zu variants)\n", out.c_str(), runs.size(), vs.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return exit_error;
  }
  return exit_ok;
}
