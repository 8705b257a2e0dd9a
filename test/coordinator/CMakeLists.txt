# Closed loops of the whole controller on the plant, 6 s of trot each: not under the sanitizers
# (NO_SANITIZE: the longest test there, 139 s in the first, -O3 sanitizer build);
# test_coordinator_node and the ADMM tests run the same code there.
concord_add_test(test_in_process_admm SOURCES test_in_process_admm.cpp LIBS concord_in_process
                 LABELS component TIMEOUT 900 NO_SANITIZE)
concord_add_test(test_split_exactness SOURCES test_split_exactness.cpp LIBS concord_admm concord_ocp)
concord_add_test(test_admm_equivalence SOURCES test_admm_equivalence.cpp LIBS concord_admm concord_ocp)
concord_add_test(test_admm_update SOURCES test_admm_update.cpp LIBS concord_admm concord_ocp)
concord_add_test(test_coordinator_node SOURCES test_coordinator_node.cpp
                 LIBS concord_coordinator_node concord_solver_node LABELS component)
concord_add_test(test_command_follower SOURCES test_command_follower.cpp LIBS concord_admm)
concord_add_test(test_plan_fallback SOURCES test_plan_fallback.cpp LIBS concord_admm LABELS unit)
concord_add_test(test_tick_lateness SOURCES test_tick_lateness.cpp LIBS concord_in_process
                 LABELS component)
concord_add_test(test_triangular_spiral SOURCES test_triangular_spiral.cpp LIBS concord_admm
                 LABELS unit)
concord_add_test(test_two_foot_gait SOURCES test_two_foot_gait.cpp LIBS concord_admm LABELS unit)
# The tick's fault rules (coordinator/fault_rules/), one test each (docs/faults.md).
concord_add_test(test_silent_solver SOURCES test_silent_solver.cpp LIBS concord_fault_rules
                 LABELS unit)
concord_add_test(test_probation SOURCES test_probation.cpp LIBS concord_fault_rules LABELS unit)
concord_add_test(test_plan_hold SOURCES test_plan_hold.cpp LIBS concord_fault_rules LABELS unit)
concord_add_test(test_loss_share SOURCES test_loss_share.cpp LIBS concord_fault_rules LABELS unit)
concord_add_test(test_lateness_rule SOURCES test_lateness_rule.cpp LIBS concord_fault_rules
                 LABELS unit)
concord_add_test(test_safe_stop SOURCES test_safe_stop.cpp LIBS concord_fault_rules LABELS unit)
concord_add_test(test_first_tick SOURCES test_first_tick.cpp LIBS concord_fault_rules LABELS unit)
concord_add_test(test_line_throttle SOURCES test_line_throttle.cpp LIBS concord_fault_rules
                 LABELS unit)
concord_add_test(test_first_answers SOURCES test_first_answers.cpp LIBS concord_in_process
                 LABELS component)
concord_add_test(test_coordinator_process SOURCES test_coordinator_process.cpp
                 LIBS concord_coordinator_node LABELS unit)
