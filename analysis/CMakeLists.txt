# Log analysis: reading lcm-logger logs offline, the run summary the launch script prints and the
# run report it writes (docs/running.md), on one statistics type. The programs land in
# ${CMAKE_BINARY_DIR}/tools, where tools/launch.sh and the tests look for them.
add_library(concord_analysis statistics.cpp log_reader.cpp run_summary.cpp run_report.cpp
            end_effector_spiral.cpp two_foot_walk.cpp)
concord_export(concord_analysis analysis)
target_link_libraries(concord_analysis
  PUBLIC concord::lcmtypes concord::lcm_util concord::lcm concord_rbd
  PRIVATE concord_control concord_config)
concord_warnings(concord_analysis)

add_executable(concord_log_summary log_summary_main.cpp)
target_link_libraries(concord_log_summary PRIVATE concord_analysis concord_cli)
concord_warnings(concord_log_summary)

add_executable(concord_log_report log_report_main.cpp)
target_link_libraries(concord_log_report PRIVATE concord_analysis concord_cli)
concord_warnings(concord_log_report)

# The offline re-solve (docs/replay.md): a recorded run's states through a scenario's controller in
# this process (in_process/, so it links the solvers).
add_library(concord_log_resolver resolve.cpp)
target_link_libraries(concord_log_resolver PUBLIC concord_analysis concord_in_process
                      concord_messages PRIVATE concord_paths)
concord_warnings(concord_log_resolver)

add_executable(concord_resolve resolve_main.cpp)
target_link_libraries(concord_resolve PRIVATE concord_log_resolver concord_cli concord_paths)
concord_warnings(concord_resolve)

set_target_properties(concord_log_summary concord_log_report concord_resolve PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
