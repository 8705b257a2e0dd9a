# concord_lcm_types(<target> <file.lcm>...)
#
# Generates, at build time, the C++ headers of the given LCM types into ${CMAKE_BINARY_DIR}/lcmtypes/cpp
# (never into the source tree) and creates the INTERFACE library <target> that puts them on the include
# path (as SYSTEM, so generated code cannot trip -Werror) and links concord::lcm. The alias is
# concord::<target without a leading "concord_">, so concord_lcmtypes -> concord::lcmtypes.
# Include a type as <package/struct.hpp>, e.g. #include <concord/robot_state_t.hpp>.
#
# If javac and jar were found (find_package(Java ... COMPONENTS Development)), it also builds, as part
# of ALL, ${CMAKE_BINARY_DIR}/lcmtypes/<target>.jar with the Java classes of the types (for lcm-spy);
# its path is the target property CONCORD_LCM_JAR, and the jar target is <target>_jar.
#
# cmake --install puts the headers into <includedir> (<includedir>/concord/robot_state_t.hpp, found
# through the installed target's include directory), and the .lcm files and the jar into
# <datadir>/concord/lcmtypes (CONCORD_INSTALL_DATADIR, cmake/ConcordInstall.cmake).
#
# LCM 1.3.1 pitfalls handled here: lcm-gen wants its output folder to exist, and it can print an error
# and still exit 0, so every header (and Java source) expected from the struct declarations is deleted
# before and checked after each run. C++ code is generated with --cpp-std c++11 so that `const` members
# become `static constexpr` (implicitly inline in C++17: they can be odr-used, e.g. in EXPECT_EQ).
# The generated decode() of a string computes its decoded length minus one in int: a corrupt length
# of INT_MIN overflows (undefined behaviour, which UndefinedBehaviorSanitizer stops; test/fuzz found
# it). The C++ headers are patched to subtract in int64_t: a negative length then asks
# std::string::assign for more than max_size(), which throws std::length_error, as a length of 0
# already did, and lcmutil::decode reports a corrupt message.
#
# This file doubles as the check script: cmake -DCONCORD_LCM_EXPECT=<files> -P ConcordLcmTypes.cmake
# fails unless every listed file exists; with -DCONCORD_LCM_PATCH_CPP=ON it also patches the listed
# C++ headers as above, and fails if a string's decoding is not the one it knows.

if(CMAKE_SCRIPT_MODE_FILE AND DEFINED CONCORD_LCM_EXPECT)
  set(_missing "")
  foreach(_f IN LISTS CONCORD_LCM_EXPECT)
    if(NOT EXISTS "${_f}")
      list(APPEND _missing "${_f}")
    endif()
  endforeach()
  if(_missing)
    list(JOIN _missing "\n  " _missing_text)
    message(FATAL_ERROR "lcm-gen did not produce (see its messages above):\n  ${_missing_text}")
  endif()
  if(CONCORD_LCM_PATCH_CPP)
    foreach(_f IN LISTS CONCORD_LCM_EXPECT)
      file(READ "${_f}" _text)
      # this->field.assign(buf + offset + pos, __field_len__ - 1);  (or __elem_len -  1 in arrays)
      string(REGEX MATCHALL "\\.assign\\(" _assigns "${_text}")
      string(REGEX REPLACE "(__[A-Za-z0-9_]+_len__|__elem_len) +- +1\\);"
             "static_cast<int64_t>(\\1) - 1);" _patched "${_text}")
      string(REGEX MATCHALL "static_cast<int64_t>\\(__" _before "${_text}")
      string(REGEX MATCHALL "static_cast<int64_t>\\(__" _after "${_patched}")
      list(LENGTH _assigns _n_assigns)
      list(LENGTH _before _n_before)
      list(LENGTH _after _n_after)
      math(EXPR _n_patched "${_n_after} - ${_n_before}")
      if(NOT _n_patched EQUAL _n_assigns)
        message(FATAL_ERROR "${_f}: ${_n_assigns} string decodes but ${_n_patched} patched: "
                            "not the code of lcm-gen 1.3.1 (cmake/ConcordLcmTypes.cmake)")
      endif()
      if(_n_patched GREATER 0)
        file(WRITE "${_f}" "${_patched}")
      endif()
    endforeach()
  endif()
  return()
endif()

set(_CONCORD_LCM_TYPES_MODULE "${CMAKE_CURRENT_LIST_FILE}")

# Lists, in <out_var>, "package/struct" for every struct declared in the .lcm file <lcm_file>.
function(_concord_lcm_structs lcm_file out_var)
  file(READ "${lcm_file}" _text)
  # Drop comments: // to the end of the line, and /* ... */ (marked by two control characters first,
  # since CMake's regular expressions have no non-greedy match).
  string(ASCII 1 _open)
  string(ASCII 2 _close)
  string(REGEX REPLACE "//[^\n]*" "" _text "${_text}")
  string(REPLACE "/*" "${_open}" _text "${_text}")
  string(REPLACE "*/" "${_close}" _text "${_text}")
  string(REGEX REPLACE "${_open}[^${_close}]*${_close}" "" _text "${_text}")
  set(_package "")
  if(_text MATCHES "(^|[ \t\r\n;])package[ \t\r\n]+([A-Za-z_][A-Za-z0-9_.]*)[ \t\r\n]*;")
    string(REPLACE "." "/" _package "${CMAKE_MATCH_2}/")
  endif()
  string(REGEX MATCHALL "(^|[ \t\r\n;}])struct[ \t\r\n]+[A-Za-z_][A-Za-z0-9_]*" _decls "${_text}")
  set(_structs "")
  foreach(_decl IN LISTS _decls)
    string(REGEX REPLACE ".*struct[ \t\r\n]+" "" _name "${_decl}")
    list(APPEND _structs "${_package}${_name}")
  endforeach()
  if(NOT _structs)
    message(FATAL_ERROR "${lcm_file}: no struct declaration found")
  endif()
  set(${out_var} "${_structs}" PARENT_SCOPE)
endfunction()

function(concord_lcm_types target)
  set(_lcm_files "")
  foreach(_f IN LISTS ARGN)
    get_filename_component(_abs "${_f}" ABSOLUTE)
    list(APPEND _lcm_files "${_abs}")
  endforeach()
  if(NOT _lcm_files)
    message(FATAL_ERROR "concord_lcm_types(${target}): no .lcm files given")
  endif()
  # The expected outputs come from the struct declarations: re-configure when a file changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_lcm_files})

  set(_structs "")
  foreach(_f IN LISTS _lcm_files)
    _concord_lcm_structs("${_f}" _s)
    list(APPEND _structs ${_s})
  endforeach()
  list(SORT _structs)
  set(_dups "${_structs}")
  list(REMOVE_DUPLICATES _dups)
  if(NOT _dups STREQUAL _structs)
    message(FATAL_ERROR "concord_lcm_types(${target}): a struct is declared twice in: ${_lcm_files}")
  endif()

  set(_root "${CMAKE_BINARY_DIR}/lcmtypes")
  set(_cpp_dir "${_root}/cpp")
  set(_headers "")
  foreach(_s IN LISTS _structs)
    list(APPEND _headers "${_cpp_dir}/${_s}.hpp")
  endforeach()

  add_custom_command(
    OUTPUT ${_headers}
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${_cpp_dir}"
    COMMAND "${CMAKE_COMMAND}" -E rm -f ${_headers}
    COMMAND "${LCM_GEN}" --cpp --cpp-std c++11 --cpp-hpath "${_cpp_dir}" ${_lcm_files}
    COMMAND "${CMAKE_COMMAND}" "-DCONCORD_LCM_EXPECT=${_headers}" -DCONCORD_LCM_PATCH_CPP=ON
            -P "${_CONCORD_LCM_TYPES_MODULE}"
    DEPENDS ${_lcm_files} "${LCM_GEN}" "${_CONCORD_LCM_TYPES_MODULE}"
    COMMENT "lcm-gen --cpp: ${target}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS ${_headers})

  add_library(${target} INTERFACE)
  string(REGEX REPLACE "^concord_" "" _alias "${target}")
  add_library(concord::${_alias} ALIAS ${target})
  target_include_directories(${target} SYSTEM INTERFACE "$<BUILD_INTERFACE:${_cpp_dir}>"
                                                        "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  install(DIRECTORY "${_cpp_dir}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
          FILES_MATCHING PATTERN "*.hpp")
  install(FILES ${_lcm_files} DESTINATION "${CONCORD_INSTALL_DATADIR}/lcmtypes")
  target_link_libraries(${target} INTERFACE concord::lcm)
  # Followed transitively: whatever links <target> waits for the headers.
  add_dependencies(${target} ${target}_generate)

  if(Java_JAVAC_EXECUTABLE AND Java_JAR_EXECUTABLE)
    set(_java_dir "${_root}/java/${target}")
    set(_java_src "${_java_dir}/src")
    set(_java_classes "${_java_dir}/classes")
    set(_jar "${_root}/${target}.jar")
    set(_java_files "")
    foreach(_s IN LISTS _structs)
      list(APPEND _java_files "${_java_src}/${_s}.java")
    endforeach()
    add_custom_command(
      OUTPUT ${_java_files}
      COMMAND "${CMAKE_COMMAND}" -E rm -rf "${_java_src}"
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${_java_src}"
      COMMAND "${LCM_GEN}" --java --jpath "${_java_src}" ${_lcm_files}
      COMMAND "${CMAKE_COMMAND}" "-DCONCORD_LCM_EXPECT=${_java_files}" -P "${_CONCORD_LCM_TYPES_MODULE}"
      DEPENDS ${_lcm_files} "${LCM_GEN}" "${_CONCORD_LCM_TYPES_MODULE}"
      COMMENT "lcm-gen --java: ${target}"
      VERBATIM)
    add_custom_command(
      OUTPUT "${_jar}"
      COMMAND "${CMAKE_COMMAND}" -E rm -rf "${_java_classes}"
      COMMAND "${CMAKE_COMMAND}" -E make_directory "${_java_classes}"
      COMMAND "${Java_JAVAC_EXECUTABLE}" -nowarn -encoding UTF-8 -cp "${LCM_JAR}"
              -d "${_java_classes}" ${_java_files}
      COMMAND "${Java_JAR_EXECUTABLE}" cf "${_jar}" -C "${_java_classes}" .
      DEPENDS ${_java_files} "${LCM_JAR}"
      COMMENT "javac + jar: ${_jar}"
      VERBATIM)
    add_custom_target(${target}_jar ALL DEPENDS "${_jar}")
    set_target_properties(${target} PROPERTIES CONCORD_LCM_JAR "${_jar}")
    install(FILES "${_jar}" DESTINATION "${CONCORD_INSTALL_DATADIR}/lcmtypes")
  else()
    message(STATUS "concord_lcm_types(${target}): no javac/jar found, so no Java types for lcm-spy")
  endif()
endfunction()
