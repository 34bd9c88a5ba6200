// gelmech core: exception types and argument checks, debug assertions, version.
#pragma once

#include "gelmech/core/assert.hpp"
#include "gelmech/core/error.hpp"
#include "gelmech/core/version.hpp"
