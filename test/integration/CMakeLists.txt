# Integration tests: the real processes launched by tools/launch.sh, each test on its own LCM port
# (docs/running.md). They run alone (RUN_SERIAL): the realtime one needs the CPU it asks for.
add_executable(integration_log_probe log_probe.cpp)
target_link_libraries(integration_log_probe PRIVATE concord_analysis)
concord_warnings(integration_log_probe)

foreach(script test_launch_lockstep test_launch_realtime_solver_death
               test_launch_sequential_dispatch)
  add_test(NAME ${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh)
  set_tests_properties(${script} PROPERTIES
    LABELS integration TIMEOUT 300 RUN_SERIAL TRUE
    ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()

# The distributed scenarios (distributed.sh): quadruped (2 solvers) and with the arm (3 solvers, up to
# a few minutes of wall clock on 2 cores).
foreach(script test_launch_distributed test_launch_arm_distributed test_launch_motions)
  add_test(NAME ${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh)
  set_tests_properties(${script} PROPERTIES
    LABELS integration TIMEOUT 600 RUN_SERIAL TRUE
    ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()

# The log reader and summary behind concord_log_summary, on a synthetic log (a unit test).
concord_add_test(test_log_summary SOURCES test_log_summary.cpp LIBS concord_analysis LABELS unit)
