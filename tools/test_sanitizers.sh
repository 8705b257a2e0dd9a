#!/usr/bin/env bash
# The unit and component tests (ctest label sanitize) built with AddressSanitizer and
# UndefinedBehaviorSanitizer in their own tree, build-asan/ (or $CONCORD_ASAN_BUILD_DIR), at -O1
# with line tables (CMakeLists.txt); the fuzzed message decoding of test_lcm_* and the seeded
# mutation fuzzing of test_fuzz_decode included. Only what those tests need is built (the target
# concord_sanitize_tests, cmake/ConcordTesting.cmake). .ci/run runs it after the main suite.
# Usage: tools/test_sanitizers.sh [ctest arguments...]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export CONCORD_BUILD_DIR=${CONCORD_ASAN_BUILD_DIR:-$root/build-asan}
export CONCORD_SANITIZE=ON
export CONCORD_CMAKE_ARGS="-DCONCORD_BUILD_BENCHMARKS=OFF"
export CONCORD_BUILD_TARGETS=concord_sanitize_tests
start=$SECONDS
"$root/tools/build.sh"
built=$SECONDS
# Leaks are reported (and fail a test) except in the libraries concord does not own.
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp:print_suppressions=0"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1"
cd "$CONCORD_BUILD_DIR"
status=0
ctest --output-on-failure -j "${CONCORD_JOBS:-$(nproc)}" -L sanitize "$@" || status=$?
echo "test_sanitizers.sh: build $((built - start)) s, tests $((SECONDS - built)) s"
exit "$status"
