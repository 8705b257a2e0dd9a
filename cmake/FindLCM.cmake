# FindLCM: LCM (Lightweight Communications and Marshalling), which installs neither a CMake config
# nor a usable .pc (Debian's lcm.pc 1.3.1 needs glib's). Shipped with concord's package.
#
#   find_package(LCM [version])
#
# Imported target: LCM::lcm (the C library and the header-only C++ wrapper, lcm/lcm-cpp.hpp).
# Variables: LCM_FOUND, LCM_VERSION (from lcm/lcm.h), LCM_INCLUDE_DIR, LCM_LIBRARY, and, where
# installed (not required), LCM_GEN (the lcm-gen program) and LCM_JAR (lcm.jar, for Java types).
include(FindPackageHandleStandardArgs)

find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp)
find_library(LCM_LIBRARY lcm)
find_program(LCM_GEN lcm-gen)
find_file(LCM_JAR lcm.jar PATHS /usr/share/java)
mark_as_advanced(LCM_INCLUDE_DIR LCM_LIBRARY LCM_GEN LCM_JAR)

set(LCM_VERSION "")
if(LCM_INCLUDE_DIR AND EXISTS "${LCM_INCLUDE_DIR}/lcm/lcm.h")
  file(STRINGS "${LCM_INCLUDE_DIR}/lcm/lcm.h" _lcm_version_lines
       REGEX "^#define LCM_(MAJOR|MINOR|MICRO)_VERSION [0-9]+")
  foreach(_part MAJOR MINOR MICRO)
    string(REGEX REPLACE ".*LCM_${_part}_VERSION ([0-9]+).*" "\\1" _lcm_${_part}
                         "${_lcm_version_lines}")
  endforeach()
  set(LCM_VERSION "${_lcm_MAJOR}.${_lcm_MINOR}.${_lcm_MICRO}")
  unset(_lcm_version_lines)
endif()

find_package_handle_standard_args(LCM REQUIRED_VARS LCM_LIBRARY LCM_INCLUDE_DIR
                                  VERSION_VAR LCM_VERSION)

if(LCM_FOUND AND NOT TARGET LCM::lcm)
  add_library(LCM::lcm UNKNOWN IMPORTED)
  set_target_properties(LCM::lcm PROPERTIES IMPORTED_LOCATION "${LCM_LIBRARY}"
                                            INTERFACE_INCLUDE_DIRECTORIES "${LCM_INCLUDE_DIR}")
endif()
