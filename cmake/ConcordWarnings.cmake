# Warnings for concord's own targets only (third-party headers come in as SYSTEM includes).
function(concord_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(CONCORD_SANITIZE)
    # GCC 12's flow analysis under -fsanitize at -O1 reports uninitialized members inside
    # libstdc++ (std::regex's automaton in test_config_errors.cpp) that are not: the warning stays
    # on in the normal build, which is where it means something.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
  if(CONCORD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
