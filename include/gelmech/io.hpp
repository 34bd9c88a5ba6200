// gelmech io module: atomic files and staged result folders, CSV tables, and particle configurations in other
// programs' formats (LAMMPS data, dump and dump-local files, VTK .vtp/.pvd for ParaView and OVITO, GSD
// trajectories), so that gelmech, the engines it is compared with and the viewers read the same state.
#pragma once

#include "gelmech/io/atomic_file.hpp"
#include "gelmech/io/csv.hpp"
#include "gelmech/io/gsd.hpp"
#include "gelmech/io/lammps_data.hpp"
#include "gelmech/io/lammps_dump.hpp"
#include "gelmech/io/owned_directory.hpp"
#include "gelmech/io/particle_column.hpp"
#include "gelmech/io/vtk.hpp"
