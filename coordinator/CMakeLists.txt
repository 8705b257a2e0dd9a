# Gait, references, ADMM and the coordinator's tick logic (libraries), and the coordinator process.
add_library(concord_coordinator gait.cpp mpc_controller.cpp admm.cpp)
target_include_directories(concord_coordinator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_coordinator PUBLIC concord_solver concord_rbd concord_config)
concord_warnings(concord_coordinator)

add_library(concord_coordinator_logic coordinator.cpp)
target_link_libraries(concord_coordinator_logic PUBLIC concord_coordinator concord::lcmtypes)
concord_warnings(concord_coordinator_logic)

add_executable(concord_coordinator_process coordinator_main.cpp)
set_target_properties(concord_coordinator_process PROPERTIES OUTPUT_NAME concord_coordinator)
target_link_libraries(concord_coordinator_process PRIVATE concord_coordinator_logic concord::lcm_util concord::lcm)
concord_warnings(concord_coordinator_process)
