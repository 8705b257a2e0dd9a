# concord_add_test(<name> SOURCES <src...> [LIBS <targets...>] [LABELS <labels...>] [TIMEOUT <s>])
# One gtest executable per test file group, registered with ctest; labels: unit, component, integration.
# In a CONCORD_SANITIZE build the unit and component tests also get the label sanitize.
function(concord_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CONCORD_MODELS_DIR="${CONCORD_MODELS_DIR}" CONCORD_CONFIG_DIR="${CONCORD_CONFIG_DIR}")
  concord_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(CONCORD_SANITIZE AND ("unit" IN_LIST T_LABELS OR "component" IN_LIST T_LABELS))
    list(APPEND T_LABELS sanitize)
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 4")  # the instrumented code is slower
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()
