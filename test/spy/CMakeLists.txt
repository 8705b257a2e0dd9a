# lcm-spy through tools/lcm_spy.sh, under Xvfb, while a real run (tools/launch.sh) publishes on its
# private LCM URL (port 7731). Alone (RUN_SERIAL): it runs the real processes, lockstep, and a JVM.
# The screenshot is kept as lcm_spy.png in this build folder (docs/images/lcm_spy.png is a copy).
add_test(NAME test_lcm_spy
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_lcm_spy.sh ${CMAKE_CURRENT_BINARY_DIR}/lcm_spy.png)
set_tests_properties(test_lcm_spy PROPERTIES
  LABELS component TIMEOUT 400 RUN_SERIAL TRUE
  ENVIRONMENT "CONCORD_BUILD_DIR=${CMAKE_BINARY_DIR}")
