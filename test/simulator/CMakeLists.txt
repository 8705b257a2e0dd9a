# The simulator: its logic without LCM (unit), its LCM wiring and clocks over memq:// (component),
# and the concord_simulator process on private multicast ports (component).
concord_add_test(test_simulator_core SOURCES test_simulator_core.cpp
                 LIBS concord_simulator_core concord_config concord_rbd LABELS unit)
concord_add_test(test_simulator_node SOURCES test_simulator_node.cpp
                 LIBS concord_simulator_node concord_config concord_rbd LABELS component TIMEOUT 120)
find_package(Threads REQUIRED)
# Launches the process on udpm://239.255.76.67:7781..7785?ttl=0 (one port per test).
concord_add_test(test_simulator_process SOURCES test_simulator_process.cpp
                 LIBS concord_simulator_node concord_config concord_rbd Threads::Threads
                 LABELS component TIMEOUT 180)
target_compile_definitions(test_simulator_process PRIVATE
                           CONCORD_SIMULATOR_EXE="$<TARGET_FILE:concord_simulator>")
add_dependencies(test_simulator_process concord_simulator)
