# analysis module tests: every measurement on inputs with a known answer (closed forms, Boost.Math roots of
# analytic curves, statistics of synthetic noise, Poisson points, a Vicsek fractal, clusters against a supercell's
# covering graph, a bonded lattice run through the DEM kernel, which is why gelmech::dem is linked).
gelmech_add_test(analysis
  SOURCES test_stress_strain.cpp test_gelation.cpp test_structure.cpp test_load_bearing.cpp test_power_laws.cpp
          test_lattice_dem.cpp test_clusters.cpp test_volume_profile.cpp
  LIBS gelmech::dem
  LABELS analysis)
