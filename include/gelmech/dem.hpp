// gelmech DEM module: particles (structure of arrays), box, neighbour list, force terms (gravity, the Langevin
// thermostat, plane walls) and the velocity-Verlet system that integrates them with a compile-time contact law.
#pragma once

#include "gelmech/dem/box.hpp"
#include "gelmech/dem/contact_forces.hpp"
#include "gelmech/dem/force_terms.hpp"
#include "gelmech/dem/langevin.hpp"
#include "gelmech/dem/neighbor_list.hpp"
#include "gelmech/dem/particles.hpp"
#include "gelmech/dem/plane_wall.hpp"
#include "gelmech/dem/system.hpp"
