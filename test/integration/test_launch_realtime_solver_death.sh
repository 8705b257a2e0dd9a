#!/usr/bin/env bash
# Integration: the centralized quadruped scenario through tools/launch.sh with the realtime clock
# for 8 s; the solver is killed (SIGKILL) 3 s after the simulator started. Checks: the simulator
# reports its damping mode, the joint velocities decay afterwards (mean |v_joint| over the last
# 0.5 s below half of that over the 0.5 s right after the damping line), launch.sh names the dead
# concord_solver and exits non-zero, it finishes in bounded time, and no process is left.
set -uo pipefail
test_name=test_launch_realtime_solver_death
url='udpm://239.255.76.67:7712?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build

duration=8
kill_after=3 # s after the simulator started
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap kill_run_processes EXIT

note "tools/launch.sh --scenario quadruped_trot_centralized --clock realtime --duration $duration --lcm-url $url"
start=$SECONDS
timeout --signal=TERM --kill-after=30 120 "$root/tools/launch.sh" --scenario quadruped_trot_centralized \
  --duration "$duration" --clock realtime --lcm-url "$url" --log-dir "$tmp" >"$tmp/launch.out" 2>&1 &
launch=$!

regex=$(url_regex)
simulator=
for _ in $(seq 600); do # up to 60 s for the build's processes to start
  simulator=$(pgrep -f -- "concord_simulator.*$regex" | head -n 1)
  [[ -n $simulator ]] && break
  kill -0 "$launch" 2>/dev/null || break
  sleep 0.1
done
if [[ -z $simulator ]]; then
  fail "the simulator never started"
else
  sleep "$kill_after"
  mapfile -t solver < <(pgrep -f -- "concord_solver.*$regex")
  if ((${#solver[@]} != 1)); then
    fail "expected one solver process to kill, found ${#solver[@]}"
  else
    note "killing concord_solver (pid ${solver[0]}) with SIGKILL"
    kill -KILL "${solver[0]}"
  fi
fi
wait "$launch"
rc=$?
sed 's/^/  | /' "$tmp/launch.out"
elapsed=$((SECONDS - start))
note "launch.sh exited with $rc after $elapsed s"
check "launch.sh finished on its own (not by the test's timeout: $rc)" "rc != 124 && rc != 137" -v rc="$rc"
check "launch.sh exit status non-zero (got $rc)" "rc != 0" -v rc="$rc"
if grep -q 'concord_solver.*died' "$tmp/launch.out"; then
  pass "launch.sh names the dead concord_solver: $(grep -m 1 'concord_solver.*died' "$tmp/launch.out")"
else
  fail "launch.sh does not say that concord_solver died"
fi
check_no_leftovers

run_dir=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d -name '*_quadruped_trot_centralized' | head -n 1)
if [[ -z $run_dir || ! -s $run_dir/lcm.log || ! -f $run_dir/simulator.log ]]; then
  fail "no run directory with lcm.log and simulator.log in $tmp"
  finish
fi
line=$(grep -m 1 'damping mode' "$run_dir/simulator.log")
if [[ -z $line ]]; then
  fail "the simulator's output does not report damping mode"
  finish
fi
pass "the simulator reports: $line"
t_damp=$(sed -n 's/.* at t = \([0-9.]*\) s.*/\1/p' <<<"$line")
if [[ -z $t_damp ]]; then
  fail "no 'at t = ... s' in the damping line"
  finish
fi
read -r _ t_end < <("$probe" "$run_dir/lcm.log" sim-time)
read -r v_after n_after < <("$probe" "$run_dir/lcm.log" joint-speed "$t_damp" "$(awk -v t="$t_damp" 'BEGIN { print t + 0.5 }')")
read -r v_end n_end < <("$probe" "$run_dir/lcm.log" joint-speed "$(awk -v t="${t_end:-0}" 'BEGIN { print t - 0.5 }')" "${t_end:-0}")
check "the log goes on after the damping line (t = $t_damp s, last state t = $t_end s)" \
  "e >= d + 1.0" -v e="${t_end:-0}" -v d="$t_damp"
check "joint velocities decay in damping mode: mean |v| $v_after rad/s ($n_after states) after t = $t_damp s, $v_end rad/s ($n_end states) at the end" \
  "a > 0 && e < 0.5 * a" -v a="${v_after:-0}" -v e="${v_end:-1e9}"

finish
