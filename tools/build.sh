#!/usr/bin/env bash
# Configures and builds concord into build/ (or $CONCORD_BUILD_DIR). Used by tools/run.sh and
# tools/test.sh; CONCORD_WERROR=ON turns the project's warnings into errors (CI does),
# CONCORD_SANITIZE=ON builds with AddressSanitizer and UndefinedBehaviorSanitizer
# (tools/test_sanitizers.sh); CONCORD_BUILD_TARGETS="a b" builds only those targets (default: all).
# CONCORD_NATIVE=ON (the default here; CMake's default is OFF) compiles for this machine's
# instruction set (-march=native): the binaries may not run on another CPU.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CONCORD_BUILD_DIR:-$root/build}
jobs=${CONCORD_JOBS:-$(nproc)}
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DCONCORD_WERROR="${CONCORD_WERROR:-OFF}" -DCONCORD_SANITIZE="${CONCORD_SANITIZE:-OFF}" \
    -DCONCORD_NATIVE="${CONCORD_NATIVE:-ON}" ${CONCORD_CMAKE_ARGS:-}
else
  cmake -S "$root" -B "$build" -DCONCORD_WERROR="${CONCORD_WERROR:-OFF}" \
    -DCONCORD_SANITIZE="${CONCORD_SANITIZE:-OFF}" -DCONCORD_NATIVE="${CONCORD_NATIVE:-ON}" >/dev/null
fi
targets=()
for target in ${CONCORD_BUILD_TARGETS:-}; do targets+=(--target "$target"); done
cmake --build "$build" -j "$jobs" "${targets[@]}"
