// theory::power_law_fit and theory::fit_power_law are gelmech::numerics' (numerics/power_law.hpp): the OLS fit of
// ln y on ln x with standard errors, through numerics::fit_line.
#pragma once

#include "gelmech/numerics/power_law.hpp"

namespace gelmech::theory {
using numerics::fit_power_law;
using numerics::power_law_fit;
}  // namespace gelmech::theory
