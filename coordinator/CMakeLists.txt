# The coordinator: gait and references, ADMM, one tick's logic and the rules around it (library
# concord_admm: no transport, no Ipopt), its LCM wiring (library concord_coordinator_node) and the
# process (executable concord_coordinator, a thin main).
add_library(concord_admm gait.cpp admm.cpp coordinator.cpp tick_runner.cpp command_follower.cpp
            plan_fallback.cpp)
concord_export(concord_admm admm)
target_link_libraries(concord_admm PUBLIC concord_control concord_rbd concord_config concord_clock)
concord_warnings(concord_admm)

add_library(concord_coordinator_node coordinator_node.cpp)
target_link_libraries(concord_coordinator_node PUBLIC concord_admm concord_messages
                      concord::lcm_util concord::lcm)
concord_export(concord_coordinator_node coordinator_node)
concord_warnings(concord_coordinator_node)

add_executable(concord_coordinator coordinator_main.cpp)
target_link_libraries(concord_coordinator PRIVATE concord_coordinator_node concord_cli)
concord_warnings(concord_coordinator)
