# Output writers (gelmech::io: atomic files, CSV, LAMMPS dump, VTK, GSD). The doctest cases check the files as
# text; three more cases hand them to the real readers (run_reader.py): VTK's vtkXMLPolyDataReader (check_vtk.py),
# LAMMPS' read_dump (read_dump.lmp, compare_dump.py) and the gsd package (check_gsd.py). Those skip (exit 77) when
# the reader is not installed.
gelmech_add_test(output SOURCES test_atomic_file.cpp test_csv.cpp test_lammps_dump.cpp test_vtk.cpp test_gsd.cpp LABELS output)

# The files for the external readers, with the values they must find.
add_executable(output_reader_fixture write_reader_fixture.cpp)
target_link_libraries(output_reader_fixture PRIVATE gelmech::gelmech)
target_include_directories(output_reader_fixture PRIVATE ${GELMECH_TEST_DIR})
target_compile_options(output_reader_fixture PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
add_custom_target(output_tests)  # everything `ctest -L output` runs: cmake --build build --target output_tests
add_dependencies(output_tests test_output output_reader_fixture)
if(TARGET test_output_cxx20)
  add_dependencies(output_tests test_output_cxx20)
endif()

# Found at configure time like the engines' live test; the driver finds the readers at test time.
find_program(GELMECH_OUTPUT_PYTHON3 NAMES python3)
if(GELMECH_OUTPUT_PYTHON3)
  foreach(reader vtk lammps gsd)
    add_test(NAME output/${reader}_reader
      COMMAND ${GELMECH_OUTPUT_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_reader.py ${reader}
              $<TARGET_FILE:output_reader_fixture> ${CMAKE_CURRENT_BINARY_DIR}/readers/${reader})
    set_tests_properties(output/${reader}_reader PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "output;readers")
  endforeach()
endif()
