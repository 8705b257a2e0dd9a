#!/usr/bin/env bash
# Runs every motion of config/motions/ that has a scenario pair (config/scenarios/<motion>_centralized
# and _distributed) under both controllers, lockstep, sequential dispatch (one solver at a time:
# each solve timed without contention; the motion is the parallel dispatch's to the bit), at full
# length, and writes the table of their figures (falls, command tracking, tick time, ADMM and Ipopt
# iterations, the one-core critical path and its centralized/distributed ratio; docs/motions.md)
# into docs/motions_table.md, each run's tracking plot beside it
# (docs/images/motions/<scenario>.png).
# Each runs for its scenario's `duration` (10 s unless it says), or --duration S for all; --only
# REGEX runs the scenarios it matches and replaces just their rows; --repeats R runs each pair R
# times, alternating which goes first, and gives the median one-core path (the rest is the first
# run's: lockstep runs repeat to the bit). Usage:
# tools/motion_table.sh [--duration S] [--only REGEX] [--repeats R] [--out FILE]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
duration=
only=
repeats=1
out=$root/docs/motions_table.md
while (($# > 0)); do
  case $1 in
    --duration) duration=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --repeats) repeats=$2; shift 2 ;;
    --help|-h) sed -n '2,14p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "motion_table.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
runs=$(mktemp -d "${TMPDIR:-/tmp}/concord_motions.XXXXXX")
url='udpm://239.255.76.67:7719?ttl=0'
rows=()
for motion_file in "$root"/config/motions/*.yaml; do
  motion=$(basename "$motion_file" .yaml)
  for ((rep = 1; rep <= repeats; rep++)); do
    order="centralized distributed"
    ((rep % 2 == 0)) && order="distributed centralized"
    for controller in $order; do
      scenario=${motion}_$controller
      [[ -f $root/config/scenarios/$scenario.yaml ]] || continue
      [[ -z $only || $scenario =~ $only ]] || continue
      echo "motion_table.sh: $scenario${duration:+, $duration s} (run $rep of $repeats)" >&2
      dir=$runs/$scenario.$rep
      mkdir -p "$dir"
      "$root/tools/launch.sh" --scenario "$scenario" ${duration:+--duration "$duration"} --lcm-url "$url" \
        --dispatch sequential --log-dir "$dir" >"$dir.out" 2>&1 ||
        echo "motion_table.sh: $scenario: launch failed" >&2
      json=$(find "$dir" -maxdepth 2 -path "*_$scenario/summary.json" | head -n 1)
      rows+=("$scenario ${json:-none}")
      mkdir -p "$(dirname "$out")/images/motions"
      [[ $rep == 1 && -n $json && -f $(dirname "$json")/tracking.png ]] &&
        cp "$(dirname "$json")/tracking.png" "$(dirname "$out")/images/motions/$scenario.png"
    done
  done
done
CONCORD_TABLE_ONLY=$only python3 - "$out" "$duration" "${rows[@]}" <<'PY'
import json, os, sys
out, duration, rows = sys.argv[1], sys.argv[2], sys.argv[3:]
each = f"{duration} s each" if duration else "each for its scenario's duration"
lines = [f"# Motions: measured ({each}, lockstep; `tools/motion_table.sh`)", "",
         "Tracking: RMS error of the instantaneous heading-frame velocity against the last command,",
         "from 2 s after it to the end (docs/motions.md#pass-conditions; `concord_log_summary`'s tracking line).",
         "The gait switch and the pose are scored per segment instead: docs/motions.md. Fig. 1's",
         "motions by their own conditions (docs/motions.md#pass-conditions; report.txt's spiral and two-foot lines).", "",
         "Times: sequential dispatch (the solvers one after another, so a distributed tick is the sum of",
         "its solvers'). One-core path: per tick, the slowest subsystem's CPU time summed over the ADMM",
         "iterations, plus the coordinator and the messaging (report.txt's `path` line, its median): what",
         "one core per subsystem would give. Ratio: the centralized row's path over the distributed one's.", "",
         "| scenario | wall s | falls | command (fwd, lat m/s; yaw rad/s) | RMS error fwd / lat / yaw | mean fwd / lat / yaw | Fig. 1 conditions | tick median ms | ADMM it/tick | Ipopt it/call | one-core path ms | ratio | plot |",
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]

def fig1(d):
    """The spiral's or the two-foot walk's figures (docs/motions.md#pass-conditions), when the run had one."""
    n = d.get('end_effector_spirals', 0)
    if n:
        parts = [f"spiral {i}: RMS {1e3 * d[f'end_effector_spiral{i}_rms_error_m']:.1f} mm, max "
                 f"{1e3 * d[f'end_effector_spiral{i}_max_error_m']:.1f} mm" for i in range(1, n + 1)]
        return "; ".join(parts) + (": pass" if d.get('end_effector_spirals_pass') else ": miss")
    if 'two_foot_pass' in d:
        steps = "/".join(str(v) for k, v in sorted(d.items()) if k.startswith('two_foot_steps_'))
        fwd = d.get('two_foot_forward_m')
        return (f"two feet {d['two_foot_window_s']:.2f} s, forward {fwd if fwd is None else round(fwd, 3)} m, "
                f"steps {steps}, ends on four feet: {'yes' if d['two_foot_four_feet_at_end'] else 'no'}: "
                + ("pass" if d['two_foot_pass'] else "miss"))
    return ""
def one_core_path(summary):
    """report.txt's `path` median (ms) beside summary.json, or None."""
    try:
        for l in open(os.path.join(os.path.dirname(summary), "report.txt")):
            if l.startswith("path ") and "median " in l:
                return float(l.split("median ")[1].split(" ms")[0])
    except (OSError, ValueError, IndexError):
        pass
    return None

runs = {}  # scenario: its summaries, first run first
for row in rows:
    name, _, path = row.partition(" ")
    runs.setdefault(name, []).append(path)

def median(xs):
    xs = sorted(x for x in xs if x is not None)
    return None if not xs else (xs[len(xs) // 2] if len(xs) % 2 else 0.5 * (xs[len(xs) // 2 - 1] + xs[len(xs) // 2]))

paths = {name: median(one_core_path(p) for p in ps) for name, ps in runs.items()}
for name, ps in runs.items():
    path = ps[0]
    try:
        d = json.load(open(path))
    except Exception:
        lines.append(f"| {name} | | run failed | | | | | | | | | |")
        continue
    cmd = f"{d['command_forward_mps']:.2f}, {d['command_lateral_mps']:.2f}; {d['command_yaw_rate_radps']:.2f}"
    if d.get('tracking_window_s', 0) < 1:  # the last command came within 3 s of the end
        err = mean = "n/a (the last command too close to the end)"
    else:
        err = f"{d['forward_rms_error_mps']:.3f} / {d['lateral_rms_error_mps']:.3f} / {d['yaw_rate_rms_error_radps']:.3f}"
        mean = f"{d.get('tracking_mean_forward_mps', float('nan')):.3f} / {d.get('tracking_mean_lateral_mps', float('nan')):.3f} / {d.get('tracking_mean_yaw_rate_radps', float('nan')):.3f}"
    tick = 1e3 * d.get('tick_time_median_s', float('nan'))
    admm = d.get('admm_iterations_mean', float('nan'))
    plot = f"[tracking](images/motions/{name}.png)"
    secs = f"{d.get('duration_s', float('nan')):.1f}"
    solvers = [s for s in d.get('solvers', '').split(',') if s]
    ipopt = [d[f'ipopt_iterations_mean_{s}'] for s in solvers if f'ipopt_iterations_mean_{s}' in d]
    ipopt = f"{sum(ipopt) / len(ipopt):.2f}" if ipopt else ""
    own = paths.get(name)
    central = paths.get(name.replace("_distributed", "_centralized"))
    ratio = f"{central / own:.2f}x" if name.endswith("_distributed") and own and central else ""
    own = f"{own:.2f}" if own else ""
    lines.append(f"| {name} | {secs} | {d['falls']} | {cmd} | {err} | {mean} | {fig1(d)} | {tick:.2f} | {admm:.2f} | {ipopt} | {own} | {ratio} | {plot} |")
if len(sys.argv) > 3 and os.environ.get("CONCORD_TABLE_ONLY"):  # --only: the other rows as they were
    fresh = {l.split(" | ")[0]: l for l in lines if l.startswith("| ") and not l.startswith("| scenario")}
    old = open(out).read().splitlines()
    lines = [fresh.get(l.split(" | ")[0], l) for l in old]
open(out, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
rm -rf "$runs"
