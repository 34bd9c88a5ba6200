# protocol module tests: the scene, the initial configuration, the protocol on a tiny network (static
# equilibrium, checkpoint round trip) and the evaluation on measurements with a known answer.
if(NOT TARGET gelmech::protocol)
  return()
endif()
gelmech_add_test(protocol SOURCES test_protocol.cpp test_integrity.cpp test_accuracy.cpp test_columns.cpp LIBS gelmech::protocol LABELS protocol TIMEOUT 600)
