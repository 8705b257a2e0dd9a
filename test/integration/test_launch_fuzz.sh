#!/usr/bin/env bash
# Integration (docs/faults.md): a hostile bus. The distributed quadruped trot (lockstep, 4 s)
# twice: alone, then with integration_fuzz_publisher sending 500 hostile messages per second on
# every channel it hears (random bytes, truncated, wrong fingerprints, garbled and plain replays,
# NaN/Inf fields and corrupt counts with fresh sequence numbers and the run id heard on the bus,
# valid messages with fresh sequence numbers and another run id). Checks: nothing crashes (exit
# 0), the processes dropped and counted what they got (the simulator's, the coordinator's and each
# solver's counts, and those of another run among them), and the robot walked the same distance
# as without the fuzzing, within 5 % (in lockstep every dropped message leaves the run as it was:
# the same, to the digit, is expected).
set -uo pipefail
test_name=test_launch_fuzz
url='udpm://239.255.76.67:7797?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
fuzzer=$build/test/integration/integration_fuzz_publisher
[[ -x $fuzzer ]] || { echo "$test_name: $fuzzer is missing (build first)" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap 'kill_run_processes; kill $(jobs -p) 2>/dev/null' EXIT
run() { # NAME [fuzz]
  mkdir -p "$tmp/$1"
  "$root/tools/launch.sh" --scenario quadruped_trot_distributed --duration 4 --lcm-url "$url" \
    --log-dir "$tmp/$1" >"$tmp/$1.out" 2>&1 &
  local launch=$! fuzz=
  if [[ ${2:-} == fuzz ]]; then
    "$fuzzer" --lcm-url "$url" --duration 120 --rate 500 --seed "${CONCORD_FAULT_SEED:-7}" \
      >"$tmp/fuzzer.out" 2>&1 &
    fuzz=$!
  fi
  wait "$launch"
  local rc=$?
  [[ -n $fuzz ]] && kill -TERM "$fuzz" 2>/dev/null && wait "$fuzz" 2>/dev/null
  sed "s/^/  $1| /" "$tmp/$1.out"
  return "$rc"
}
run clean
rc_clean=$?
run fuzzed fuzz
rc_fuzzed=$?
check "the clean run: exit 0 (got $rc_clean)" "r == 0" -v r="$rc_clean"
check "the fuzzed run: exit 0, nothing crashed (got $rc_fuzzed)" "r == 0" -v r="$rc_fuzzed"
check_no_leftovers
clean_dir=$(find "$tmp/clean" -mindepth 1 -maxdepth 1 -type d | head -n 1)
fuzzed_dir=$(find "$tmp/fuzzed" -mindepth 1 -maxdepth 1 -type d | head -n 1)
d_clean=$(json_get "$clean_dir/summary.json" forward_distance_m)
d_fuzzed=$(json_get "$fuzzed_dir/summary.json" forward_distance_m)
check "walked the same within 5 %: $d_fuzzed m fuzzed, $d_clean m alone" \
  "c > 0.5 && f >= 0.95 * c && f <= 1.05 * c" -v c="${d_clean:-0}" -v f="${d_fuzzed:-0}"
check "never fell (falls $(json_get "$fuzzed_dir/summary.json" falls))" "f == 0" \
  -v f="$(json_get "$fuzzed_dir/summary.json" falls)"
# Each process counted its drops.
sim_dropped=$(sed -n 's/^summary: .*, dropped \([0-9]*\) .*/\1/p' "$fuzzed_dir/simulator.log")
coord_dropped=$(sed -n 's/.* \([0-9]*\) iterates re-sent, dropped \([0-9]*\) messages.*/\2/p' "$fuzzed_dir/coordinator.log")
check "the simulator dropped and counted joint commands ($sim_dropped)" "n > 0" -v n="${sim_dropped:-0}"
check "the coordinator dropped and counted states and answers ($coord_dropped)" "n > 0" -v n="${coord_dropped:-0}"
sim_foreign=$(sed -n 's/^summary: .*, dropped [0-9]* (.*foreign \([0-9]*\)).*/\1/p' "$fuzzed_dir/simulator.log")
coord_foreign=$(sed -n 's/.* dropped [0-9]* messages (\([0-9]*\) of another run).*/\1/p' "$fuzzed_dir/coordinator.log")
check "the simulator dropped commands of another run as foreign ($sim_foreign)" "n > 0" -v n="${sim_foreign:-0}"
check "the coordinator dropped messages of another run as foreign ($coord_foreign)" "n > 0" -v n="${coord_foreign:-0}"
for s in front hind; do
  n=$(sed -n 's/.*answered [0-9]* iterates, dropped \([0-9]*\) messages.*/\1/p' "$fuzzed_dir/solver_$s.log")
  check "solver $s dropped and counted iterates ($n)" "n > 0" -v n="${n:-0}"
  f=$(sed -n 's/.*answered [0-9]* iterates, dropped [0-9]* messages (\([0-9]*\) of another run).*/\1/p' "$fuzzed_dir/solver_$s.log")
  check "solver $s dropped iterates of another run as foreign ($f)" "n > 0" -v n="${f:-0}"
done
# What the fuzzer sent for the validators carried the run's id: they got to the validator (the
# coordinator tells its first 10 invalid states), not dropped as foreign before it.
nan_states=$(grep -cE 'dropped a robot state: robot_state_t\.[^ ]* is (nan|inf)' "$fuzzed_dir/coordinator.log")
check "NaN/Inf robot states of the run's id reached the coordinator's validator ($nan_states told)" \
  "n > 0" -v n="${nan_states:-0}"
note "$(cat "$tmp/fuzzer.out" 2>/dev/null)"
finish
