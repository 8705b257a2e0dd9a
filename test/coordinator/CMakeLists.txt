concord_add_test(test_in_process_admm SOURCES test_in_process_admm.cpp LIBS concord_in_process_admm
                 LABELS component TIMEOUT 900)
concord_add_test(test_split_exactness SOURCES test_split_exactness.cpp LIBS concord_coordinator)
concord_add_test(test_admm_equivalence SOURCES test_admm_equivalence.cpp LIBS concord_coordinator)
concord_add_test(test_admm_update SOURCES test_admm_update.cpp LIBS concord_coordinator)
concord_add_test(test_coordinator_fallback SOURCES test_coordinator_fallback.cpp
                 LIBS concord_coordinator_logic concord_solver_io LABELS component)
