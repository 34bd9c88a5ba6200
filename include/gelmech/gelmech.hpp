// gelmech umbrella header: includes every module header.
#pragma once

#include "gelmech/analysis.hpp"
#include "gelmech/contact.hpp"
#include "gelmech/core.hpp"
#include "gelmech/dem.hpp"
#include "gelmech/io.hpp"
#include "gelmech/numerics.hpp"
#include "gelmech/theory.hpp"
