# What the processes exchange and judge, in Eigen, with neither Ipopt nor LCM: robot state and joint
# command, stage references, a subsystem's iterate and answer, the fall rule, the end-effector
# triangular spiral.
add_library(concord_control fall.cpp triangular_spiral.cpp)
concord_export(concord_control control)
target_link_libraries(concord_control PUBLIC Eigen3::Eigen)
concord_warnings(concord_control)
