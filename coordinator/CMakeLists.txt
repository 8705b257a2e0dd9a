# Gait, references and the MPC/ADMM logic (library); the coordinator process comes later.
add_library(concord_coordinator gait.cpp mpc_controller.cpp)
target_include_directories(concord_coordinator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_coordinator PUBLIC concord_solver concord_rbd concord_config)
concord_warnings(concord_coordinator)
