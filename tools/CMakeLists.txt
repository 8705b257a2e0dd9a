add_executable(concord_model_info model_info.cpp)
target_link_libraries(concord_model_info PRIVATE concord_rbd)
concord_warnings(concord_model_info)

# The in-process closed loop (tests and development).
add_library(concord_in_process_loop in_process_loop.cpp)
target_include_directories(concord_in_process_loop PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_in_process_loop PUBLIC concord_coordinator concord_plant)
concord_warnings(concord_in_process_loop)

# The coordinator and the solvers of a scenario in one process, through the message types.
add_library(concord_in_process_admm in_process_admm.cpp)
target_link_libraries(concord_in_process_admm PUBLIC concord_in_process_loop concord_coordinator_logic concord_solver_io)
concord_warnings(concord_in_process_admm)

add_executable(concord_closed_loop closed_loop.cpp)
target_link_libraries(concord_closed_loop PRIVATE concord_in_process_admm)
target_compile_definitions(concord_closed_loop PRIVATE CONCORD_CONFIG_DIR="${CONCORD_CONFIG_DIR}")
concord_warnings(concord_closed_loop)

# Reading lcm-logger logs offline (library: summaries now, plots and timing reports later) and the
# log summary the launch script prints (docs/running.md).
add_library(concord_log_reader log_reader.cpp run_summary.cpp)
target_include_directories(concord_log_reader PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_log_reader PUBLIC concord::lcmtypes concord::lcm_util concord::lcm)
concord_warnings(concord_log_reader)

add_executable(concord_log_summary log_summary.cpp)
target_link_libraries(concord_log_summary PRIVATE concord_log_reader)
concord_warnings(concord_log_summary)

# The timing and tracking report of a run (report.txt and the CSV files tools/plot_run.py draws;
# issue 6), run by the launch script at the end of every run.
add_executable(concord_log_report log_report.cpp)
target_link_libraries(concord_log_report PRIVATE concord_log_reader concord_rbd concord_config)
concord_warnings(concord_log_report)

# Re-solving a recorded run offline (docs/replay.md): the library (tested in test/replay) and
# concord_resolve.
add_library(concord_resolve_lib resolve_lib.cpp)
target_include_directories(concord_resolve_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_resolve_lib PUBLIC concord_coordinator_logic concord_solver_io concord_log_reader)
concord_warnings(concord_resolve_lib)

add_executable(concord_resolve resolve.cpp)
target_link_libraries(concord_resolve PRIVATE concord_resolve_lib)
target_compile_definitions(concord_resolve PRIVATE CONCORD_CONFIG_DIR="${CONCORD_CONFIG_DIR}")
concord_warnings(concord_resolve)
