concord_add_test(test_in_process_admm SOURCES test_in_process_admm.cpp LIBS concord_in_process
                 LABELS component TIMEOUT 900)
concord_add_test(test_split_exactness SOURCES test_split_exactness.cpp LIBS concord_admm concord_ocp)
concord_add_test(test_admm_equivalence SOURCES test_admm_equivalence.cpp LIBS concord_admm concord_ocp)
concord_add_test(test_admm_update SOURCES test_admm_update.cpp LIBS concord_admm concord_ocp)
concord_add_test(test_coordinator_node SOURCES test_coordinator_node.cpp
                 LIBS concord_coordinator_node concord_solver_node LABELS component)
concord_add_test(test_command_follower SOURCES test_command_follower.cpp LIBS concord_admm)
concord_add_test(test_plan_fallback SOURCES test_plan_fallback.cpp LIBS concord_admm LABELS unit)
