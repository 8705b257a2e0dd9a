cmake_minimum_required(VERSION 3.25)
project(concord VERSION 0.1.0 LANGUAGES C CXX)

# Distributed whole-body MPC for legged robots: see README.md and docs/.

option(CONCORD_WERROR "Treat warnings of concord's own targets as errors (on in CI)" OFF)
option(CONCORD_BUILD_TESTS "Build the ctest suite" ON)
option(CONCORD_BUILD_BENCHMARKS "Build the benchmarks (never part of ctest)" ON)
option(CONCORD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer; the unit and \
component tests get the label sanitize (tools/test_sanitizers.sh)" OFF)
option(CONCORD_NATIVE "Compile for this machine's instruction set (-march=native); tools/build.sh \
turns it on for the local build" OFF)
option(CONCORD_IPOPT_FREE_TIMERS "Define Ipopt::CpuTime() and Ipopt::SysTime() in the solver library \
as returning 0, so that Ipopt's timers make no getrusage calls; Ipopt's max_cpu_time then never \
triggers (the wall-clock budget stays; docs/ocp.md)" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Eigen must not spread its matrix products over OpenMP threads (OpenMP is linked for the
# evaluation threads): on these small blocks the spinning workers cost more than the product, and
# they take the cores of the other solver processes. Defined for every target, so that all
# translation units see the same Eigen.
add_compile_definitions(EIGEN_DONT_PARALLELIZE)

if(CONCORD_SANITIZE)
  # Every target, so that allocations and frees match across libraries; an undefined-behaviour
  # finding stops the program (a test then fails) instead of only printing.
  # (No vptr check: LCM's header-only C++ wrapper, lcm-cpp-impl.hpp, trips it on every message.)
  # -O1 -g1 after the build type's -O3 (the last -O counts): AddressSanitizer's advice, -O1 for
  # reports that match the source and a quicker build, line tables (-g1) for file:line in the
  # reports without the full debug information, which cost about 40 % more compile time on
  # solver/riccati_kkt.cpp (tools/test_sanitizers.sh, docs/faults.md).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -O1 -g1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

if(CONCORD_NATIVE)
  # Every target, as EIGEN_DONT_PARALLELIZE above: Eigen's alignment and vector types follow the
  # instruction set, so translation units built with and without it must never be mixed.
  add_compile_options(-march=native)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ConcordDependencies)
include(ConcordIpoptAlgorithm)
include(ConcordWarnings)
include(ConcordLcmTypes)
include(ConcordTesting)
include(ConcordInstall)

# Paths the tests and benchmarks find the robot models and configs by (no absolute paths in the
# sources). The programs find them in their data directory instead (common/paths: installed,
# <prefix>/share/concord; in the build tree, build/share/concord, whose config and models are links
# to the source's; or $CONCORD_DATA_DIR), so that an installed program never reads the source tree.
set(CONCORD_MODELS_DIR ${PROJECT_SOURCE_DIR}/models)
set(CONCORD_CONFIG_DIR ${PROJECT_SOURCE_DIR}/config)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/concord)
foreach(_data config models)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${_data} ${PROJECT_BINARY_DIR}/share/concord/${_data}
       SYMBOLIC)
endforeach()

add_subdirectory(lcmtypes)
add_subdirectory(common)
add_subdirectory(solver)
add_subdirectory(simulator)
add_subdirectory(coordinator)
add_subdirectory(in_process)
add_subdirectory(analysis)
add_subdirectory(teleop)
add_subdirectory(tools)

# cmake --install (docs/install.md): the programs, the launcher and the scripts it runs, models and
# config; the libraries, headers and LCM types install themselves (concord_export,
# concord_lcm_types).
set(_programs concord_simulator concord_solver concord_coordinator concord_teleop
              concord_log_summary concord_log_report concord_resolve concord_closed_loop
              concord_model_info concord_delay_relay)
if(TARGET concord_render)
  list(APPEND _programs concord_render)
endif()
install(TARGETS ${_programs} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY config models DESTINATION ${CONCORD_INSTALL_DATADIR})
install(PROGRAMS tools/launch.sh tools/plot_run.py tools/render.sh tools/replay.sh tools/lcm_spy.sh
        DESTINATION ${CONCORD_INSTALL_DATADIR}/tools)
# The launcher's bin/concord_launch, and tools/install_layout.sh, which tells the installed scripts
# where the programs are (relative to themselves, so that the tree can be moved).
configure_file(cmake/install_layout.sh.in cmake/install_layout.sh @ONLY)
configure_file(cmake/concord_launch.in cmake/concord_launch @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/cmake/install_layout.sh
        DESTINATION ${CONCORD_INSTALL_DATADIR}/tools)
install(PROGRAMS ${PROJECT_BINARY_DIR}/cmake/concord_launch DESTINATION ${CMAKE_INSTALL_BINDIR})
concord_install_package()

if(CONCORD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(CONCORD_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
