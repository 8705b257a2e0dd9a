# Finds every dependency as a Debian bookworm package, working around the packaging faults listed in
# docs/conventions.md ("Debian package pitfalls"). Each one becomes an imported target concord::<name>.
include(FindPkgConfig)

# Eigen 3.4
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# LCM 1.3.1: no CMake config; lcm.pc needs glib's .pc, so find the library and headers directly.
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
find_file(LCM_JAR lcm.jar PATHS /usr/share/java REQUIRED)
add_library(concord::lcm INTERFACE IMPORTED)
target_include_directories(concord::lcm SYSTEM INTERFACE ${LCM_INCLUDE_DIR})
target_link_libraries(concord::lcm INTERFACE ${LCM_LIBRARY})

# Ipopt 3.11.9 (MUMPS) through pkg-config.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)
add_library(concord::ipopt INTERFACE IMPORTED)
target_link_libraries(concord::ipopt INTERFACE PkgConfig::IPOPT)
# The .pc gives its include dir as a normal one; make it SYSTEM so Ipopt's headers cannot fail -Werror.
get_target_property(_ipopt_inc PkgConfig::IPOPT INTERFACE_INCLUDE_DIRECTORIES)
if(_ipopt_inc)
  set_target_properties(PkgConfig::IPOPT PROPERTIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_ipopt_inc}")
endif()

# MUMPS 5.5, sequential (the one Ipopt links): called directly by solver/kkt_factor_cache.cpp.
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)
find_library(DMUMPS_SEQ_LIBRARY dmumps_seq REQUIRED)
add_library(concord::mumps INTERFACE IMPORTED)
target_include_directories(concord::mumps SYSTEM INTERFACE ${MUMPS_INCLUDE_DIR})
target_link_libraries(concord::mumps INTERFACE ${DMUMPS_SEQ_LIBRARY})

# urdfdom: its config has no version file, so no version here.
find_package(urdfdom REQUIRED)
add_library(concord::urdfdom INTERFACE IMPORTED)
target_include_directories(concord::urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(concord::urdfdom INTERFACE ${urdfdom_LIBRARIES})

# MuJoCo 2.2.2: the packaged target names /usr/include/libqhull_r (only there with libqhull-dev) and
# its config looks for OpenGL; use the library and headers directly instead of that target.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(concord::mujoco INTERFACE IMPORTED)
target_include_directories(concord::mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(concord::mujoco INTERFACE ${MUJOCO_LIBRARY})
find_library(GLFW_LIBRARY glfw)   # optional: the simulator's --viewer

# OpenMP (GCC's libgomp).
find_package(OpenMP REQUIRED COMPONENTS CXX)

# SuiteSparse 5.12: no CMake config or .pc.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(concord::cholmod INTERFACE IMPORTED)
target_include_directories(concord::cholmod SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(concord::cholmod INTERFACE ${CHOLMOD_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})

if(CONCORD_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(CONCORD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
find_package(Java 17 COMPONENTS Development)   # for the lcm-spy types jar; optional
