# Warnings for concord's own targets only (third-party headers come in as SYSTEM includes).
function(concord_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(CONCORD_SANITIZE)
    # GCC 12's flow analysis under -fsanitize at -O1 reports uninitialized members inside
    # libstdc++ (std::regex's automaton in test_config_errors.cpp) that are not: the warning stays
    # on in the normal build, which is where it means something. On a CPU with AVX-512
    # (-march=native) it also reports the deliberately undefined operand of GCC's own AVX-512
    # intrinsics (_mm512_undefined_pd in avx512fintrin.h, inlined into Eigen's packet transpose)
    # as used uninitialized: -Wuninitialized too, under the sanitizers only.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized -Wno-uninitialized)
  endif()
  if(CONCORD_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # With AVX (-march=native), GCC 12 flags Eigen's vectorized assignment of a 3-vector into a
    # dynamic vector's segment (solver/cost_terms.cpp) as reading 32 bytes of a 24-byte object:
    # the packet loop it sees never runs for 3 elements (a known false positive of GCC 12 with
    # Eigen 3.4); and, as under the sanitizers, its flow analysis reports fixed-size Eigen vectors
    # assigned in a loop's first pass as maybe uninitialized (test/coordinator/test_admm_update.cpp).
    # Both warnings stay on in the default build, where they mean something.
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-maybe-uninitialized)
  endif()
  if(CONCORD_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
