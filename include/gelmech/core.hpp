// gelmech core: exception types and argument checks, debug assertions, version, "did you mean".
#pragma once

#include "gelmech/core/assert.hpp"
#include "gelmech/core/error.hpp"
#include "gelmech/core/nearest_name.hpp"
#include "gelmech/core/version.hpp"
