// One translation unit per rolling model, so the program's six (law, thermostat) instantiations compile in parallel.
#include "runners.hpp"

namespace gelmech_consolidate {
gelmech::protocol::run_output run_none(const gelmech::protocol::scene& sc, const std::filesystem::path& work,
                                     bool resume, const gelmech::protocol::progress_callback& progress,
                                     std::size_t max_targets) {
  using namespace gelmech;
  using law = protocol::consolidation_law_no_rolling;
  return sc.brownian ? protocol::run_scene<law, dem::langevin<double>>(sc, work, resume, progress, max_targets)
                     : protocol::run_scene<law, dem::drag<double>>(sc, work, resume, progress, max_targets);
}
}  // namespace gelmech_consolidate
