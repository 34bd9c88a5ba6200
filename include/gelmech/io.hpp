// gelmech io module: reading and writing particle configurations in other engines' formats (LAMMPS data files),
// so that gelmech and the engines it is compared with start from the identical state.
#pragma once

#include "gelmech/io/lammps_data.hpp"
