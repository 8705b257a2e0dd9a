add_executable(concord_model_info model_info.cpp)
target_link_libraries(concord_model_info PRIVATE concord_rbd concord_cli)
concord_warnings(concord_model_info)

add_executable(concord_closed_loop closed_loop.cpp)
target_link_libraries(concord_closed_loop PRIVATE concord_in_process concord_solver_cli concord_cli
                      concord_paths)
concord_warnings(concord_closed_loop)

# A network hop with latency between two namespaces (tools/two_hosts.sh).
add_executable(concord_delay_relay delay_relay.cpp)
target_link_libraries(concord_delay_relay PRIVATE concord_cli)
concord_warnings(concord_delay_relay)

# Log analysis (reader, summary, report, the offline re-solve): analysis/.

# A run's pictures from its log (snapshots, strip, video): concord_render, tools/render/.
add_subdirectory(render)
