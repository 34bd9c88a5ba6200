# DEM examples: two spheres colliding; a small Brownian gel forming.
foreach(ex collision brownian_gel)
  string(REPLACE "_" "-" name ${ex})
  add_executable(gelmech-${name} ${ex}.cpp)
  target_link_libraries(gelmech-${name} PRIVATE gelmech::dem CLI11::CLI11)
endforeach()
add_test(NAME examples/collision COMMAND gelmech-collision)
set_tests_properties(examples/collision PROPERTIES PASS_REGULAR_EXPRESSION "restitution" TIMEOUT 60)
add_test(NAME examples/brownian_gel COMMAND gelmech-brownian-gel --n 300 --steps 4000 --every 1000)
set_tests_properties(examples/brownian_gel PROPERTIES PASS_REGULAR_EXPRESSION "mean coordination" TIMEOUT 120)
add_test(NAME examples/bad_argument COMMAND gelmech-collision --gamma-n -1)
set_tests_properties(examples/bad_argument PROPERTIES WILL_FAIL TRUE TIMEOUT 30)
# Careless input: a negative count is a command-line error (exit 2), not a wrapped 2^64 - 5 that hangs; a volume
# fraction random placement cannot reach is refused (exit 1), not a placement loop without end.
add_test(NAME examples/brownian_gel_negative_n COMMAND gelmech-brownian-gel --n -5)
set_tests_properties(examples/brownian_gel_negative_n PROPERTIES PASS_REGULAR_EXPRESSION "must be an integer >= 0, got -5"
                     TIMEOUT 30)
add_test(NAME examples/brownian_gel_dense COMMAND gelmech-brownian-gel --n 200 --phi 0.45)
set_tests_properties(examples/brownian_gel_dense PROPERTIES PASS_REGULAR_EXPRESSION "phi = 0.45 must lie in \\(0, 0.35\\)"
                     TIMEOUT 30)
# Every program answers --version.
foreach(prog collision brownian-gel)
  add_test(NAME examples/${prog}_version COMMAND gelmech-${prog} --version)
  set_tests_properties(examples/${prog}_version PROPERTIES PASS_REGULAR_EXPRESSION "^gelmech-${prog} [0-9]+\\.[0-9]+\\.[0-9]+" TIMEOUT 30)
endforeach()
