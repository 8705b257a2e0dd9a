# The subsystem OCP, its Ipopt solver and the rules for answering an iterate (library concord_ocp:
# no transport), its LCM wiring (library concord_solver_node) and the process (executable
# concord_solver, a thin main).
add_library(concord_ocp ocp.cpp cost_terms.cpp constraint_terms.cpp admm_terms.cpp warm_start.cpp
            ipopt_solver.cpp kkt_factor_cache.cpp riccati_kkt.cpp solver_core.cpp)
concord_export(concord_ocp ocp)
target_link_libraries(concord_ocp PUBLIC concord_control concord_rbd concord_config concord_clock
                      concord::ipopt PRIVATE concord::mumps OpenMP::OpenMP_CXX)
concord_warnings(concord_ocp)

# Ipopt's CPU-time functions, defined in a library of their own (ipopt_timers.cpp says why).
# SubsystemSolver calls ipopt_timers_free(), so every executable that runs Ipopt through it links
# the library's object; the linker exports the two symbols from the executable because libipopt's
# dynamic symbol table has them, and the option below makes sure of it. Only concord's own
# programs get them: the installed concord::ocp links concord::ipopt_stock_timers instead, so that
# a program linking the package keeps Ipopt's own timers (docs/install.md).
add_library(concord_ipopt_stock_timers ipopt_timers_stock.cpp)
concord_export(concord_ipopt_stock_timers ipopt_stock_timers)
target_link_libraries(concord_ipopt_stock_timers PRIVATE concord_ocp)
concord_warnings(concord_ipopt_stock_timers)
set(_timers concord_ipopt_stock_timers)
if(CONCORD_IPOPT_FREE_TIMERS)
  add_library(concord_ipopt_free_timers ipopt_timers.cpp)
  target_link_libraries(concord_ipopt_free_timers PRIVATE concord_ocp)
  target_link_options(concord_ipopt_free_timers INTERFACE
                      "LINKER:--export-dynamic-symbol=_ZN5Ipopt7CpuTimeEv"
                      "LINKER:--export-dynamic-symbol=_ZN5Ipopt7SysTimeEv")
  concord_warnings(concord_ipopt_free_timers)
  set(_timers concord_ipopt_free_timers)
endif()
target_link_libraries(concord_ocp PUBLIC $<BUILD_INTERFACE:${_timers}>
                                         $<INSTALL_INTERFACE:concord::ipopt_stock_timers>)

# The lean Ipopt call (lean_ipopt.hpp), with the algorithm-level headers of the installed Ipopt
# (cmake/ConcordIpoptAlgorithm.cmake), which stay the solver library's own (BUILD_INTERFACE: the
# installed concord::ocp does not name them); without them, the stock ReOptimizeTNLP path only.
if(CONCORD_HAVE_IPOPT_ALGORITHM)
  target_sources(concord_ocp PRIVATE lean_ipopt.cpp)
  target_link_libraries(concord_ocp PRIVATE $<BUILD_INTERFACE:concord::ipopt_algorithm>)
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
concord_export(concord_solver_node solver_node)
concord_warnings(concord_solver_node)

add_executable(concord_solver solver_main.cpp)
target_link_libraries(concord_solver PRIVATE concord_solver_node)
concord_warnings(concord_solver)
