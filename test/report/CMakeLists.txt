# The run report of issue 6 (concord_log_report and tools/plot_run.py) on the log of a short real
# run through tools/launch.sh (a component test: the real processes, 2 s, on its own LCM port). It
# runs alone (RUN_SERIAL) so that the lockstep run is not starved of CPU by other tests.
add_test(NAME test_log_report
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_log_report.sh ${CMAKE_BINARY_DIR})
set_tests_properties(test_log_report PROPERTIES
  LABELS component TIMEOUT 400 RUN_SERIAL TRUE
  ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
