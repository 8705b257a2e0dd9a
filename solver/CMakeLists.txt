# The subsystem OCP, its Ipopt solver and the rules for answering an iterate (library concord_ocp:
# no transport), its LCM wiring (library concord_solver_node) and the process (executable
# concord_solver, a thin main).
add_library(concord_ocp ocp.cpp cost_terms.cpp admm_terms.cpp warm_start.cpp ipopt_solver.cpp
            kkt_factor_cache.cpp riccati_kkt.cpp solver_core.cpp)
target_include_directories(concord_ocp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_ocp PUBLIC concord_control concord_rbd concord_config concord_clock
                      concord::ipopt PRIVATE concord::mumps OpenMP::OpenMP_CXX)
concord_warnings(concord_ocp)

add_library(concord_solver_node solver_node.cpp)
target_link_libraries(concord_solver_node PUBLIC concord_ocp concord_messages concord::lcm_util
                      concord::lcm PRIVATE concord_clock)
concord_warnings(concord_solver_node)

add_executable(concord_solver solver_main.cpp)
target_link_libraries(concord_solver PRIVATE concord_solver_node concord_cli)
concord_warnings(concord_solver)
