# analysis module tests: every measurement on inputs with a known answer (closed forms, Boost.Math roots of
# analytic curves, statistics of synthetic noise).
gelmech_add_test(analysis
  SOURCES test_stress_strain.cpp test_gelation.cpp
  LABELS analysis)
