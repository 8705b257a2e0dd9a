# The installable package (docs/install.md): `cmake --install` puts the exported libraries, their
# headers under include/concord, the programs, the launcher and its scripts, the LCM types, models
# and config in place, and lib/cmake/concord/concordConfig.cmake for find_package(concord).
#
# concord_export(<target> <name> [INCLUDE_ROOT <dir>] [NO_HEADERS])
#   Exports the library <target> as concord::<name> (also its alias in the build tree), links it to
#   concord_abi, and gives it its include directory: in the build tree the source root (the
#   project's "common/rbd/model.hpp" paths), installed <includedir>/concord, where the headers of
#   the target's folder go (every *.hpp below it, keeping their paths). INCLUDE_ROOT <dir>: the
#   headers are the ones below <dir>, included by their paths from there (common/lcm/include:
#   <concord/lcm/channels.hpp>), installed into <includedir>. NO_HEADERS: the target installs its
#   own (lcmtypes).
#
# concord_abi (concord::abi): what every translation unit that includes concord's headers must
# share with the libraries, for an installed package: EIGEN_DONT_PARALLELIZE (the top-level
# CMakeLists says why), -march=native when the libraries were built with it (CONCORD_NATIVE: Eigen's
# alignment follows the instruction set, so a program compiled without it would mix two Eigens),
# and the sanitizers' link options (CONCORD_SANITIZE). The build tree has them all globally.
#
# concord_install_package(): the export set, concordConfig.cmake and its version file; called once,
# after every concord_export. A project library that an exported one links but that has no
# concord_export (a new library, say) is exported there too, as concord::<name without concord_>
# with its folder's headers, and named in a status line: give it its own concord_export. There, too,
# every exported target's include directories are made installable (the source root becomes
# include/concord; other folders of the source or build tree stay the build tree's), whatever
# target_include_directories calls its CMakeLists makes.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CONCORD_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/concord")
set(CONCORD_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/concord")
set(CONCORD_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/concord")

# How the installed files find each other: relative paths (the installed tree can be moved), or
# absolute ones when the install directories are. CONCORD_BIN_TO_DATA: from the programs' folder
# to the data directory (common/paths); CONCORD_TOOLS_TO_BIN and CONCORD_BIN_TO_TOOLS: between the
# scripts' folder and the programs' (tools/launch.sh, bin/concord_launch).
function(_concord_install_path out from to)
  if(IS_ABSOLUTE "${from}" OR IS_ABSOLUTE "${to}")
    set(_path "${CMAKE_INSTALL_PREFIX}/${to}")
    if(IS_ABSOLUTE "${to}")
      set(_path "${to}")
    endif()
  else()
    file(RELATIVE_PATH _path "/prefix/${from}" "/prefix/${to}")
  endif()
  set(${out} "${_path}" PARENT_SCOPE)
endfunction()
_concord_install_path(CONCORD_BIN_TO_DATA "${CMAKE_INSTALL_BINDIR}" "${CONCORD_INSTALL_DATADIR}")
_concord_install_path(CONCORD_TOOLS_TO_BIN "${CONCORD_INSTALL_DATADIR}/tools"
                      "${CMAKE_INSTALL_BINDIR}")
_concord_install_path(CONCORD_BIN_TO_TOOLS "${CMAKE_INSTALL_BINDIR}"
                      "${CONCORD_INSTALL_DATADIR}/tools")

add_library(concord_abi INTERFACE)
set_target_properties(concord_abi PROPERTIES EXPORT_NAME abi)
add_library(concord::abi ALIAS concord_abi)
target_compile_features(concord_abi INTERFACE cxx_std_17)
target_compile_definitions(concord_abi INTERFACE $<INSTALL_INTERFACE:EIGEN_DONT_PARALLELIZE>)
if(CONCORD_NATIVE)
  target_compile_options(concord_abi INTERFACE $<INSTALL_INTERFACE:-march=native>)
endif()
if(CONCORD_SANITIZE)
  target_link_options(concord_abi INTERFACE $<INSTALL_INTERFACE:-fsanitize=address$<COMMA>undefined>
                      $<INSTALL_INTERFACE:-fno-sanitize=vptr>)
endif()
install(TARGETS concord_abi EXPORT concordTargets)
set_property(GLOBAL APPEND PROPERTY CONCORD_EXPORTED_TARGETS concord_abi)

function(concord_export target name)
  cmake_parse_arguments(E "NO_HEADERS" "INCLUDE_ROOT" "" ${ARGN})
  _concord_scope(${target} _scope)
  if(E_INCLUDE_ROOT)
    target_include_directories(${target} ${_scope} $<BUILD_INTERFACE:${E_INCLUDE_ROOT}>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    install(DIRECTORY "${E_INCLUDE_ROOT}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
            FILES_MATCHING PATTERN "*.hpp")
  elseif(NOT E_NO_HEADERS)
    target_include_directories(${target} ${_scope} ${PROJECT_SOURCE_DIR})
    _concord_install_folder_headers("${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
  _concord_export_target(${target} ${name})
endfunction()

# PUBLIC, or INTERFACE for an interface library.
function(_concord_scope target out)
  get_target_property(_type ${target} TYPE)
  set(${out} PUBLIC PARENT_SCOPE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    set(${out} INTERFACE PARENT_SCOPE)
  endif()
endfunction()

# The headers of a folder of the source tree, into include/concord/<folder>, once per folder
# (solver/ holds the OCP and the solver's node).
function(_concord_install_folder_headers dir)
  file(RELATIVE_PATH _folder "${PROJECT_SOURCE_DIR}" "${dir}")
  get_property(_done GLOBAL PROPERTY CONCORD_INSTALLED_HEADER_FOLDERS)
  if(NOT _folder IN_LIST _done)
    set_property(GLOBAL APPEND PROPERTY CONCORD_INSTALLED_HEADER_FOLDERS "${_folder}")
    install(DIRECTORY "${dir}/" DESTINATION "${CONCORD_INSTALL_INCLUDEDIR}/${_folder}"
            FILES_MATCHING PATTERN "*.hpp")
  endif()
endfunction()

# The rest of concord_export: the export name, the alias, concord_abi, the install rule.
function(_concord_export_target target name)
  _concord_scope(${target} _scope)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  if(NOT TARGET concord::${name})
    add_library(concord::${name} ALIAS ${target})
  endif()
  target_link_libraries(${target} ${_scope} concord_abi)
  install(TARGETS ${target} EXPORT concordTargets
          ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
          RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  set_property(GLOBAL APPEND PROPERTY CONCORD_EXPORTED_TARGETS ${target})
endfunction()

# An exported target's include directories: the source root becomes include/concord once
# installed; other folders of the source or build tree stay the build tree's.
function(_concord_install_includes target)
  get_target_property(_includes ${target} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT _includes)
    return()
  endif()
  set(_fixed "")
  foreach(_dir IN LISTS _includes)
    string(FIND "${_dir}/" "${PROJECT_SOURCE_DIR}/" _in_source)
    string(FIND "${_dir}/" "${PROJECT_BINARY_DIR}/" _in_build)
    if(_dir STREQUAL PROJECT_SOURCE_DIR)
      list(APPEND _fixed "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>"
                         "$<INSTALL_INTERFACE:${CONCORD_INSTALL_INCLUDEDIR}>")
    elseif(_in_source EQUAL 0 OR _in_build EQUAL 0)
      list(APPEND _fixed "$<BUILD_INTERFACE:${_dir}>")
    else()
      list(APPEND _fixed "${_dir}")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES _fixed)
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_fixed}")
endfunction()

# The project's own libraries that <target> links (directly, or for a static library PRIVATE:
# $<LINK_ONLY:...>), aliases resolved; what only the build tree links ($<BUILD_INTERFACE:...>) and
# imported targets left out.
function(_concord_linked_libraries target out)
  set(_result "")
  foreach(_property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(_items ${target} ${_property})
    if(NOT _items)
      continue()
    endif()
    foreach(_item IN LISTS _items)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" _item "${_item}")
      if(_item MATCHES "[$<>]" OR NOT TARGET "${_item}")
        continue()
      endif()
      get_target_property(_aliased "${_item}" ALIASED_TARGET)
      if(_aliased)
        set(_item "${_aliased}")
      endif()
      get_target_property(_imported "${_item}" IMPORTED)
      if(NOT _imported)
        list(APPEND _result "${_item}")
      endif()
    endforeach()
  endforeach()
  set(${out} "${_result}" PARENT_SCOPE)
endfunction()

function(concord_install_package)
  # A library that an exported one links must be exported too: one that has no concord_export of its
  # own (a new one, say) is exported here as concord::<its name without concord_>, its folder's
  # headers with it, and named in a status line (give it a concord_export in its CMakeLists).
  get_property(_queue GLOBAL PROPERTY CONCORD_EXPORTED_TARGETS)
  set(_added "")
  while(_queue)
    list(POP_FRONT _queue _target)
    _concord_linked_libraries(${_target} _linked)
    foreach(_lib IN LISTS _linked)
      get_property(_exported GLOBAL PROPERTY CONCORD_EXPORTED_TARGETS)
      if(_lib IN_LIST _exported)
        continue()
      endif()
      string(REGEX REPLACE "^concord_" "" _name "${_lib}")
      get_target_property(_dir ${_lib} SOURCE_DIR)
      string(FIND "${_dir}/" "${PROJECT_SOURCE_DIR}/" _in_source)
      if(_in_source EQUAL 0)
        _concord_install_folder_headers("${_dir}")
      endif()
      _concord_export_target(${_lib} ${_name})
      list(APPEND _queue ${_lib})
      list(APPEND _added ${_lib})
    endforeach()
  endwhile()
  get_property(_exported GLOBAL PROPERTY CONCORD_EXPORTED_TARGETS)
  foreach(_target IN LISTS _exported)
    _concord_install_includes(${_target})
  endforeach()
  if(_added)
    list(JOIN _added ", " _added)
    message(STATUS "concord package: also exported, as exported libraries link them: ${_added}")
  endif()

  install(EXPORT concordTargets NAMESPACE concord:: DESTINATION "${CONCORD_INSTALL_CMAKEDIR}")
  configure_package_config_file(
    "${PROJECT_SOURCE_DIR}/cmake/concordConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/cmake/concordConfig.cmake"
    INSTALL_DESTINATION "${CONCORD_INSTALL_CMAKEDIR}"
    PATH_VARS CONCORD_INSTALL_DATADIR CONCORD_INSTALL_INCLUDEDIR)
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/cmake/concordConfigVersion.cmake"
                                   COMPATIBILITY SameMinorVersion)
  install(FILES "${PROJECT_BINARY_DIR}/cmake/concordConfig.cmake"
                "${PROJECT_BINARY_DIR}/cmake/concordConfigVersion.cmake"
                "${PROJECT_SOURCE_DIR}/cmake/ConcordLinkDependencies.cmake"
                "${PROJECT_SOURCE_DIR}/cmake/FindLCM.cmake"
                "${PROJECT_SOURCE_DIR}/cmake/FindSuiteSparse.cmake"
          DESTINATION "${CONCORD_INSTALL_CMAKEDIR}")
endfunction()
