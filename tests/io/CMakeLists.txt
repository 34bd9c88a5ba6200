gelmech_add_test(io SOURCES test_lammps_data.cpp)

# LAMMPS reading our files: compiled in when lmp is installed, otherwise listed by ctest as skipped.
find_program(GELMECH_LMP lmp)
if(GELMECH_LMP)
  foreach(t test_io test_io_cxx20)
    if(TARGET ${t})
      target_compile_definitions(${t} PRIVATE GELMECH_LMP="${GELMECH_LMP}")
    endif()
  endforeach()
else()
  add_test(NAME io/lammps_reads_our_files COMMAND sh -c "echo 'lmp (LAMMPS) not installed: skipped'; exit 77")
  set_tests_properties(io/lammps_reads_our_files PROPERTIES SKIP_RETURN_CODE 77 LABELS io)
endif()
