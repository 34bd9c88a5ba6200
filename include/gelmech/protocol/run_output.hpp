// What one consolidation run produced: its scene, the derived run constants and the raw measurements per target phi.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gelmech/protocol/consolidation.hpp"
#include "gelmech/protocol/scene.hpp"

namespace gelmech::protocol {

/// What one run produced.
struct run_output {
  scene parameters;
  double dt = 0, side = 0, wall_speed = 0, kT = 0, dt_critical = 0;
  std::string critical_mode;
  std::vector<phi_measurement> measurements;
  std::vector<std::string> snapshots;  ///< files in the work directory, relative to it
  std::vector<std::string> trajectory; ///< the trajectory folder and time series, relative to the work directory
  double seconds = 0;                  ///< wall time of this invocation (a resumed run: only the resumed part)
  std::uint64_t steps = 0;
  std::size_t particles = 0;
  std::size_t resumed_at = 0;          ///< index of the first target computed by this invocation
  bool complete = true;                ///< every target phi was reached (false: stopped early, resume to finish)
};

}  // namespace gelmech::protocol
