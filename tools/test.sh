#!/usr/bin/env bash
# The test command of the README: installs what is missing, builds, runs the whole ctest suite.
# Usage: tools/test.sh [ctest arguments...]   e.g. tools/test.sh -L unit
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/tools/setup.sh"
"$root/tools/build.sh"
cd "${CONCORD_BUILD_DIR:-$root/build}"
ctest --output-on-failure -j "${CONCORD_JOBS:-$(nproc)}" "$@"
