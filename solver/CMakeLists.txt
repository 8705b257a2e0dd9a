# The subsystem OCP and its Ipopt solver (library), and the solver process (thin main).
add_library(concord_solver ocp.cpp ipopt_solver.cpp kkt_factor_cache.cpp riccati_kkt.cpp)
target_include_directories(concord_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_solver PUBLIC concord_rbd concord_config concord::ipopt PRIVATE concord::mumps OpenMP::OpenMP_CXX)
concord_warnings(concord_solver)

# Translation between the problem and its LCM messages.
add_library(concord_solver_io iterate_io.cpp)
target_link_libraries(concord_solver_io PUBLIC concord_solver concord::lcmtypes)
concord_warnings(concord_solver_io)

add_executable(concord_solver_process solver_main.cpp)
set_target_properties(concord_solver_process PROPERTIES OUTPUT_NAME concord_solver)
target_link_libraries(concord_solver_process PRIVATE concord_solver_io concord::lcm_util concord::lcm)
concord_warnings(concord_solver_process)
