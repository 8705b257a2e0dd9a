# concord_add_test(<name> SOURCES <src...> [LIBS <targets...>] [LABELS <labels...>] [TIMEOUT <s>]
#                  [NO_SANITIZE])
# One gtest executable per test file group, registered with ctest; labels: unit, component, integration.
#
# concord_test_properties(<name> [TARGET <target>] [LABELS <labels...>] [TIMEOUT <s>] [NO_SANITIZE])
# The labels and timeout of the test <name>, whose executable is the target <target> (default:
# <name>). concord_add_test uses it; a test with a main of its own (test/fuzz) calls it after
# add_test.
#
# In a CONCORD_SANITIZE build the unit and component tests also get the label sanitize, and their
# executables become dependencies of the target concord_sanitize_tests, which
# tools/test_sanitizers.sh builds instead of everything. NO_SANITIZE leaves a test out of both: for a
# long closed-loop run that is labelled component but takes minutes instrumented.
if(CONCORD_SANITIZE)
  add_custom_target(concord_sanitize_tests)
endif()

function(concord_test_properties name)
  cmake_parse_arguments(T "NO_SANITIZE" "TIMEOUT;TARGET" "LABELS" ${ARGN})
  if(NOT T_TARGET)
    set(T_TARGET ${name})
  endif()
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  if(CONCORD_SANITIZE AND NOT T_NO_SANITIZE
     AND ("unit" IN_LIST T_LABELS OR "component" IN_LIST T_LABELS))
    list(APPEND T_LABELS sanitize)
    math(EXPR T_TIMEOUT "${T_TIMEOUT} * 4")  # the instrumented code is slower
    add_dependencies(concord_sanitize_tests ${T_TARGET})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()

function(concord_add_test name)
  cmake_parse_arguments(T "NO_SANITIZE" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CONCORD_MODELS_DIR="${CONCORD_MODELS_DIR}" CONCORD_CONFIG_DIR="${CONCORD_CONFIG_DIR}")
  concord_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set(_forward "")
  if(T_LABELS)
    list(APPEND _forward LABELS ${T_LABELS})
  endif()
  if(T_TIMEOUT)
    list(APPEND _forward TIMEOUT ${T_TIMEOUT})
  endif()
  if(T_NO_SANITIZE)
    list(APPEND _forward NO_SANITIZE)
  endif()
  concord_test_properties(${name} ${_forward})
endfunction()
