// analysis::estimate and analysis::interval are gelmech::numerics' (numerics/estimate.hpp).
#pragma once

#include "gelmech/numerics/estimate.hpp"

namespace gelmech::analysis {
using numerics::estimate;
using numerics::interval;
}  // namespace gelmech::analysis
