#!/usr/bin/env bash
# Integration: the centralized quadruped scenario through tools/launch.sh, lockstep clock, 6 s
# (stand 1 s, trot 5 s at 0.3 m/s), on a private LCM port into a temporary log directory. Checks what
# a user would: exit 0, walked >= 1 m forward without a fall, every channel logged, robot states and
# commands at the control rate (600 ticks within 2 %), one ADMM_STATUS per tick, no process left.
set -uo pipefail
test_name=test_launch_lockstep
url='udpm://239.255.76.67:7711?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build

duration=6
rate=100
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap kill_run_processes EXIT

launch_lockstep quadruped_trot_centralized "$duration" 240
json=$run_dir/summary.json
if [[ -z $run_dir || ! -s $json ]]; then
  fail "no run directory with a summary.json in $tmp"
  finish
fi
for f in lcm.log summary.txt launch.log lcm-logger.log solver_whole.log coordinator.log simulator.log; do
  [[ -s $run_dir/$f ]] || fail "the run directory has no $f"
done
grep -qx "concord_launch: run directory: $run_dir" "$tmp/launch.out" ||
  fail "launch.sh did not print its run directory"

fwd=$(json_get "$json" forward_distance_m)
check "walked forward at least 1 m (forward $fwd m)" "f >= 1.0" -v f="${fwd:-0}"
falls=$(json_get "$json" falls)
check "never fell (falls $falls, min trunk $(json_get "$json" min_trunk_height_m) m)" "n == 0" -v n="${falls:-1}"

for ch in ROBOT_STATE JOINT_COMMAND ADMM_ITERATE_WHOLE SUBSYSTEM_SOLUTION_WHOLE ADMM_STATUS MPC_TIMING; do
  n=$(json_get "$json" "count_$ch")
  check "channel $ch logged ($n messages)" "n > 0" -v n="${n:-0}"
done
undecodable=$(json_get "$json" undecodable)
check "no undecodable event ($undecodable)" "n == 0" -v n="${undecodable:-1}"

expected=$((duration * rate))
for ch in ROBOT_STATE JOINT_COMMAND; do
  n=$(json_get "$json" "count_$ch")
  check "$ch at the control rate: $n for $expected ticks, within 2 %" \
    "n >= 0.98 * e && n <= 1.02 * e" -v n="${n:-0}" -v e="$expected"
done
ctl=$(json_get "$json" control_rate_hz)
check "robot states $ctl Hz in simulated time (100 Hz within 2 %)" "r >= 98 && r <= 102" -v r="${ctl:-0}"
ticks=$(json_get "$json" ticks)
status=$(json_get "$json" count_ADMM_STATUS)
without=$(json_get "$json" ticks_without_admm_status)
several=$(json_get "$json" ticks_with_several_admm_status)
check "one ADMM_STATUS per tick ($status for $ticks ticks; $without without, $several with several)" \
  "s == t && w == 0 && v == 0" -v s="${status:-0}" -v t="${ticks:--1}" -v w="${without:-1}" -v v="${several:-1}"
missed=$(json_get "$json" ticks_missed)
check "every tick answered by a command (missed $missed)" "m == 0" -v m="${missed:-1}"

finish
