// analysis::linear_fit and analysis::fit_line are gelmech::numerics' (numerics/least_squares.hpp).
#pragma once

#include "gelmech/numerics/least_squares.hpp"

namespace gelmech::analysis {
using numerics::fit_line;
using numerics::linear_fit;
}  // namespace gelmech::analysis
