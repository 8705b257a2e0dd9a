#!/usr/bin/env bash
# Integration (docs/faults.md, more than one host): the distributed quadruped trot (realtime
# at common.sh's real-time factor, 6 s) across two network namespaces (tools/two_hosts.sh): the solvers on "host B", the rest on
# "host A". Usage: test_launch_two_hosts.sh direct|1|5 (a veth link, or a relay delaying 1 or 5 ms
# each way). Checks: the solvers ran on host B; the robot never falls; over the direct link it
# walks (exit 0, forward > 1.0 m, no safe stop). With a delay, which of the two defined outcomes
# comes depends on the machine's speed (the round trip plus the solve against the 10 ms control
# period: at 1 ms the ticks took 6.4 ms in one session and 7.9 ms in the next), so either passes:
# it walks, or the coordinator names the cause on HEALTH (late ticks or fallbacks) and comes to
# the safe stop at rest (exit 4). Skipped (exit 77) when not root.
set -uo pipefail
mode=${1:-}
case $mode in
  direct) port=7741 delay=() ;;
  1) port=7742 delay=(--delay 1) ;;
  5) port=7743 delay=(--delay 5) ;;
  *)
    echo "usage: test_launch_two_hosts.sh direct|1|5" >&2
    exit 2
    ;;
esac
test_name=test_launch_two_hosts_$mode
url="udpm://239.255.76.67:$port?ttl=1"
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
require_root "network namespaces"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap kill_run_processes EXIT
timeout --signal=TERM --kill-after=30 240 "$root/tools/two_hosts.sh" --port "$port" "${delay[@]}" \
  --scenario quadruped_trot_distributed --duration 6 "${realtime[@]}" --log-dir "$tmp" \
  >"$tmp/launch.out" 2>&1
rc=$?
sed 's/^/  | /' "$tmp/launch.out"
if ((rc == 70)); then
  fail "the namespaces, links or relay could not be made (see above)"
  finish
fi
check_no_leftovers
run_dir=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d -name '*_quadruped_trot_distributed' | head -n 1)
json=$run_dir/summary.json
if [[ -z $run_dir || ! -s $json ]]; then
  fail "no summary.json in a run directory of $tmp"
  finish
fi
on_b=$(grep -c 'started concord_solver\[.*\]: ip netns exec concord_b_' "$run_dir/launch.log")
check "both solvers started on host B ($on_b)" "n >= 2" -v n="$on_b"
falls=$(json_get "$json" falls)
walked=$(json_get "$json" forward_distance_m)
safe_stop=$(json_get "$json" safe_stop)
late=$(json_get "$json" health_late)
note "$mode: walked $walked m, falls $falls, safe stop $safe_stop, late-tick lines $late, tick time median $(json_get "$json" tick_time_median_s) s, p90 $(json_get "$json" tick_time_p90_s) s, fallbacks $(json_get "$json" admm_fallbacks)"
check "the robot never fell (falls $falls)" "f == 0" -v f="${falls:-1}"
if [[ ${#delay[@]} -gt 0 ]]; then
  forwarded=$(grep -c 'forwarded, 0 send errors' "$tmp/launch.out")
  check "the relay forwarded both ways without a send error ($forwarded directions)" "n == 2" -v n="$forwarded"
fi
fallbacks=$(json_get "$json" admm_fallbacks)
if [[ $mode == direct ]]; then
  check "exit status 0 (got $rc)" "rc == 0" -v rc="$rc"
  check "no safe stop ($safe_stop)" "s == \"false\"" -v s="$safe_stop"
  check "it walked forward more than 1.0 m ($walked m)" "w > 1.0" -v w="${walked:-0}"
elif [[ $safe_stop == true ]]; then
  check "exit status 4, the safe stop (got $rc)" "rc == 4" -v rc="$rc"
  check "its cause was named on HEALTH ($late late-tick lines, $fallbacks fallbacks)" \
    "l + f >= 1" -v l="${late:-0}" -v f="${fallbacks:-0}"
  check "the safe stop ends at rest on its belly (at_rest $(json_get "$json" at_rest))" \
    "a == \"true\"" -v a="$(json_get "$json" at_rest)"
else
  check "without a safe stop: exit 0 (got $rc) and forward more than 1.0 m ($walked m)" \
    "rc == 0 && w > 1.0" -v rc="$rc" -v w="${walked:-0}"
fi
finish
