# Warnings for concord's own targets only (third-party headers come in as SYSTEM includes).
function(concord_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(CONCORD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
