# The dependencies that concord's libraries name in their usage requirements, each as the imported
# target concord::<name> (or the package's own target): what a program linking the libraries needs.
# The build includes this file (cmake/ConcordDependencies.cmake), and so does the installed
# concordConfig.cmake, with the find modules beside it (FindLCM.cmake) on CMAKE_MODULE_PATH.
#
# In: _concord_required, REQUIRED (the build: a missing dependency stops the configuration) or
# empty (the package config); _concord_quiet, QUIET or empty. Out: CONCORD_MISSING_DEPENDENCIES, the
# names of the dependencies not found. Works around the packaging faults listed in
# docs/conventions.md ("Debian package pitfalls").
set(CONCORD_MISSING_DEPENDENCIES "")

# Eigen 3.4
find_package(Eigen3 3.4 ${_concord_required} ${_concord_quiet} NO_MODULE)
if(NOT Eigen3_FOUND)
  list(APPEND CONCORD_MISSING_DEPENDENCIES "Eigen3 3.4")
endif()

# LCM 1.3.1: no CMake config, and lcm.pc needs glib's .pc: FindLCM.cmake.
find_package(LCM 1.3 ${_concord_required} ${_concord_quiet})
if(LCM_FOUND AND NOT TARGET concord::lcm)
  add_library(concord::lcm INTERFACE IMPORTED)
  target_link_libraries(concord::lcm INTERFACE LCM::lcm)
elseif(NOT LCM_FOUND)
  list(APPEND CONCORD_MISSING_DEPENDENCIES "LCM 1.3 (liblcm-dev)")
endif()

# Ipopt 3.11.9 (MUMPS) through pkg-config, under the prefix CONCORD_IPOPT (so that a program's own
# pkg_check_modules(IPOPT ...) keeps its variables).
find_package(PkgConfig ${_concord_required} ${_concord_quiet})
if(PkgConfig_FOUND)
  pkg_check_modules(CONCORD_IPOPT ${_concord_required} ${_concord_quiet} IMPORTED_TARGET ipopt>=3.11)
endif()
if(PkgConfig_FOUND AND CONCORD_IPOPT_FOUND AND NOT TARGET concord::ipopt)
  add_library(concord::ipopt INTERFACE IMPORTED)
  target_link_libraries(concord::ipopt INTERFACE PkgConfig::CONCORD_IPOPT)
  # The .pc gives its include dir as a normal one; make it SYSTEM so Ipopt's headers cannot fail
  # -Werror.
  get_target_property(_concord_ipopt_inc PkgConfig::CONCORD_IPOPT INTERFACE_INCLUDE_DIRECTORIES)
  if(_concord_ipopt_inc)
    set_target_properties(PkgConfig::CONCORD_IPOPT PROPERTIES
                          INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${_concord_ipopt_inc}")
  endif()
elseif(NOT PkgConfig_FOUND OR NOT CONCORD_IPOPT_FOUND)
  list(APPEND CONCORD_MISSING_DEPENDENCIES "Ipopt 3.11 (coinor-libipopt-dev, through pkg-config)")
endif()

# MUMPS 5.5, sequential (the one Ipopt links): called directly by solver/kkt_factor_cache.cpp.
find_path(MUMPS_INCLUDE_DIR dmumps_c.h ${_concord_required})
find_library(DMUMPS_SEQ_LIBRARY dmumps_seq ${_concord_required})
if(MUMPS_INCLUDE_DIR AND DMUMPS_SEQ_LIBRARY AND NOT TARGET concord::mumps)
  add_library(concord::mumps INTERFACE IMPORTED)
  target_include_directories(concord::mumps SYSTEM INTERFACE ${MUMPS_INCLUDE_DIR})
  target_link_libraries(concord::mumps INTERFACE ${DMUMPS_SEQ_LIBRARY})
elseif(NOT MUMPS_INCLUDE_DIR OR NOT DMUMPS_SEQ_LIBRARY)
  list(APPEND CONCORD_MISSING_DEPENDENCIES "MUMPS, sequential (libmumps-seq-dev)")
endif()

# urdfdom: its config has no version file, so no version here.
find_package(urdfdom ${_concord_required} ${_concord_quiet})
if(urdfdom_FOUND AND NOT TARGET concord::urdfdom)
  add_library(concord::urdfdom INTERFACE IMPORTED)
  target_include_directories(concord::urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(concord::urdfdom INTERFACE ${urdfdom_LIBRARIES})
elseif(NOT urdfdom_FOUND)
  list(APPEND CONCORD_MISSING_DEPENDENCIES "urdfdom (liburdfdom-dev)")
endif()

# MuJoCo 2.2.2: the packaged target names /usr/include/libqhull_r (only there with libqhull-dev) and
# its config looks for OpenGL; use the library and headers directly instead of that target.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h ${_concord_required})
find_library(MUJOCO_LIBRARY mujoco ${_concord_required})
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY AND NOT TARGET concord::mujoco)
  add_library(concord::mujoco INTERFACE IMPORTED)
  target_include_directories(concord::mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(concord::mujoco INTERFACE ${MUJOCO_LIBRARY})
elseif(NOT MUJOCO_INCLUDE_DIR OR NOT MUJOCO_LIBRARY)
  list(APPEND CONCORD_MISSING_DEPENDENCIES "MuJoCo 2.2 (libmujoco-dev)")
endif()

# OpenMP (GCC's libgomp).
find_package(OpenMP ${_concord_required} ${_concord_quiet} COMPONENTS CXX)
if(NOT OpenMP_CXX_FOUND)
  list(APPEND CONCORD_MISSING_DEPENDENCIES "OpenMP (C++)")
endif()

# yaml-cpp 0.7 (its target: yaml-cpp).
find_package(yaml-cpp ${_concord_required} ${_concord_quiet})
if(NOT yaml-cpp_FOUND)
  list(APPEND CONCORD_MISSING_DEPENDENCIES "yaml-cpp (libyaml-cpp-dev)")
endif()
