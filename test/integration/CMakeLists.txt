# Integration tests: the real processes launched by tools/launch.sh, each test on its own LCM port
# (docs/running.md). They run alone (RUN_SERIAL): the realtime one needs the CPU it asks for.
add_executable(integration_log_probe log_probe.cpp)
target_link_libraries(integration_log_probe PRIVATE concord_analysis)
concord_warnings(integration_log_probe)

foreach(script test_launch_lockstep test_launch_sequential_dispatch test_launch_isolation
               test_launch_bad_input)
  add_test(NAME ${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh)
  set_tests_properties(${script} PROPERTIES
    LABELS integration TIMEOUT 300 RUN_SERIAL TRUE
    ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()

# The distributed scenarios (distributed.sh): quadruped (2 solvers) and with the arm (3 solvers, up to
# a few minutes of wall clock on 2 cores); the motions, and the arm's triangular spiral (28.6 s).
foreach(script test_launch_distributed test_launch_arm_distributed test_launch_motions
               test_launch_arm_triangular_spiral test_launch_two_foot_stand test_launch_two_foot_walk)
  add_test(NAME ${script} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script}.sh)
  set_tests_properties(${script} PROPERTIES
    LABELS integration TIMEOUT 600 RUN_SERIAL TRUE
    ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()

# A run's pictures (tools/launch.sh --pictures, docs/running.md): skipped (exit 77) where no OpenGL
# context can be made.
if(TARGET concord_render)
  add_test(NAME test_launch_pictures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_launch_pictures.sh)
  set_tests_properties(test_launch_pictures PROPERTIES
    LABELS integration TIMEOUT 120 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
    ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
endif()

# Faults (docs/faults.md): each process killed in a realtime run, and the
# launch inside a network namespace that drops 1, 5 and 20 % of the datagrams (root only: skipped,
# exit 77, otherwise).
foreach(process solver coordinator simulator logger)
  add_test(NAME test_launch_kill_${process}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_launch_kill.sh ${process})
  set_tests_properties(test_launch_kill_${process} PROPERTIES
    LABELS "integration;faults" TIMEOUT 300 RUN_SERIAL TRUE
    ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()
add_test(NAME test_launch_fuzz COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_launch_fuzz.sh)
set_tests_properties(test_launch_fuzz PROPERTIES
  LABELS "integration;faults" TIMEOUT 400 RUN_SERIAL TRUE
  ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
# A recorded run's log replayed (tools/replay.sh --force) onto a second live run: dropped as
# foreign (each launch has its run id), the second run as it is alone.
add_test(NAME test_launch_replay COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_launch_replay.sh)
set_tests_properties(test_launch_replay PROPERTIES
  LABELS "integration;faults" TIMEOUT 400 RUN_SERIAL TRUE
  ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
foreach(percent 1 5 20)
  add_test(NAME test_launch_loss_${percent}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_launch_loss.sh ${percent})
  set_tests_properties(test_launch_loss_${percent} PROPERTIES
    LABELS "integration;faults" TIMEOUT 400 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
    ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()
# Two hosts (two network namespaces, tools/two_hosts.sh): a direct link, and a relay delaying 1 and
# 5 ms each way (root only: skipped, exit 77, otherwise).
foreach(mode direct 1 5)
  add_test(NAME test_launch_two_hosts_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_launch_two_hosts.sh ${mode})
  set_tests_properties(test_launch_two_hosts_${mode} PROPERTIES
    LABELS "integration;faults" TIMEOUT 400 RUN_SERIAL TRUE SKIP_RETURN_CODE 77
    ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
endforeach()

# The log reader and summary behind concord_log_summary, on a synthetic log (a unit test).
concord_add_test(test_log_summary SOURCES test_log_summary.cpp LIBS concord_analysis LABELS unit)

# The hostile peer of test_launch_fuzz.sh.
add_executable(integration_fuzz_publisher fuzz_publisher.cpp)
target_link_libraries(integration_fuzz_publisher PRIVATE concord::lcmtypes concord::lcm_util
                      concord::lcm)
concord_warnings(integration_fuzz_publisher)
