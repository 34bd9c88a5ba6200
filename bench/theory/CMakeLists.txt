# theory benchmarks: sigma_33 in closed form vs quadrature (Boost Gauss-Kronrod / tanh-sinh, GSL QAG) at several
# tolerances, reporting ns per evaluation and the achieved relative error.
if(TARGET gelmech::gsl)
  gelmech_add_bench(bench_theory SOURCES bench_theory.cpp LIBS gelmech::gsl)
else()
  gelmech_add_bench(bench_theory SOURCES bench_theory.cpp)
endif()
