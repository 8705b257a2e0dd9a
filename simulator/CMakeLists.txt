# The MuJoCo plant (library) and, later, the simulator process (thin main).
add_library(concord_simulator mujoco_plant.cpp)
target_include_directories(concord_simulator PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_simulator PUBLIC Eigen3::Eigen PRIVATE concord::mujoco)
concord_warnings(concord_simulator)
