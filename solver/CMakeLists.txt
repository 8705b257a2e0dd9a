# The subsystem OCP and its Ipopt solver (library), and later the solver process (thin main).
add_library(concord_solver ocp.cpp ipopt_solver.cpp)
target_include_directories(concord_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_solver PUBLIC concord_rbd concord_config concord::ipopt PRIVATE OpenMP::OpenMP_CXX)
concord_warnings(concord_solver)
