# The MuJoCo plant (library), the simulator's logic without LCM (library), its LCM wiring and clocks
# (library, testable on memq://) and the simulator process (thin main).
add_library(concord_plant mujoco_plant.cpp)
concord_export(concord_plant plant)
target_link_libraries(concord_plant PUBLIC concord_control PRIVATE concord::mujoco)
concord_warnings(concord_plant)

add_library(concord_simulator_core simulator_core.cpp command_line.cpp)
target_link_libraries(concord_simulator_core PUBLIC concord_plant concord_control concord_config
                      concord::lcmtypes
                      PRIVATE concord_cli)
concord_export(concord_simulator_core simulator_core)
concord_warnings(concord_simulator_core)

add_library(concord_simulator_node simulator_node.cpp)
target_link_libraries(concord_simulator_node PUBLIC concord_simulator_core concord_messages
                      concord_clock concord::lcmtypes concord::lcm_util)
concord_export(concord_simulator_node simulator_node)
concord_warnings(concord_simulator_node)

# The optional MuJoCo window: GLFW when found (cmake/ConcordDependencies.cmake), else a stub.
add_library(concord_simulator_viewer viewer.cpp)
target_link_libraries(concord_simulator_viewer PUBLIC concord_plant PRIVATE concord::mujoco)
if(GLFW_LIBRARY)
  target_compile_definitions(concord_simulator_viewer PRIVATE CONCORD_SIMULATOR_HAVE_GLFW=1)
  target_link_libraries(concord_simulator_viewer PRIVATE ${GLFW_LIBRARY})
else()
  target_compile_definitions(concord_simulator_viewer PRIVATE CONCORD_SIMULATOR_HAVE_GLFW=0)
  message(STATUS "concord_simulator: GLFW not found, --viewer will run headless")
endif()
concord_warnings(concord_simulator_viewer)

# The process after its command line (config, plant, LCM, viewer, node, summary) and its main.
add_library(concord_simulator_process simulator_process.cpp)
target_link_libraries(concord_simulator_process PUBLIC concord_simulator_node
                      PRIVATE concord_simulator_viewer concord_config concord_rbd)
concord_warnings(concord_simulator_process)

add_executable(concord_simulator simulator_main.cpp)
target_link_libraries(concord_simulator PRIVATE concord_simulator_process concord_cli)
concord_warnings(concord_simulator)
