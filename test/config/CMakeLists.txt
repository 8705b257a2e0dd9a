concord_add_test(test_config_errors SOURCES test_config_errors.cpp LIBS concord_ocp)
concord_add_test(test_config_keys SOURCES test_config_keys.cpp LIBS concord_config)
# The real program's --check (the process, not the library): exits 2 on an unknown key.
concord_add_test(test_config_check SOURCES test_config_check.cpp)
target_compile_definitions(test_config_check
                           PRIVATE CONCORD_COORDINATOR="$<TARGET_FILE:concord_coordinator>")
add_dependencies(test_config_check concord_coordinator)
