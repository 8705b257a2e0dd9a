#!/usr/bin/env bash
# The unit and component tests (ctest label sanitize) built with AddressSanitizer and
# UndefinedBehaviorSanitizer in their own tree, build-asan/ (or $CONCORD_ASAN_BUILD_DIR); the
# fuzzed message decoding of test_lcm_* included. .ci/run runs it after the main suite.
# Usage: tools/test_sanitizers.sh [ctest arguments...]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export CONCORD_BUILD_DIR=${CONCORD_ASAN_BUILD_DIR:-$root/build-asan}
export CONCORD_SANITIZE=ON
export CONCORD_CMAKE_ARGS="-DCONCORD_BUILD_BENCHMARKS=OFF"
"$root/tools/build.sh"
# Leaks are reported (and fail a test) except in the libraries concord does not own.
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp:print_suppressions=0"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
export UBSAN_OPTIONS="print_stacktrace=1"
cd "$CONCORD_BUILD_DIR"
ctest --output-on-failure -j "${CONCORD_JOBS:-$(nproc)}" -L sanitize "$@"
