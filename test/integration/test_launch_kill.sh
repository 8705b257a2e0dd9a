#!/usr/bin/env bash
# Integration (docs/faults.md): one process of the distributed quadruped trot (tools/launch.sh,
# realtime clock at common.sh's real-time factor, 8 s) killed with SIGKILL at a seeded random time
# 2-4 simulated seconds after the simulator started (the seed is printed; CONCORD_FAULT_SEED sets it). Usage: test_launch_kill.sh
# solver|coordinator|simulator|logger. Every branch: launch.sh finishes on its own and names the
# dead process, the log is readable, no process is left. Then, per process:
#   solver       restarted by launch.sh and rejoins (the gap in its answers shorter than plan_hold),
#                the fault seen in the next tick (the first status with a missing answer one control
#                period after its last answer), or, when the new process answered (nearly) in time,
#                the fallback or its cold start named on HEALTH; the robot never falls, exit 0;
#   coordinator  the simulator's safe stop within its deadline (0.1 s) and two control periods of the
#                last command, in simulated time; the robot ends at rest on its belly, never falls;
#   simulator    launch.sh stops the rest (exit 1);
#   logger       launch.sh stops the rest, simulator first (exit 1); the robot never falls.
set -uo pipefail
process=${1:-}
case $process in
  solver) port=7721 ;;
  coordinator) port=7722 ;;
  simulator) port=7723 ;;
  logger) port=7724 ;;
  *)
    echo "usage: test_launch_kill.sh solver|coordinator|simulator|logger" >&2
    exit 2
    ;;
esac
test_name=test_launch_kill_$process
url="udpm://239.255.76.67:$port?ttl=0"
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build

seed=${CONCORD_FAULT_SEED:-$(date +%s%N)}
# Simulated seconds after the start, slept as wall-clock seconds at the real-time factor.
kill_after=$(awk -v s="$seed" 'BEGIN { srand(s % 2147483647); printf "%.2f", 2 + 2 * rand() }')
kill_sleep=$(awk -v t="$kill_after" -v f="$real_time_factor" 'BEGIN { printf "%.2f", t / f }')
note "seed $seed: killing the $process about ${kill_after} s of simulated time (${kill_sleep} s) after the simulator started"
duration=8
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap kill_run_processes EXIT

timeout --signal=TERM --kill-after=30 150 "$root/tools/launch.sh" --scenario quadruped_trot_distributed \
  --duration "$duration" "${realtime[@]}" --lcm-url "$url" --log-dir "$tmp" >"$tmp/launch.out" 2>&1 &
launch=$!
regex=$(url_regex)
simulator=
for _ in $(seq 600); do # up to 60 s for the processes to start
  simulator=$(pgrep -f -- "concord_simulator.*$regex" | head -n 1)
  [[ -n $simulator ]] && break
  kill -0 "$launch" 2>/dev/null || break
  sleep 0.1
done
[[ -n $simulator ]] || fail "the simulator never started"
sleep "$kill_sleep"
case $process in
  solver) pattern="concord_solver.*--subsystem hind.*$regex" name='concord_solver\[hind\]' ;;
  coordinator) pattern="concord_coordinator.*$regex" name=concord_coordinator ;;
  simulator) pattern="concord_simulator.*$regex" name=concord_simulator ;;
  logger) pattern="lcm-logger.*$regex" name=lcm-logger ;;
esac
mapfile -t victim < <(pgrep -f -- "$pattern")
if ((${#victim[@]} != 1)); then
  fail "expected one $process process to kill, found ${#victim[@]}"
else
  note "killing $name (pid ${victim[0]}) with SIGKILL"
  kill -KILL "${victim[0]}"
fi
wait "$launch"
rc=$?
sed 's/^/  | /' "$tmp/launch.out"
check "launch.sh finished on its own (exit $rc)" "rc != 124 && rc != 137" -v rc="$rc"
if grep -qE "$name \(pid [0-9]+\) died" "$tmp/launch.out"; then
  pass "launch.sh names the dead process: $(grep -m 1 -E "$name \(pid [0-9]+\) died" "$tmp/launch.out")"
else
  fail "launch.sh does not name the dead $name"
fi
check_no_leftovers

run_dir=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d -name '*_quadruped_trot_distributed' | head -n 1)
json=$run_dir/summary.json
if [[ -z $run_dir || ! -s $json ]]; then
  fail "no readable log: no summary.json in a run directory of $tmp"
  finish
fi
pass "the log is readable: $(json_get "$json" events) events, $(json_get "$json" robot_states) robot states"
falls=$(json_get "$json" falls)

case $process in
  solver)
    check "exit status 0: the run completed (got $rc)" "rc == 0" -v rc="$rc"
    grep -q 'restarted concord_solver\[hind\]' "$tmp/launch.out" && pass "launch.sh restarted the solver" ||
      fail "launch.sh did not restart the solver"
    check "the robot never fell (falls $falls)" "f == 0" -v f="${falls:-1}"
    if read -r t_last t_seen gap < <("$probe" "$run_dir/lcm.log" answer-gap HIND); then
      check "the fault seen in the next tick: last answer at t = $t_last s, first status missing it at t = $t_seen s" \
        "s - l <= 0.0101" -v s="$t_seen" -v l="$t_last"
      check "the restarted solver rejoined within plan_hold (0.3 s): $gap ticks without its answers" \
        "g < 30" -v g="$gap"
    elif line=$(grep -m 1 -E 'hind: (a cold start, on probation|no answer)' "$run_dir/summary.txt"); then
      # At the slowed clock a restart can be quick enough that the new process answers the next
      # tick's iterate (cold) within the deadline, or its late answer is logged just before the
      # tick's status: no tick of the log lacks the answer, and the coordinator's HEALTH line (the
      # fresh start, or the one tick's fallback) is the detection.
      pass "no tick of the log lacks the hind solver's answer; the coordinator named the fault:$line"
    else
      fail "no gap in the hind solver's answers, and no fallback or cold start of it named on HEALTH"
    fi
    ;;
  coordinator)
    check "exit status 1: the coordinator died (got $rc)" "rc == 1" -v rc="$rc"
    if read -r t_command t_stop < <("$probe" "$run_dir/lcm.log" safe-stop); then
      check "the simulator's safe stop at t = $t_stop s, within its deadline (0.1 s from the last command's arrival, in the period after its tick) and a period of the last command's tick (t = $t_command s)" \
        "s - c <= 0.1 + 0.0201 && s > c" -v s="$t_stop" -v c="$t_command"
    else
      fail "the simulator never started its safe stop"
    fi
    check "the robot never fell (falls $falls)" "f == 0" -v f="${falls:-1}"
    at_rest=$(json_get "$json" at_rest)
    check "it ends at rest on its belly (at_rest $at_rest; trunk $(json_get "$json" final_trunk_height_m) m, roll $(json_get "$json" final_roll_deg), pitch $(json_get "$json" final_pitch_deg) deg, on the floor: $(json_get "$json" final_floor_contacts))" \
      "a == \"true\"" -v a="$at_rest"
    ;;
  simulator)
    check "exit status 1 (got $rc)" "rc == 1" -v rc="$rc"
    ;;
  logger)
    check "exit status 1 (got $rc)" "rc == 1" -v rc="$rc"
    check "the robot never fell, as far as the log goes (falls $falls)" "f == 0" -v f="${falls:-1}"
    ;;
esac
finish
