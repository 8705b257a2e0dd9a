concord_add_test(test_ocp_derivatives SOURCES test_ocp_derivatives.cpp LIBS concord_ocp)
concord_add_test(test_ocp_standing SOURCES test_ocp_standing.cpp LIBS concord_ocp)
concord_add_test(test_ocp_allocation SOURCES test_ocp_allocation.cpp LIBS concord_ocp)
concord_add_test(test_kkt_factor_cache SOURCES test_kkt_factor_cache.cpp LIBS concord_ocp)
concord_add_test(test_riccati_kkt SOURCES test_riccati_kkt.cpp LIBS concord_ocp)
concord_add_test(test_solver_node SOURCES test_solver_node.cpp
                 LIBS concord_solver_node concord_admm LABELS component)
