# FindSuiteSparse: SuiteSparse 5 (Debian bookworm's 5.12), which installs neither a CMake config nor
# a .pc. Shipped with concord's package. Components: CHOLMOD (the default and, so far, the only one).
#
#   find_package(SuiteSparse [COMPONENTS CHOLMOD])
#
# Imported target: SuiteSparse::CHOLMOD (libcholmod and libsuitesparseconfig, headers from
# <prefix>/include/suitesparse). Variables: SuiteSparse_FOUND, SuiteSparse_VERSION (from
# SuiteSparse_config.h), SuiteSparse_CHOLMOD_FOUND, CHOLMOD_INCLUDE_DIR, CHOLMOD_LIBRARY,
# SUITESPARSECONFIG_LIBRARY.
include(FindPackageHandleStandardArgs)

if(NOT SuiteSparse_FIND_COMPONENTS)
  set(SuiteSparse_FIND_COMPONENTS CHOLMOD)
endif()

foreach(_component IN LISTS SuiteSparse_FIND_COMPONENTS)
  if(NOT _component STREQUAL "CHOLMOD")
    set(SuiteSparse_${_component}_FOUND FALSE)
  endif()
endforeach()

find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig)
mark_as_advanced(CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY SUITESPARSECONFIG_LIBRARY)

set(SuiteSparse_VERSION "")
if(CHOLMOD_INCLUDE_DIR AND EXISTS "${CHOLMOD_INCLUDE_DIR}/SuiteSparse_config.h")
  file(STRINGS "${CHOLMOD_INCLUDE_DIR}/SuiteSparse_config.h" _suitesparse_version_lines
       REGEX "^#define SUITESPARSE_(MAIN|SUB|SUBSUB)_VERSION [0-9]+")
  foreach(_part MAIN SUB SUBSUB)
    string(REGEX REPLACE ".*SUITESPARSE_${_part}_VERSION ([0-9]+).*" "\\1" _suitesparse_${_part}
                         "${_suitesparse_version_lines}")
  endforeach()
  set(SuiteSparse_VERSION "${_suitesparse_MAIN}.${_suitesparse_SUB}.${_suitesparse_SUBSUB}")
  unset(_suitesparse_version_lines)
endif()

set(SuiteSparse_CHOLMOD_FOUND FALSE)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY AND SUITESPARSECONFIG_LIBRARY)
  set(SuiteSparse_CHOLMOD_FOUND TRUE)
endif()

find_package_handle_standard_args(SuiteSparse
  REQUIRED_VARS CHOLMOD_INCLUDE_DIR CHOLMOD_LIBRARY SUITESPARSECONFIG_LIBRARY
  VERSION_VAR SuiteSparse_VERSION HANDLE_COMPONENTS)

if(SuiteSparse_CHOLMOD_FOUND AND NOT TARGET SuiteSparse::CHOLMOD)
  add_library(SuiteSparse::CHOLMOD UNKNOWN IMPORTED)
  set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
    IMPORTED_LOCATION "${CHOLMOD_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CHOLMOD_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${SUITESPARSECONFIG_LIBRARY}")
endif()
