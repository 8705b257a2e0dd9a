# concord_teleop's key map (unit) and the tool driven through a pseudo-terminal, its commands
# recorded by lcm-logger on a private port (component).
concord_add_test(test_teleop_keys SOURCES test_keymap.cpp LIBS concord_teleop_keys LABELS unit)
add_test(NAME test_teleop COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_teleop.py ${CMAKE_BINARY_DIR})
set_tests_properties(test_teleop PROPERTIES LABELS component TIMEOUT 60)
