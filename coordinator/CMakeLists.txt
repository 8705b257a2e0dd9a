# The coordinator: gait and references, ADMM, one tick's logic and the rules around it (library
# concord_admm: no transport, no Ipopt), its LCM wiring (library concord_coordinator_node) and the
# process (executable concord_coordinator, a thin main).
# The tick's fault rules (fault_rules/, one file each; docs/faults.md has their table) and the
# command from a plan: library concord_fault_rules, on plain data only.
add_library(concord_fault_rules plan_fallback.cpp fault_rules/silent_solver.cpp
            fault_rules/probation.cpp fault_rules/plan_hold.cpp fault_rules/loss_share.cpp
            fault_rules/lateness.cpp fault_rules/safe_stop.cpp)
concord_export(concord_fault_rules fault_rules)
target_link_libraries(concord_fault_rules PUBLIC concord_control)
concord_warnings(concord_fault_rules)

add_library(concord_admm gait.cpp admm.cpp coordinator.cpp tick_runner.cpp command_follower.cpp)
concord_export(concord_admm admm)
target_link_libraries(concord_admm PUBLIC concord_fault_rules concord_control concord_rbd
                      concord_config concord_clock)
concord_warnings(concord_admm)

add_library(concord_coordinator_node coordinator_node.cpp coordinator_process.cpp)
target_link_libraries(concord_coordinator_node PUBLIC concord_admm concord_messages
                      concord::lcm_util concord::lcm concord_cli)
concord_export(concord_coordinator_node coordinator_node)
concord_warnings(concord_coordinator_node)

add_executable(concord_coordinator coordinator_main.cpp)
target_link_libraries(concord_coordinator PRIVATE concord_coordinator_node)
concord_warnings(concord_coordinator)
