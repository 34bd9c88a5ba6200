# DEM benchmarks: the seed's gel scene against LAMMPS (gelmech-gel-prep, bench_dem_gel, compare_lammps.py;
# see docs/performance.md), Google Benchmark microbenchmarks of the kernels (bench_dem_kernels) and of what each
# piece of the model costs (bench_dem_pieces).
find_package(CLI11 CONFIG REQUIRED)

add_executable(gelmech-gel-prep EXCLUDE_FROM_ALL gel_prep.cpp)
target_link_libraries(gelmech-gel-prep PRIVATE gelmech::dem CLI11::CLI11)
add_dependencies(bench gelmech-gel-prep)

add_executable(bench_dem_gel EXCLUDE_FROM_ALL bench_dem_gel.cpp)
target_link_libraries(bench_dem_gel PRIVATE gelmech::dem CLI11::CLI11)
add_dependencies(bench bench_dem_gel)

gelmech_add_bench(bench_dem_kernels SOURCES bench_dem_kernels.cpp LIBS gelmech::dem)
# What each contact-law piece and thermostat costs on the gel state (issue 10 §4; docs/performance.md, "Model only
# what a scene requires").
gelmech_add_bench(bench_dem_pieces SOURCES bench_dem_pieces.cpp LIBS gelmech::dem)

# The double and the float kernel on the gel state: cost and difference (issue 10, precision; docs/accuracy.md).
add_executable(bench_dem_precision EXCLUDE_FROM_ALL bench_dem_precision.cpp)
target_link_libraries(bench_dem_precision PRIVATE gelmech::dem CLI11::CLI11)
add_dependencies(bench bench_dem_precision)
