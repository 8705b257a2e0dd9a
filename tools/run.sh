#!/usr/bin/env bash
# The main-job command of the README: installs what is missing, builds, runs the default scenario.
# The controller does not walk the robot yet (issues 3-5); until then the main job is the model
# check: both robot models read through the controller's dynamics library, tree, sizes and masses.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
if [[ "${1:-}" == "--help" || "${1:-}" == "-h" ]]; then
  sed -n 2,4p "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
"$root/tools/setup.sh"
"$root/tools/build.sh"
build=${CONCORD_BUILD_DIR:-$root/build}
echo
echo "== concord main job: model check (the distributed MPC that walks the robot comes later) =="
for urdf in aliengo.urdf aliengo_z1.urdf; do
  echo
  "$build/tools/concord_model_info" "$root/models/$urdf"
done
