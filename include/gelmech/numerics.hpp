// gelmech numerics: the one home of the library's fits and estimates - the Real types it supports, a value with
// its standard error, the least-squares line and the power-law fit with confidence intervals. The analysis and
// theory modules use these (and re-export them under their old names). See docs/numerics.md.
#pragma once

#include "gelmech/numerics/estimate.hpp"
#include "gelmech/numerics/least_squares.hpp"
#include "gelmech/numerics/power_law.hpp"
#include "gelmech/numerics/real.hpp"
