# The run report of issue 6 (concord_log_report and tools/plot_run.py) on the log of a short real
# run through tools/launch.sh (a component test: the real processes, 2 s, on its own LCM port). It
# runs alone (RUN_SERIAL) so that the lockstep run is not starved of CPU by other tests.
add_test(NAME test_log_report
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_log_report.sh ${CMAKE_BINARY_DIR})
set_tests_properties(test_log_report PROPERTIES
  LABELS component TIMEOUT 400 RUN_SERIAL TRUE
  ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")

# The figures of the report against closed-form values (test_log_report_figures.sh): the
# end-of-horizon disagreement of three subsystems and the end-effector error, on a synthetic log
# that report_synthetic_log writes (no processes, no network).
add_executable(report_synthetic_log report_synthetic_log.cpp)
target_link_libraries(report_synthetic_log PRIVATE concord_analysis)
concord_warnings(report_synthetic_log)
add_test(NAME test_log_report_figures
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_log_report_figures.sh ${CMAKE_BINARY_DIR})
set_tests_properties(test_log_report_figures PROPERTIES LABELS unit TIMEOUT 120)
