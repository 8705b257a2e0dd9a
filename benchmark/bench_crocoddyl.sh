#!/usr/bin/env bash
# concord's distributed quadruped against Crocoddyl, in the same hour (docs/benchmarks.md; issue
# 17's target: concord's one-core-per-subsystem critical path at most 0.6 x Crocoddyl's
# one-iteration trot tick with 2 threads, and stated against 1 thread). Optional and never part of
# the tests: it installs Crocoddyl and Pinocchio from PyPI (docs/benchmarks.md's pins) into a
# virtual environment of its own, $CONCORD_CROCODDYL_VENV (default
# ~/.cache/concord/crocoddyl-venv, about 1 GB; nothing else uses it). Then, interleaved: Crocoddyl's
# tick (benchmark/crocoddyl_tick.py), concord's (benchmark/bench_distributed.sh --dispatch
# sequential --repeat 1), Crocoddyl's again; prints both and their ratios.
# Usage: benchmark/bench_crocoddyl.sh [--ticks N] [--out DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ticks=200
out=$root/runs/bench_crocoddyl_$(date +%Y%m%d-%H%M%S)
while [[ $# -gt 0 ]]; do
  case $1 in
    --ticks | --out) [[ $# -ge 2 ]] || { echo "bench_crocoddyl: $1 needs a value" >&2; exit 2; } ;;
  esac
  case $1 in
    --ticks) ticks=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --help | -h) sed -n 2,10p "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "bench_crocoddyl: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ $ticks =~ ^[1-9][0-9]*$ ]] || { echo "bench_crocoddyl: --ticks $ticks: must be a count >= 1" >&2; exit 2; }

venv=${CONCORD_CROCODDYL_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/concord/crocoddyl-venv}
# docs/benchmarks.md: a set that installs and runs together with Python 3.11 (pin 4.1.0 breaks
# crocoddyl 3.2.1's ShootingProblem).
pins=(pin==4.0.0 libpinocchio==4.0.0 crocoddyl==3.2.1 libcrocoddyl==3.2.1 eigenpy==3.13.0
  coal==3.0.3 libcoal==3.0.3 cmeel-boost==1.90.0)
if ! "$venv/bin/python" -c 'import crocoddyl, pinocchio' 2>/dev/null; then
  echo "bench_crocoddyl: installing ${pins[*]} into $venv"
  /usr/bin/python3 -m venv "$venv" || {
    echo "bench_crocoddyl: cannot make a virtual environment: apt-get install python3-venv" >&2
    exit 1
  }
  "$venv/bin/pip" install -q "${pins[@]}"
fi
mkdir -p "$out"
croc() { "$venv/bin/python" "$root/benchmark/crocoddyl_tick.py" --ticks "$ticks" | tee -a "$out/crocoddyl.txt"; }
croc
"$root/benchmark/bench_distributed.sh" --dispatch sequential --repeat 1 --out "$out/concord" >"$out/concord.txt" 2>&1 ||
  { echo "bench_crocoddyl: bench_distributed.sh failed (see $out/concord.txt)" >&2; exit 1; }
croc
path=$(sed -n 's/^quadruped centralized\/distributed, one core per subsystem (sequential dispatch): critical path \([0-9.]*\) against \([0-9.]*\) ms.*/\2/p' "$out/concord.txt")
central=$(sed -n 's/^quadruped centralized\/distributed, one core per subsystem (sequential dispatch): critical path \([0-9.]*\) against.*/\1/p' "$out/concord.txt")
[[ -n $path ]] || { echo "bench_crocoddyl: no critical path in $out/concord.txt" >&2; exit 1; }
echo "concord quadruped: centralized tick's critical path $central ms, distributed one core per subsystem $path ms"
for n in 2 1; do
  med=$(sed -n "s/^crocoddyl tick, $n thread(s): median \([0-9.]*\) ms.*/\1/p" "$out/crocoddyl.txt" | sort -n |
    awk '{ v[NR] = $1 } END { if (NR) print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }')
  awk -v p="$path" -v c="$central" -v m="$med" -v n="$n" 'BEGIN {
    printf "against crocoddyl with %d thread(s) (median of its runs %.3f ms): distributed %.2f x, centralized %.2f x%s\n",
      n, m, p / m, c / m, (n == 2 ? " (target: distributed at most 0.6 x)" : "") }'
done
echo "bench_crocoddyl: outputs in $out"
