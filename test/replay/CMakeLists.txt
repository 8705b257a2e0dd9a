# Replay and offline re-solve of recorded runs (docs/replay.md).
# The library on synthetic logs.
concord_add_test(test_resolve_lib SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_resolve_lib.cpp LIBS concord_log_resolver
  LABELS component)

# End to end: a short lockstep run through tools/launch.sh on a private LCM port, re-solved by
# concord_resolve with the scenario that made it (torques to 1e-9) and with the distributed one,
# and played back by tools/replay.sh. It starts real processes: alone (RUN_SERIAL).
add_test(NAME test_replay
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/test_replay.sh ${CMAKE_BINARY_DIR})
set_tests_properties(test_replay PROPERTIES
  LABELS component TIMEOUT 600 RUN_SERIAL TRUE)
