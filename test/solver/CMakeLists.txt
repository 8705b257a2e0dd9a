concord_add_test(test_ocp_derivatives SOURCES test_ocp_derivatives.cpp LIBS concord_ocp)
concord_add_test(test_ocp_standing SOURCES test_ocp_standing.cpp LIBS concord_ocp)
concord_add_test(test_ocp_allocation SOURCES test_ocp_allocation.cpp LIBS concord_ocp)
concord_add_test(test_kkt_factor_cache SOURCES test_kkt_factor_cache.cpp LIBS concord_ocp)
concord_add_test(test_riccati_kkt SOURCES test_riccati_kkt.cpp LIBS concord_ocp)
concord_add_test(test_solver_node SOURCES test_solver_node.cpp
                 LIBS concord_solver_node concord_admm LABELS component)
concord_add_test(test_ipopt_timers SOURCES test_ipopt_timers.cpp LIBS concord_ocp)
if(CONCORD_IPOPT_FREE_TIMERS)
  add_test(NAME test_ipopt_timers_linked
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_ipopt_timers_linked.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(test_ipopt_timers_linked PROPERTIES LABELS unit TIMEOUT 120)
endif()
concord_add_test(test_lean_ipopt SOURCES test_lean_ipopt.cpp LIBS concord_ocp)
concord_add_test(test_ocp_swing_clearance SOURCES test_ocp_swing_clearance.cpp LIBS concord_ocp)
concord_add_test(test_ocp_posture SOURCES test_ocp_posture.cpp LIBS concord_ocp)
concord_add_test(test_solver_process SOURCES test_solver_process.cpp LIBS concord_solver_node
                 LABELS unit)
