# The subsystem OCP, its Ipopt solver and the rules for answering an iterate (library concord_ocp:
# no transport), its LCM wiring (library concord_solver_node) and the process (executable
# concord_solver, a thin main).
add_library(concord_ocp ocp.cpp cost_terms.cpp constraint_terms.cpp admm_terms.cpp warm_start.cpp ipopt_solver.cpp
            kkt_factor_cache.cpp riccati_kkt.cpp solver_core.cpp)
target_include_directories(concord_ocp PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_ocp PUBLIC concord_control concord_rbd concord_config concord_clock
                      concord::ipopt PRIVATE concord::mumps OpenMP::OpenMP_CXX)
concord_warnings(concord_ocp)

# Ipopt's CPU-time functions, defined here (ipopt_timers.cpp says why). SubsystemSolver calls
# ipopt_timers_free(), so every executable that runs Ipopt through it links this object from the
# static library; the linker exports the two symbols from the executable because libipopt's
# dynamic symbol table has them, and the option below makes sure of it.
if(CONCORD_IPOPT_FREE_TIMERS)
  target_sources(concord_ocp PRIVATE ipopt_timers.cpp)
  target_link_options(concord_ocp INTERFACE "LINKER:--export-dynamic-symbol=_ZN5Ipopt7CpuTimeEv"
                      "LINKER:--export-dynamic-symbol=_ZN5Ipopt7SysTimeEv")
else()
  target_sources(concord_ocp PRIVATE ipopt_timers_stock.cpp)
endif()

# The lean Ipopt call (lean_ipopt.hpp), with the algorithm-level headers of the installed Ipopt
# (cmake/ConcordIpoptAlgorithm.cmake); without them, the stock ReOptimizeTNLP path only.
if(CONCORD_HAVE_IPOPT_ALGORITHM)
  target_sources(concord_ocp PRIVATE lean_ipopt.cpp)
  target_link_libraries(concord_ocp PRIVATE concord::ipopt_algorithm)
else()
  target_sources(concord_ocp PRIVATE lean_ipopt_unavailable.cpp)
endif()

# The solver options of the command lines (concord_solver, concord_closed_loop).
add_library(concord_solver_cli solver_cli.cpp)
target_link_libraries(concord_solver_cli PUBLIC concord_ocp concord_cli)
concord_warnings(concord_solver_cli)

# The LCM wiring (solver_node) and the process without its main (solver_process).
add_library(concord_solver_node solver_node.cpp solver_process.cpp)
target_link_libraries(concord_solver_node PUBLIC concord_ocp concord_messages concord::lcm_util
                      concord::lcm concord_solver_cli PRIVATE concord_clock)
concord_warnings(concord_solver_node)

add_executable(concord_solver solver_main.cpp)
target_link_libraries(concord_solver PRIVATE concord_solver_node)
concord_warnings(concord_solver)
