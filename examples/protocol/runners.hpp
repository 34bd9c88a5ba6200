// The program's runners, one per rolling model (run_seed.cpp, run_reff.cpp, run_none.cpp), and their dispatch.
#pragma once

#include <filesystem>

#include <gelmech/protocol/experiment.hpp>

namespace gelmech_consolidate {
gelmech::protocol::run_output run_seed(const gelmech::protocol::scene&, const std::filesystem::path&, bool,
                                       const gelmech::protocol::progress_callback&, std::size_t);
gelmech::protocol::run_output run_reff(const gelmech::protocol::scene&, const std::filesystem::path&, bool,
                                       const gelmech::protocol::progress_callback&, std::size_t);
gelmech::protocol::run_output run_none(const gelmech::protocol::scene&, const std::filesystem::path&, bool,
                                       const gelmech::protocol::progress_callback&, std::size_t);

inline gelmech::protocol::run_output run(const gelmech::protocol::scene& sc, const std::filesystem::path& work,
                                         bool resume, const gelmech::protocol::progress_callback& progress,
                                         std::size_t max_targets) {
  switch (sc.rolling) {
    case gelmech::protocol::rolling_model::seed: return run_seed(sc, work, resume, progress, max_targets);
    case gelmech::protocol::rolling_model::reff: return run_reff(sc, work, resume, progress, max_targets);
    case gelmech::protocol::rolling_model::none: return run_none(sc, work, resume, progress, max_targets);
  }
  return run_seed(sc, work, resume, progress, max_targets);
}

/// The protocol's estimate of a run's steps from its scene (for the ETA of runs not started yet).
inline double estimated_steps(const gelmech::protocol::scene& sc) {
  using namespace gelmech;
  using drag = dem::drag<double>;
  switch (sc.rolling) {
    case protocol::rolling_model::seed:
      return protocol::consolidation<protocol::consolidation_law<contact::seed_convention>, drag>::estimated_steps(sc);
    case protocol::rolling_model::reff:
      return protocol::consolidation<protocol::consolidation_law<contact::seed_reff_rolling_convention>,
                                     drag>::estimated_steps(sc);
    case protocol::rolling_model::none:
      return protocol::consolidation<protocol::consolidation_law_no_rolling, drag>::estimated_steps(sc);
  }
  return 0;
}
}  // namespace gelmech_consolidate
