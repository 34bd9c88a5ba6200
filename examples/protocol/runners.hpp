// The program's runners, one per law a scene compiles (run_seed.cpp, run_reff.cpp, run_none.cpp, so the heavy
// instantiations compile in parallel), chosen through the library's protocol::visit_scene_law.
#pragma once

#include <filesystem>

#include <gelmech/protocol/experiment.hpp>

namespace gelmech_consolidate {
namespace gp = gelmech::protocol;
using seed_law = gp::consolidation_law<gelmech::contact::seed_convention>;
using reff_law = gp::consolidation_law<gelmech::contact::seed_reff_rolling_convention>;
using none_law = gp::consolidation_law_no_rolling;

/// run_scene for one law with the scene's thermostat; defined in run_<law>.cpp.
gp::run_output run_with(gp::law_tag<seed_law>, const gp::scene&, const std::filesystem::path&, bool,
                        const gp::progress_callback&, std::size_t);
gp::run_output run_with(gp::law_tag<reff_law>, const gp::scene&, const std::filesystem::path&, bool,
                        const gp::progress_callback&, std::size_t);
gp::run_output run_with(gp::law_tag<none_law>, const gp::scene&, const std::filesystem::path&, bool,
                        const gp::progress_callback&, std::size_t);

/// The body of each run_with: the scene's thermostat (Langevin when Brownian, else drag).
template <class Law>
gp::run_output run_law(const gp::scene& sc, const std::filesystem::path& work, bool resume,
                       const gp::progress_callback& progress, std::size_t max_targets) {
  using namespace gelmech;
  return sc.brownian ? gp::run_scene<Law, dem::langevin<double>>(sc, work, resume, progress, max_targets)
                     : gp::run_scene<Law, dem::drag<double>>(sc, work, resume, progress, max_targets);
}

inline gp::run_output run(const gp::scene& sc, const std::filesystem::path& work, bool resume,
                          const gp::progress_callback& progress, std::size_t max_targets) {
  return gp::visit_scene_law(sc.rolling,
                             [&](auto law) { return run_with(law, sc, work, resume, progress, max_targets); });
}

/// The protocol's estimate of a run's steps from its scene (for the ETA of runs not started yet).
inline double estimated_steps(const gp::scene& sc) {
  return gp::visit_scene_law(sc.rolling, [&](auto law) {
    using L = typename decltype(law)::type;
    return gp::consolidation<L, gelmech::dem::drag<double>>::estimated_steps(sc);
  });
}
}  // namespace gelmech_consolidate
