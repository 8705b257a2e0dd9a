add_executable(concord_model_info model_info.cpp)
target_link_libraries(concord_model_info PRIVATE concord_rbd concord_cli)
concord_warnings(concord_model_info)

add_executable(concord_closed_loop closed_loop.cpp)
target_link_libraries(concord_closed_loop PRIVATE concord_in_process concord_cli)
target_compile_definitions(concord_closed_loop PRIVATE CONCORD_CONFIG_DIR="${CONCORD_CONFIG_DIR}")
concord_warnings(concord_closed_loop)

# Reading logs, the log summary and the run report: analysis/ (concord_analysis).

# Re-solving a recorded run offline (docs/replay.md): the library (tested in test/replay) and
# concord_resolve.
add_library(concord_resolve_lib resolve_lib.cpp)
target_include_directories(concord_resolve_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_resolve_lib PUBLIC concord_in_process concord_messages concord_analysis)
concord_warnings(concord_resolve_lib)

add_executable(concord_resolve resolve.cpp)
target_link_libraries(concord_resolve PRIVATE concord_resolve_lib)
target_compile_definitions(concord_resolve PRIVATE CONCORD_CONFIG_DIR="${CONCORD_CONFIG_DIR}")
concord_warnings(concord_resolve)
