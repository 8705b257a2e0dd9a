# The decoding path of every receiver as a fuzz target (decode_target.hpp): lcmutil::decode,
# find_error() with the receiver's sizes and MessageFilter::check, for every lcmtype.
add_library(concord_fuzz_decode_target STATIC decode_target.cpp seeds.cpp)
target_include_directories(concord_fuzz_decode_target PRIVATE ${PROJECT_SOURCE_DIR}/test/lcm)
target_link_libraries(concord_fuzz_decode_target PUBLIC concord::lcm_util)
concord_warnings(concord_fuzz_decode_target)

# Our own driver: seeded mutation for a bounded time, with the project's compiler (a unit test: a
# fixed seed, no network; under AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/).
add_executable(fuzz_decode fuzz_decode.cpp)
target_link_libraries(fuzz_decode PRIVATE concord_fuzz_decode_target concord_cli)
concord_warnings(fuzz_decode)
add_test(NAME test_fuzz_decode
         COMMAND fuzz_decode --seed 1 --seconds 4
                 --failure-file ${CMAKE_CURRENT_BINARY_DIR}/fuzz_decode_failure.bin)
concord_test_properties(test_fuzz_decode TARGET fuzz_decode LABELS unit TIMEOUT 60)

# libFuzzer, when the compiler is clang (a tree of its own: CXX=clang++-14, and for the OpenMP that
# the rest of the project finds, -DOpenMP_CXX_FLAGS=-fopenmp -DOpenMP_CXX_LIB_NAMES=gomp
# -DOpenMP_gomp_LIBRARY=<libgomp.so>; docs/faults.md): the same target behind
# LLVMFuzzerTestOneInput, coverage-guided, from the driver's seeds, for a bounded time. Its sources
# and lcm_util's are compiled into it once more, so that the whole decoding path (the generated
# decoders inline in the target, validate.cpp, the filter, the guard) is instrumented for coverage.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(fuzz_decode_libfuzzer libfuzzer_target.cpp decode_target.cpp seeds.cpp
                 ${PROJECT_SOURCE_DIR}/common/lcm/src/decode_guard.cpp
                 ${PROJECT_SOURCE_DIR}/common/lcm/src/message_filter.cpp
                 ${PROJECT_SOURCE_DIR}/common/lcm/src/validate.cpp)
  target_include_directories(fuzz_decode_libfuzzer PRIVATE ${PROJECT_SOURCE_DIR}/test/lcm
                             ${PROJECT_SOURCE_DIR}/common/lcm/include)
  target_link_libraries(fuzz_decode_libfuzzer PRIVATE concord::lcmtypes concord_control)
  target_compile_options(fuzz_decode_libfuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_decode_libfuzzer PRIVATE -fsanitize=fuzzer)
  concord_warnings(fuzz_decode_libfuzzer)
  add_dependencies(fuzz_decode_libfuzzer fuzz_decode)  # run_libfuzzer.sh takes the seeds from it
  add_test(NAME test_fuzz_decode_libfuzzer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_libfuzzer.sh $<TARGET_FILE:fuzz_decode>
                   $<TARGET_FILE:fuzz_decode_libfuzzer> ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer 4)
  concord_test_properties(test_fuzz_decode_libfuzzer TARGET fuzz_decode_libfuzzer LABELS unit
                          TIMEOUT 60)
endif()
