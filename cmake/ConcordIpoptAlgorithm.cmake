# The algorithm-level headers of exactly the installed Ipopt (IpIpoptAlg.hpp, IpAlgBuilder.hpp,
# IpPDFullSpaceSolver.hpp, ...), which Debian's coinor-libipopt-dev does not install: tools/setup.sh
# fetches them from Debian's source package of the installed version into a cache outside git
# (docs/ocp.md, "The lean call"). With them the solver library builds the lean one-iteration call
# (solver/lean_ipopt.hpp); without them, or when their version is not the installed library's, it
# builds the stock path (ReOptimizeTNLP) only, and says so here.
#
# Sets CONCORD_HAVE_IPOPT_ALGORITHM and, when true, the target concord::ipopt_algorithm (the headers
# as SYSTEM includes, after the installed ones, which take precedence where both have a file).

option(CONCORD_IPOPT_LEAN "Build the lean Ipopt call when the algorithm headers are available" ON)
set(CONCORD_IPOPT_SOURCE_DIR "" CACHE PATH
    "Where tools/setup.sh put the Ipopt headers (default ~/.cache/concord/ipopt-<Debian version>)")

set(CONCORD_HAVE_IPOPT_ALGORITHM OFF)

# The installed library's version, three ways: pkg-config, its IpoptConfig.h, and Debian's source
# version of the package (what tools/setup.sh fetched).
get_target_property(_ipopt_incs PkgConfig::CONCORD_IPOPT INTERFACE_INCLUDE_DIRECTORIES)
find_file(_ipopt_config_h IpoptConfig.h PATHS ${_ipopt_incs} NO_DEFAULT_PATH NO_CACHE)
set(_ipopt_config_version "")
if(_ipopt_config_h)
  file(STRINGS "${_ipopt_config_h}" _line REGEX "^#define IPOPT_VERSION \"")
  string(REGEX REPLACE ".*\"(.*)\".*" "\\1" _ipopt_config_version "${_line}")
endif()
set(_ipopt_debian_version "")
find_program(_dpkg_query dpkg-query NO_CACHE)
if(_dpkg_query)
  execute_process(COMMAND ${_dpkg_query} -W "-f=\${source:Version}" coinor-libipopt1v5
                  OUTPUT_VARIABLE _ipopt_debian_version ERROR_QUIET
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()

set(_dir "${CONCORD_IPOPT_SOURCE_DIR}")
if(NOT _dir AND DEFINED ENV{CONCORD_IPOPT_SOURCE_DIR})
  set(_dir "$ENV{CONCORD_IPOPT_SOURCE_DIR}")
endif()
if(NOT _dir)
  if(DEFINED ENV{XDG_CACHE_HOME} AND NOT "$ENV{XDG_CACHE_HOME}" STREQUAL "")
    set(_cache "$ENV{XDG_CACHE_HOME}")
  else()
    set(_cache "$ENV{HOME}/.cache")
  endif()
  set(_dir "${_cache}/concord/ipopt-${_ipopt_debian_version}")
endif()

set(_why "")
if(NOT CONCORD_IPOPT_LEAN)
  set(_why "CONCORD_IPOPT_LEAN is OFF")
elseif(NOT EXISTS "${_dir}/include/IpIpoptAlg.hpp")
  set(_why "no Ipopt algorithm headers in ${_dir} (tools/setup.sh fetches them)")
elseif(EXISTS "${_dir}/include/IpoptConfig.h")
  # The installed IpoptConfig.h is the one the library was configured with; the source's would be
  # found first by the fetched headers' quoted includes.
  set(_why "${_dir}/include holds an IpoptConfig.h (fetch again: tools/setup.sh)")
else()
  file(STRINGS "${_dir}/config_ipopt_default.h" _line REGEX "^#define IPOPT_VERSION \"")
  string(REGEX REPLACE ".*\"(.*)\".*" "\\1" _headers_version "${_line}")
  set(_headers_debian "")
  if(EXISTS "${_dir}/debian_version")
    file(STRINGS "${_dir}/debian_version" _headers_debian LIMIT_COUNT 1)
  endif()
  if(NOT _headers_version STREQUAL CONCORD_IPOPT_VERSION OR NOT _headers_version STREQUAL
                                                     _ipopt_config_version)
    set(_why "the headers in ${_dir} are Ipopt ${_headers_version}, the installed library \
${CONCORD_IPOPT_VERSION} (pkg-config), ${_ipopt_config_version} (IpoptConfig.h)")
  elseif(_ipopt_debian_version AND NOT _headers_debian STREQUAL _ipopt_debian_version)
    set(_why "the headers in ${_dir} are of Debian's ${_headers_debian}, the installed package \
is ${_ipopt_debian_version}")
  endif()
endif()

if(_why)
  message(STATUS "Ipopt: ${_why}: building the stock Ipopt path (ReOptimizeTNLP) only")
else()
  set(CONCORD_HAVE_IPOPT_ALGORITHM ON)
  add_library(concord::ipopt_algorithm INTERFACE IMPORTED)
  target_include_directories(concord::ipopt_algorithm SYSTEM INTERFACE "${_dir}/include")
  target_link_libraries(concord::ipopt_algorithm INTERFACE concord::ipopt)
  message(STATUS "Ipopt: algorithm headers of ${_headers_version} (Debian ${_headers_debian}) in \
${_dir}: building the lean Ipopt call")
endif()
