# gelmech example programs. Each module's examples live in examples/<module>/ with their own CMakeLists.txt.
find_package(CLI11 CONFIG REQUIRED)
file(GLOB gelmech_example_modules LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS gelmech_example_modules)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# Installed: the programs into bin/, the figure script into share/gelmech/ (gelmech-consolidate finds it there
# relative to its own location, so an installed program never reaches back into the source tree).
if(GELMECH_INSTALL)
  set(gelmech_programs gelmech-theory gelmech-collision gelmech-brownian-gel)
  if(TARGET gelmech-consolidate)
    list(APPEND gelmech_programs gelmech-consolidate gelmech-test-knobs)
  endif()
  install(TARGETS ${gelmech_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT programs)
  install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_results.py DESTINATION ${CMAKE_INSTALL_DATADIR}/gelmech
          COMPONENT programs)
endif()
