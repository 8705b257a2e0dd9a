#!/usr/bin/env bash
# Integration (docs/faults.md): two launches on one machine at once, both with default options
# (no --lcm-url, no LCM_DEFAULT_URL), never hear each other: each takes a port of its own, prints
# it and writes it to its run directory's lcm_url; each draws a run id of its own (run_id, printed);
# each log holds its own run only (one robot state per tick but the re-published ones, as many
# ticks as its duration gives); and a third launch given the URL of a live one is refused (exit 2)
# before it starts anything.
set -uo pipefail
test_name=test_launch_isolation
url='udpm://239.255.76.67:7799?ttl=0' # common.sh wants one; the launches pick their own
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
unset LCM_DEFAULT_URL

tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap 'kill $(jobs -p) 2>/dev/null' EXIT
for k in 1 2; do
  mkdir -p "$tmp/$k"
  timeout --signal=TERM --kill-after=30 240 "$root/tools/launch.sh" --scenario quadruped_trot_centralized \
    --duration 3 --log-dir "$tmp/$k" >"$tmp/launch$k.out" 2>&1 &
  pids[k]=$!
done
# While both run: a third launch on the first one's URL is refused.
first_url=
for _ in $(seq 300); do
  first_url=$(cat "$tmp"/1/*/lcm_url 2>/dev/null | head -n 1)
  [[ -n $first_url ]] && break
  sleep 0.1
done
if [[ -z $first_url ]]; then
  fail "the first launch wrote no lcm_url"
else
  sleep 1
  "$root/tools/launch.sh" --scenario quadruped_trot_centralized --duration 1 --lcm-url "$first_url" \
    --log-dir "$tmp/3" >"$tmp/launch3.out" 2>&1
  rc3=$?
  sed 's/^/  3| /' "$tmp/launch3.out"
  check "a launch on a live run's URL ($first_url) is refused with exit 2 (got $rc3)" "r == 2" -v r="$rc3"
  [[ -z $(ls -A "$tmp/3" 2>/dev/null) ]] && pass "it made no run directory" || fail "it made a run directory"
fi
for k in 1 2; do
  wait "${pids[k]}"
  rcs[k]=$?
  sed "s/^/  $k| /" "$tmp/launch$k.out"
done
declare -A port=() run_ids=()
for k in 1 2; do
  check "launch $k exit status 0 (got ${rcs[k]})" "r == 0" -v r="${rcs[k]}"
  run_dir=$(find "$tmp/$k" -mindepth 1 -maxdepth 1 -type d | head -n 1)
  u=$(cat "$run_dir/lcm_url" 2>/dev/null)
  port[$k]=$u
  grep -qF "LCM $u" "$tmp/launch$k.out" && pass "launch $k printed its URL $u" || fail "launch $k did not print its URL ($u)"
  id=$(cat "$run_dir/run_id" 2>/dev/null)
  run_ids[$k]=$id
  check "launch $k wrote a positive run id to run_id ($id)" "i > 0" -v i="${id:-0}"
  grep -qF "run id $id" "$tmp/launch$k.out" && pass "launch $k printed its run id" || fail "launch $k did not print its run id ($id)"
  check "launch $k's summary is of its run id ($(json_get "$run_dir/summary.json" run_id))" "s == i" \
    -v s="$(json_get "$run_dir/summary.json" run_id)" -v i="${id:-0}"
  json=$run_dir/summary.json
  states=$(json_get "$json" robot_states)
  ticks=$(json_get "$json" ticks)
  # The other run's states would double the count (the same ticks); re-published states while
  # the first tick is solved add a few.
  check "launch $k's log holds its own run only: $states robot states for $ticks ticks (3 s at 100 Hz: 301)" \
    "s < 1.2 * t && t >= 295 && t <= 310" -v s="${states:-0}" -v t="${ticks:-0}"
done
check "the two launches took different URLs (${port[1]}, ${port[2]})" "a != b" -v a="${port[1]}" -v b="${port[2]}"
check "and different run ids (${run_ids[1]}, ${run_ids[2]})" "a != b" -v a="${run_ids[1]}" -v b="${run_ids[2]}"
finish
