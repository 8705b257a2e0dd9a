#!/usr/bin/env bash
# Integration: a run's pictures (docs/running.md, "Pictures"). tools/launch.sh --pictures on the
# distributed quadruped, lockstep, 1.5 s, on a private LCM port. Checks: exit 0, no process left;
# launch.log names the pictures; the run directory holds six snapshot PNGs (640 x 480, the default)
# and strip.png (the six side by side, 4 px apart), none blank and the robot in each snapshot
# (check_pictures.py: grey robot pixels in the centre, none in the floor-only bottom corners);
# concord_render names a missing log (exit 1) and refuses a time outside the run (exit 2).
# Skipped (exit 77) when no OpenGL context can be made here (tools/render.sh --check: no display
# and no Xvfb, or GLFW failing).
set -uo pipefail
test_name=test_launch_pictures
url='udpm://239.255.76.67:7751?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
[[ -x $build/tools/concord_render ]] || {
  echo "$test_name: $build/tools/concord_render is missing (build first; needs zlib1g-dev)" >&2
  exit 1
}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap kill_run_processes EXIT
"$root/tools/render.sh" --check --config "$root/config/aliengo.yaml" >"$tmp/check.out" 2>&1
rc=$?
sed 's/^/  | /' "$tmp/check.out"
if ((rc == 3)); then
  echo "$test_name: SKIPPED: no OpenGL context can be made here ($(grep -v '^$' "$tmp/check.out" | tail -n 1))"
  rm -rf -- "$tmp"
  exit 77
fi
check "an OpenGL context for the renderer (tools/render.sh --check, exit $rc)" "rc == 0" -v rc="$rc"

scenario=quadruped_trot_distributed
launch_lockstep "$scenario" 1.5 120 --pictures
if [[ -z $run_dir || ! -s $run_dir/lcm.log ]]; then
  fail "no run directory with an lcm.log in $tmp"
  finish
fi
sed 's/^/  pictures.log | /' "$run_dir/pictures.log" 2>/dev/null
grep -q 'concord_launch: pictures: ' "$run_dir/launch.log" && pass "launch.log names the pictures" ||
  fail "launch.log does not name the pictures"

"$root/test/integration/check_pictures.py" "$run_dir" --count 6 --width 640 --height 480 --gap 4 \
  >"$tmp/pictures.out" 2>&1
rc=$?
sed 's/^/  | /' "$tmp/pictures.out"
check "six snapshots and the strip: size, not blank, the robot in each snapshot (exit $rc)" \
  "rc == 0" -v rc="$rc"

"$build/tools/concord_render" "$tmp/no_such.log" >"$tmp/missing.out" 2>&1
rc=$?
check "a missing log: exit 1 (got $rc), named" "rc == 1 && named" -v rc="$rc" \
  -v named="$(grep -c 'no_such.log: no such log file' "$tmp/missing.out")"
"$build/tools/concord_render" "$run_dir/lcm.log" --times 0.5,99 --no-video >"$tmp/times.out" 2>&1
rc=$?
check "a time outside the run: exit 2 (got $rc), named" "rc == 2 && named" -v rc="$rc" \
  -v named="$(grep -c '99 s is outside' "$tmp/times.out")"
finish
