# Runs one libFuzzer harness: replays the committed corpus (read only: copied to a scratch folder that also takes
# the new units), then fuzzes for SECONDS. Fails on any crash, leak, timeout or sanitizer report (libFuzzer's
# exit code), leaving the reproducer in WORK/artifacts. Inputs: EXE, CORPUS, WORK, SECONDS.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/corpus ${WORK}/artifacts)
file(GLOB seeds ${CORPUS}/*)
file(COPY ${seeds} DESTINATION ${WORK}/corpus)
execute_process(COMMAND ${EXE} -max_total_time=${SECONDS} -print_final_stats=1 -timeout=30 -rss_limit_mb=4096
                        -artifact_prefix=${WORK}/artifacts/ ${WORK}/corpus
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "stat::number_of_executed_units: *([0-9]+)" m "${err}")
set(runs "${CMAKE_MATCH_1}")
file(GLOB found ${WORK}/corpus/*)
list(LENGTH found units)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "fuzzing ${EXE} failed (exit ${rc}) after ${runs} executions; reproducer in "
                      "${WORK}/artifacts:\n${err}")
endif()
message("fuzz ${EXE}: ${runs} executions in ${SECONDS} s, no crash; corpus ${units} units")
