# Rigid-body dynamics of floating-base trees read from URDF (see docs/conventions.md).
add_library(concord_rbd model.cpp algorithms.cpp lie.cpp)
concord_export(concord_rbd rbd)
target_link_libraries(concord_rbd PUBLIC Eigen3::Eigen PRIVATE concord::urdfdom)
concord_warnings(concord_rbd)
