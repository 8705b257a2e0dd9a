#!/usr/bin/env bash
# Integration: the coordinator's sequential dispatch (the benchmark's one-core-per-subsystem mode,
# docs/benchmarks.md). The distributed quadruped through tools/launch.sh --dispatch sequential,
# lockstep clock, 2 s, on a private LCM port. Checks: exit 0, no process left; the coordinator says
# it dispatches sequentially; no solver got its iterate before the other had answered
# (integration_log_probe solver-overlap, from the logged utimes), and report.txt says so; the run's
# answers are those of the parallel ADMM: concord_resolve re-solves the log through the same
# scenario (its in-process ADMM computes the same iterates as the parallel processes) and meets the
# logged torques to 1e-9.
set -uo pipefail
test_name=test_launch_sequential_dispatch
url='udpm://239.255.76.67:7715?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
resolve=$build/tools/concord_resolve
[[ -x $resolve ]] || {
  echo "$test_name: $resolve is missing (build first)" >&2
  exit 1
}

scenario=quadruped_trot_distributed
duration=2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap kill_run_processes EXIT

launch_lockstep "$scenario" "$duration" 240 --dispatch sequential
log=$run_dir/lcm.log
if [[ -z $run_dir || ! -s $log ]]; then
  fail "no run directory with an lcm.log in $tmp"
  finish
fi
grep -q 'sequential dispatch' "$run_dir/coordinator.log" ||
  fail "the coordinator's log does not say 'sequential dispatch'"

read -r overlapping iterations < <("$probe" "$log" solver-overlap)
check "one solver at a time: $overlapping of $iterations iterations with a solver's iterate sent before another's answer" \
  "o + 0 == o && i + 0 == i && i >= 190 && o == 0" -v o="${overlapping:-x}" -v i="${iterations:-x}"

grep -q '^dispatch     sequential' "$run_dir/report.txt" ||
  fail "report.txt does not report the sequential dispatch"

note "concord_resolve LOG --scenario $scenario --tolerance 1e-9"
"$resolve" "$log" --scenario "$scenario" --tolerance 1e-9 --quiet >"$tmp/resolve.out" 2>&1
rc=$?
sed 's/^/  | /' "$tmp/resolve.out"
check "the same torques as the parallel ADMM re-solved from the log, to 1e-9 N m (exit $rc)" "rc == 0" -v rc="$rc"
finish
