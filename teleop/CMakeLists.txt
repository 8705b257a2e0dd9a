# concord_teleop: the keyboard's meaning (library concord_teleop_keys, unit-tested), the raw
# terminal and the loop (library concord_teleop_loop), and the thin main.
add_library(concord_teleop_keys keymap.cpp)
target_include_directories(concord_teleop_keys PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(concord_teleop_keys PUBLIC concord_control)
concord_warnings(concord_teleop_keys)

add_library(concord_teleop_loop terminal.cpp teleop_loop.cpp)
target_link_libraries(concord_teleop_loop PUBLIC concord_teleop_keys concord_messages
                      concord_clock concord::lcm_util concord::lcm)
concord_warnings(concord_teleop_loop)

add_executable(concord_teleop teleop_main.cpp)
target_link_libraries(concord_teleop PRIVATE concord_teleop_loop concord_cli)
set_target_properties(concord_teleop PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools)
concord_warnings(concord_teleop)
