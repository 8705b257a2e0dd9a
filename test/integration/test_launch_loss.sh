#!/usr/bin/env bash
# Integration (docs/faults.md): the distributed quadruped trot (tools/launch.sh, realtime
# clock at common.sh's real-time factor, 8 s) inside a network namespace that drops PERCENT % of every UDP datagram
# (tools/lossy_netns.sh). Usage: test_launch_loss.sh PERCENT. Checks: the robot never falls; at
# 1 % and 5 % it walks (forward > 1.5 m, no safe stop, exit 0); at 20 % it walks or comes to a safe
# stop at rest on its belly (exit 0 or 4). Prints walking, fallbacks and the dropped counts. Skipped
# (exit 77) when not root; as root, a namespace that cannot be made fails it. The logger sits in the
# namespace too: it loses its share of the messages, and the summary says so in its counts.
set -uo pipefail
percent=${1:-}
case $percent in
  1) port=7731 ;;
  5) port=7732 ;;
  20) port=7733 ;;
  *)
    echo "usage: test_launch_loss.sh 1|5|20" >&2
    exit 2
    ;;
esac
test_name=test_launch_loss_$percent
url="udpm://239.255.76.67:$port?ttl=0"
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
require_root "network namespaces and nftables"

tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap kill_run_processes EXIT
timeout --signal=TERM --kill-after=30 240 "$root/tools/lossy_netns.sh" --loss "$percent" -- \
  "$root/tools/launch.sh" --scenario quadruped_trot_distributed --duration 8 "${realtime[@]}" \
  --lcm-url "$url" --log-dir "$tmp" >"$tmp/launch.out" 2>&1
rc=$?
sed 's/^/  | /' "$tmp/launch.out"
if ((rc == 70)); then
  fail "the lossy namespace could not be made (see above)"
  finish
fi
check_no_leftovers
run_dir=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d -name '*_quadruped_trot_distributed' | head -n 1)
json=$run_dir/summary.json
if [[ -z $run_dir || ! -s $json ]]; then
  fail "no summary.json in a run directory of $tmp"
  finish
fi
falls=$(json_get "$json" falls)
walked=$(json_get "$json" forward_distance_m)
safe_stop=$(json_get "$json" safe_stop)
note "at $percent % loss: walked $walked m, falls $falls, safe stop $safe_stop, fallbacks $(json_get "$json" admm_fallbacks), missing answers $(json_get "$json" admm_missing_answers), coordinator's dropped $(json_get "$json" dropped_messages), ticks commanded $(json_get "$json" commanded_fraction); $(grep -m 1 'UDP datagrams dropped' "$tmp/launch.out" | sed 's/^lossy_netns: //')"
check "the robot never fell (falls $falls)" "f == 0" -v f="${falls:-1}"
if ((percent < 20)); then
  check "exit status 0 (got $rc)" "rc == 0" -v rc="$rc"
  check "no safe stop ($safe_stop)" "s == \"false\"" -v s="$safe_stop"
  check "it walked forward more than 1.5 m ($walked m)" "w > 1.5" -v w="${walked:-0}"
else
  check "exit status 0 or 4, the safe stop (got $rc)" "rc == 0 || rc == 4" -v rc="$rc"
  if [[ $safe_stop == true ]]; then
    check "the safe stop ends at rest on its belly (at_rest $(json_get "$json" at_rest))" \
      "a == \"true\"" -v a="$(json_get "$json" at_rest)"
  else
    check "without a safe stop it walked forward more than 1.0 m ($walked m)" "w > 1.0" -v w="${walked:-0}"
  fi
fi
finish
