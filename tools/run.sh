#!/usr/bin/env bash
# The main-job command of the README: installs what is missing, builds, and runs the default
# scenario through tools/launch.sh (all processes, lcm-logger, summary at the end).
# Usage: tools/run.sh [launch.sh options]   e.g. tools/run.sh --duration 20 --clock realtime
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [[ "${1:-}" == "--help" || "${1:-}" == "-h" ]]; then
  sed -n 2,4p "$0" | sed 's/^# \{0,1\}//'
  echo
  exec "$root/tools/launch.sh" --help
fi
"$root/tools/setup.sh"
"$root/tools/build.sh"
exec "$root/tools/launch.sh" "$@"
