// One translation unit per law a scene compiles, so the program's six (law, thermostat) instantiations compile in
// parallel.
#include "runners.hpp"

namespace gelmech_consolidate {
gp::run_output run_with(gp::law_tag<none_law>, const gp::scene& sc, const std::filesystem::path& work, bool resume,
                        const gp::progress_callback& progress, std::size_t max_targets) {
  return run_law<none_law>(sc, work, resume, progress, max_targets);
}
}  // namespace gelmech_consolidate
