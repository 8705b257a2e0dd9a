#!/usr/bin/env bash
# Integration (docs/faults.md): a replayed log on a live bus. The distributed
# quadruped trot (lockstep, 3 s) twice on one URL: first alone (its log is the recording), then
# again while tools/replay.sh --force plays the first run's log, over and over, onto the second
# run's URL (its RUN_DIR/lcm_url) from before its first state to its end. Every launch draws its
# own run id, so every receiver drops the replay as foreign. Checks: the second run walks as the
# first did, within 5 % (lockstep: every dropped message leaves the run as it was, the same to the
# digit is expected), no fall, exit 0; the simulator, the coordinator and each solver counted
# foreign messages; the second run's summary keeps its own run (its run id, one robot state per
# tick) and leaves the replay out (log_foreign); and replay.sh refuses, even with --force, to play
# a run's own log onto that live run.
set -uo pipefail
test_name=test_launch_replay
url='udpm://239.255.76.67:7796?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
command -v lcm-logplayer >/dev/null || {
  echo "$test_name: lcm-logplayer is missing (Debian package liblcm-bin)" >&2
  exit 1
}

duration=3
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
mkdir -p "$tmp/alone" "$tmp/replayed"
replay_pid=
# shellcheck disable=SC2317 # called by the EXIT trap
cleanup() {
  if [[ -d $tmp ]]; then # (finish removes it after a pass)
    touch "$tmp/stop_replay"
    [[ -s $tmp/replay.pid ]] && kill -TERM "$(cat "$tmp/replay.pid")" 2>/dev/null
  fi
  [[ -n $replay_pid ]] && kill -TERM "$replay_pid" 2>/dev/null
  kill_run_processes
}
trap cleanup EXIT

# ---- 1. the run alone: the baseline and the recording -------------------------------------------
note "run 1 (alone): tools/launch.sh --scenario quadruped_trot_distributed --duration $duration"
timeout --signal=TERM --kill-after=30 300 "$root/tools/launch.sh" --scenario quadruped_trot_distributed \
  --duration "$duration" --clock lockstep --lcm-url "$url" --log-dir "$tmp/alone" >"$tmp/alone.out" 2>&1
rc_alone=$?
sed 's/^/  alone| /' "$tmp/alone.out"
check "run 1 (alone): exit 0 (got $rc_alone)" "r == 0" -v r="$rc_alone"
check_no_leftovers
alone_dir=$(find "$tmp/alone" -mindepth 1 -maxdepth 1 -type d | head -n 1)
log=$alone_dir/lcm.log
if [[ -z $alone_dir || ! -s $log || ! -s $alone_dir/run_id ]]; then
  fail "run 1 left no run directory with lcm.log and run_id in $tmp/alone"
  finish
fi
id_alone=$(cat "$alone_dir/run_id")
grep -qF "run id $id_alone" "$tmp/alone.out" && pass "launch.sh printed its run id $id_alone" ||
  fail "launch.sh did not print its run id ($id_alone)"

# ---- 2. the same scenario again, with the recording played onto its URL --------------------------
# Plays the log again and again (each pass restarts its streams at seq 0) until stop_replay exists.
replay_loop() {
  local passes=0
  while [[ ! -e $tmp/stop_replay ]]; do
    "$root/tools/replay.sh" "$log" --lcm-url "$1" --force >>"$tmp/replay.out" 2>&1 &
    echo $! >"$tmp/replay.pid"
    wait $!
    passes=$((passes + 1))
  done
  echo "$passes" >"$tmp/replay.passes"
}
note "run 2: the same, while tools/replay.sh --force plays run 1's log onto its URL"
timeout --signal=TERM --kill-after=30 300 "$root/tools/launch.sh" --scenario quadruped_trot_distributed \
  --duration "$duration" --clock lockstep --lcm-url "$url" --log-dir "$tmp/replayed" >"$tmp/replayed.out" 2>&1 &
launch=$!
run_url=
for _ in $(seq 300); do # the run directory is made before the first process starts
  run_url=$(cat "$tmp"/replayed/*/lcm_url 2>/dev/null | head -n 1)
  [[ -n $run_url ]] && break
  sleep 0.1
done
replayed_dir=$(find "$tmp/replayed" -mindepth 1 -maxdepth 1 -type d | head -n 1)
if [[ -z $run_url ]]; then
  fail "run 2 wrote no lcm_url"
else
  check "run 2's lcm_url is the URL it was given ($run_url)" "u == 1" -v u="$([[ $run_url == "$url" ]] && echo 1)"
  replay_loop "$run_url" &
  replay_pid=$!
  # Its own log onto it: refused even with --force (the run would take it for its own). Once the
  # simulator runs, so that every process is there and the log is not empty.
  for _ in $(seq 300); do
    [[ -s $replayed_dir/lcm.log ]] && grep -q 'started concord_simulator' "$replayed_dir/launch.log" 2>/dev/null && break
    sleep 0.1
  done
  timeout 20 "$root/tools/replay.sh" "$replayed_dir/lcm.log" --lcm-url "$run_url" --force >"$tmp/own.out" 2>&1
  rc_own=$?
  sed 's/^/  own| /' "$tmp/own.out"
  check "replay.sh refuses a live run's own log even with --force (exit $rc_own)" "r == 2" -v r="$rc_own"
  grep -q "of the log's own run" "$tmp/own.out" && pass "and says why" || fail "replay.sh did not say why"
fi
wait "$launch"
rc_replayed=$?
touch "$tmp/stop_replay"
[[ -s $tmp/replay.pid ]] && kill -TERM "$(cat "$tmp/replay.pid")" 2>/dev/null
[[ -n $replay_pid ]] && wait "$replay_pid" 2>/dev/null
replay_pid=
sed 's/^/  replayed| /' "$tmp/replayed.out"
# replay.sh's lines, each once with its count (every pass says the same; not the process lists)
grep -v '^    ' "$tmp/replay.out" 2>/dev/null | sort | uniq -c |
  sed 's/^/  replay| /'
check "run 2 (replay on its bus): exit 0 (got $rc_replayed)" "r == 0" -v r="$rc_replayed"
check_no_leftovers
passes=$(cat "$tmp/replay.passes" 2>/dev/null)
check "the log was replayed onto run 2 ($passes pass(es))" "p >= 1" -v p="${passes:-0}"
grep -qF "run id $id_alone" "$tmp/replay.out" && pass "replay.sh named the log's run id" ||
  fail "replay.sh did not name the log's run id $id_alone"
if [[ -z $replayed_dir || ! -s $replayed_dir/summary.json ]]; then
  fail "run 2 left no summary.json"
  finish
fi
id_replayed=$(cat "$replayed_dir/run_id" 2>/dev/null)
check "the runs have run ids of their own ($id_alone, $id_replayed)" "a > 0 && b > 0 && a != b" \
  -v a="${id_alone:-0}" -v b="${id_replayed:-0}"

# ---- 3. what happened to the replay --------------------------------------------------------------
json_alone=$alone_dir/summary.json
json=$replayed_dir/summary.json
d_alone=$(json_get "$json_alone" forward_distance_m)
d_replayed=$(json_get "$json" forward_distance_m)
check "walked the same within 5 %: $d_replayed m with the replay, $d_alone m alone" \
  "a > 0.2 && r >= 0.95 * a && r <= 1.05 * a" -v a="${d_alone:-0}" -v r="${d_replayed:-0}"
check "never fell (falls $(json_get "$json" falls))" "f == 0" -v f="$(json_get "$json" falls)"
sim_foreign=$(sed -n 's/^summary: .*, dropped [0-9]* (.*foreign \([0-9]*\)).*/\1/p' "$replayed_dir/simulator.log")
check "the simulator dropped the replayed joint commands as foreign ($sim_foreign)" "n > 0" -v n="${sim_foreign:-0}"
coord_foreign=$(sed -n 's/.* iterates re-sent, dropped [0-9]* messages (\([0-9]*\) of another run).*/\1/p' "$replayed_dir/coordinator.log")
check "the coordinator dropped the replayed states and answers as foreign ($coord_foreign)" "n > 0" -v n="${coord_foreign:-0}"
for s in front hind; do
  n=$(sed -n 's/.*answered [0-9]* iterates, dropped [0-9]* messages (\([0-9]*\) of another run).*/\1/p' "$replayed_dir/solver_$s.log")
  check "solver $s dropped the replayed iterates as foreign ($n)" "n > 0" -v n="${n:-0}"
done
# The log holds both runs; its summary is run 2's.
check "run 2's summary is of its run id ($(json_get "$json" run_id))" "s == r" \
  -v s="$(json_get "$json" run_id)" -v r="${id_replayed:-0}"
foreign=$(json_get "$json" log_foreign)
check "its log's replayed messages are left out as foreign ($foreign)" "n > 0" -v n="${foreign:-0}"
states=$(json_get "$json" robot_states)
ticks=$(json_get "$json" ticks)
check "its robot states are its own: $states for $ticks ticks" "s < 1.2 * t && t >= 295 && t <= 310" \
  -v s="${states:-0}" -v t="${ticks:-0}"
check "run 1's log has nothing foreign ($(json_get "$json_alone" log_foreign))" "n == 0" \
  -v n="$(json_get "$json_alone" log_foreign)"
finish
