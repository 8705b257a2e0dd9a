add_subdirectory(cli)
add_subdirectory(rbd)
add_subdirectory(lcm)
add_subdirectory(fuzz)
add_subdirectory(messages)
add_subdirectory(platform)
add_subdirectory(solver)
add_subdirectory(config)
add_subdirectory(paths)
add_subdirectory(closed_loop)
add_subdirectory(simulator)
add_subdirectory(integration)
add_subdirectory(coordinator)
add_subdirectory(report)
add_subdirectory(spy)
add_subdirectory(replay)
add_subdirectory(teleop)

# The installed package (docs/install.md): the build tree installed into a temporary prefix, the
# consumer project test/consumer built against it with find_package(concord) and run, an installed
# program and the installed launcher run (on its own LCM port, so alone like the launch tests).
add_test(NAME test_install_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/test_install_consumer.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CXX_COMPILER} ${CMAKE_CXX_COMPILER_LAUNCHER})
set_tests_properties(test_install_consumer PROPERTIES LABELS integration TIMEOUT 300 RUN_SERIAL TRUE)
