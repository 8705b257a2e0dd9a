#!/usr/bin/env bash
# Replay of a recorded run (docs/replay.md), end to end. Usage: test_replay.sh BUILD_DIR
#  1. tools/launch.sh makes a short lockstep log (quadruped_trot_centralized, 2 s) on a private LCM
#     port into a temporary directory.
#  2. concord_resolve re-solves its robot states with the same scenario: the first-stage torques
#     equal the logged JOINT_COMMAND tau_ff to 1e-9 (lockstep, no time budget: deterministic).
#  3. concord_resolve with the distributed scenario runs to the end and prints its figures.
#  4. tools/replay.sh plays the log onto another private port while lcm-logger records it: the
#     recording has as many ROBOT_STATE messages as the log; replay.sh refuses a URL that concord
#     processes use, and checks its options.
set -uo pipefail
test_name=test_replay
url='udpm://239.255.76.67:7741?ttl=0'     # the run
url_play='udpm://239.255.76.67:7742?ttl=0' # the replay
url_busy='udpm://239.255.76.67:7743?ttl=0' # a URL a (fake) concord process uses
[[ $# -ge 1 ]] && export CONCORD_BUILD_DIR=$1
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../integration/common.sh"
require_build
resolve=$build/tools/concord_resolve
summary=$build/tools/concord_log_summary
[[ -x $resolve ]] || {
  echo "$test_name: $resolve is missing (build first)" >&2
  exit 1
}

duration=2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
logger_pid=
busy_pid=
# shellcheck disable=SC2317 # called by the EXIT trap
cleanup() {
  [[ -n $logger_pid ]] && kill -KILL "$logger_pid" 2>/dev/null
  [[ -n $busy_pid ]] && kill -KILL "$busy_pid" 2>/dev/null
  kill_run_processes
}
trap cleanup EXIT

# ---- 1. the log ---------------------------------------------------------------------------------
note "tools/launch.sh --scenario quadruped_trot_centralized --duration $duration (lockstep) --lcm-url $url"
timeout --signal=TERM --kill-after=30 240 "$root/tools/launch.sh" --scenario quadruped_trot_centralized \
  --duration "$duration" --clock lockstep --lcm-url "$url" --log-dir "$tmp" >"$tmp/launch.out" 2>&1
rc=$?
sed 's/^/  | /' "$tmp/launch.out"
check "launch.sh exit status 0 (got $rc)" "rc == 0" -v rc="$rc"
check_no_leftovers
run_dir=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d -name '*_quadruped_trot_centralized' | head -n 1)
log=$run_dir/lcm.log
json=$run_dir/summary.json
if [[ -z $run_dir || ! -s $log || ! -s $json ]]; then
  fail "no run directory with lcm.log and summary.json in $tmp"
  finish
fi
ticks=$(json_get "$json" ticks)
states=$(json_get "$json" count_ROBOT_STATE)
check "the log holds the run's ticks ($ticks ticks, $states robot states)" "t >= 190 && s >= t" \
  -v t="${ticks:-0}" -v s="${states:-0}"

# Lines of a CSV without its header.
csv_rows() { if [[ -s $1 ]]; then echo $(($(wc -l <"$1") - 1)); else echo 0; fi; }
# Column NAME of a CSV, one value a line.
csv_column() {
  awk -F, -v name="$2" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == name) c = i; next }
    c { print $c }' "$1"
}

# ---- 2. the same scenario: the same torques -----------------------------------------------------
note "concord_resolve LOG --scenario quadruped_trot_centralized --tolerance 1e-9"
"$resolve" "$log" --scenario quadruped_trot_centralized --out "$tmp/same.csv" --tolerance 1e-9 \
  >"$tmp/same.out" 2>"$tmp/same.err"
rc=$?
sed 's/^/  | /' "$tmp/same.out"
sed 's/^/  | /' "$tmp/same.err"
check "concord_resolve with the log's scenario: torques within 1e-9 N m (exit $rc)" "rc == 0" -v rc="$rc"
grep -q '^tolerance   met' "$tmp/same.out" || fail "no 'tolerance met' line"
n=$(csv_rows "$tmp/same.csv")
check "one CSV line per tick ($n for $ticks)" "n == t" -v n="$n" -v t="${ticks:--1}"
worst=$(csv_column "$tmp/same.csv" tau_max_abs_diff_Nm | sort -g | tail -n 1)
check "per tick max |tau - tau_ff| at most 1e-9 N m (worst $worst)" "w <= 1e-9" -v w="${worst:-1}"
commanded=$(csv_column "$tmp/same.csv" has_command | grep -c '^1$')
check "every tick compared with a logged command ($commanded of $n)" "c == n && n > 0" \
  -v c="$commanded" -v n="$n"
grep '^messages' "$tmp/same.out" | sed "s/^/$test_name: info: /"

# ---- 3. the other configuration runs to the end -------------------------------------------------
note "concord_resolve LOG --scenario quadruped_trot_distributed"
"$resolve" "$log" --scenario quadruped_trot_distributed --out "$tmp/distributed.csv" \
  >"$tmp/distributed.out" 2>"$tmp/distributed.err"
rc=$?
sed 's/^/  | /' "$tmp/distributed.out"
sed 's/^/  | /' "$tmp/distributed.err"
check "concord_resolve with quadruped_trot_distributed exits 0 (got $rc)" "rc == 0" -v rc="$rc"
n=$(csv_rows "$tmp/distributed.csv")
check "it re-solved every tick ($n for $ticks)" "n == t" -v n="$n" -v t="${ticks:--1}"
row=$(grep -E '^  quadruped_trot_distributed \[front,hind\] ' "$tmp/distributed.out")
read -r median p90 <<<"$(awk '{ print $3, $4 }' <<<"$row")"
check "it prints its solve time per tick (median $median ms, p90 $p90 ms)" "m > 0 && p >= m" \
  -v m="${median:-0}" -v p="${p90:-0}"
grep -q '^torques .*max |diff| [0-9.e+-]* N m.*RMS [0-9.e+-]* N m' "$tmp/distributed.out" ||
  fail "no torque comparison line"
bad=$(csv_column "$tmp/distributed.csv" admm_iterations | awk '$1 < 1' | wc -l)
check "every tick ran ADMM ($bad without an iteration)" "b == 0" -v b="$bad"

# ---- 4. tools/replay.sh -------------------------------------------------------------------------
replay=$root/tools/replay.sh
"$replay" --help >"$tmp/help.out" 2>&1
rc=$?
check "replay.sh --help exits 0 (got $rc)" "rc == 0" -v rc="$rc"
grep -q -- '--speed' "$tmp/help.out" || fail "replay.sh --help does not mention --speed"
"$replay" "$log" --speed 0 >/dev/null 2>&1
rc=$?
check "replay.sh --speed 0 is bad usage (exit $rc)" "rc == 2" -v rc="$rc"
"$replay" "$tmp/no_such.log" >/dev/null 2>&1
rc=$?
check "replay.sh on a missing log is bad usage (exit $rc)" "rc == 2" -v rc="$rc"

# A process whose command line names a URL, as concord's do: replay.sh must not play there.
(exec -a "concord_simulator --lcm-url $url_busy" sleep 60) &
busy_pid=$!
sleep 0.2
timeout 20 "$replay" "$log" --lcm-url "$url_busy" >"$tmp/busy.out" 2>&1
rc=$?
check "replay.sh refuses a URL concord processes use (exit $rc)" "rc == 2" -v rc="$rc"
kill -KILL "$busy_pid" 2>/dev/null
wait "$busy_pid" 2>/dev/null
busy_pid=

# UDP: a receiver that falls behind loses datagrams (a loaded machine, a fast replay): the logger
# gets a 4 MB socket buffer (LCM's recv_buf_size, capped by net.core.rmem_max) and the replay runs
# at twice the recorded speed only.
note "lcm-logger on $url_play records tools/replay.sh $log --lcm-url $url_play --speed 2"
lcm-logger --lcm-url="$url_play&recv_buf_size=4194304" -f "$tmp/replayed.log" >"$tmp/logger.out" 2>&1 &
logger_pid=$!
sleep 1 # the logger subscribes
start=$SECONDS
timeout --signal=TERM 120 "$replay" "$log" --lcm-url "$url_play" --speed 2 >"$tmp/replay.out" 2>&1
rc=$?
sed 's/^/  | /' "$tmp/replay.out"
check "replay.sh played the log to its end (exit $rc after $((SECONDS - start)) s)" "rc == 0" -v rc="$rc"
sleep 1 # the last datagrams reach the logger
kill -TERM "$logger_pid" 2>/dev/null
wait "$logger_pid" 2>/dev/null
logger_pid=
"$summary" "$tmp/replayed.log" --json >"$tmp/replayed.json" 2>"$tmp/replayed.err"
replayed=$(json_get "$tmp/replayed.json" count_ROBOT_STATE)
check "the recorded replay has the log's ROBOT_STATE messages ($replayed of $states)" "r == s" \
  -v r="${replayed:-0}" -v s="${states:--1}"
cmds=$(json_get "$json" count_JOINT_COMMAND)
replayed_cmds=$(json_get "$tmp/replayed.json" count_JOINT_COMMAND)
check "and its JOINT_COMMAND messages ($replayed_cmds of $cmds)" "r == s" \
  -v r="${replayed_cmds:-0}" -v s="${cmds:--1}"

finish
