# theory module tests: closed forms against mpmath references (../reference/theory), Boost.Multiprecision,
# and quadrature of the defining integrands. The GSL backend test links gelmech::gsl.
gelmech_add_test(theory
  SOURCES test_kinematics.cpp test_sliding.cpp test_rolling.cpp test_angular_integrals.cpp test_stress.cpp
          test_chain_scaling.cpp test_yield_stress.cpp test_fit.cpp
  LABELS theory)
if(TARGET gelmech::gsl)
  gelmech_add_test(theory_gsl SOURCES test_gsl.cpp LIBS gelmech::gsl LABELS theory)
endif()
