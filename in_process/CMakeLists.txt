# A scenario's controller in one process (the coordinator's rules over direct calls to the solvers'
# cores) and the in-process closed loop on the MuJoCo plant: for tests, benchmarks, development
# and the offline re-solve.
add_library(concord_in_process direct_link.cpp in_process_controller.cpp closed_loop.cpp)
concord_export(concord_in_process in_process)
target_link_libraries(concord_in_process PUBLIC concord_admm concord_ocp concord_plant)
concord_warnings(concord_in_process)
