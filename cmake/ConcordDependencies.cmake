# Finds every dependency as a Debian bookworm package, working around the packaging faults listed in
# docs/conventions.md ("Debian package pitfalls"). Each one becomes an imported target concord::<name>.
# What the libraries' usage requirements name is found by ConcordLinkDependencies.cmake, which the
# installed package's concordConfig.cmake includes too (docs/install.md); the rest is the build's.
set(_concord_required REQUIRED)
set(_concord_quiet "")
include(ConcordLinkDependencies)

# LCM's code generator and its jar (the Java types for lcm-spy), found by FindLCM.cmake.
if(NOT LCM_GEN)
  message(FATAL_ERROR "lcm-gen not found (Debian package liblcm-bin)")
endif()
if(NOT LCM_JAR)
  message(FATAL_ERROR "lcm.jar not found in /usr/share/java (Debian package liblcm-java)")
endif()

find_library(GLFW_LIBRARY glfw)   # optional: the simulator's --viewer

# SuiteSparse 5.12: no CMake config or .pc (FindSuiteSparse.cmake). No library links CHOLMOD yet,
# so the installed package does not look for it.
find_package(SuiteSparse REQUIRED COMPONENTS CHOLMOD)
add_library(concord::cholmod INTERFACE IMPORTED)
target_link_libraries(concord::cholmod INTERFACE SuiteSparse::CHOLMOD)

if(CONCORD_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(CONCORD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
find_package(Java 17 COMPONENTS Development)   # for the lcm-spy types jar; optional
