// gelmech DEM module: particles (structure of arrays), box, neighbour list, Langevin thermostat and the
// velocity-Verlet system that integrates them with a compile-time contact law.
#pragma once

#include "gelmech/dem/box.hpp"
#include "gelmech/dem/contact_forces.hpp"
#include "gelmech/dem/langevin.hpp"
#include "gelmech/dem/neighbor_list.hpp"
#include "gelmech/dem/particles.hpp"
#include "gelmech/dem/system.hpp"
