#!/usr/bin/env bash
# The controller's margin: a set of motions run (lockstep, launched) under plants unlike the
# controller's model, made on the simulator's side only (concord_simulator's mismatch options,
# through tools/launch.sh --plant), each judged by its pass condition (docs/motions.md); writes the
# pass/fail table into docs/margin_table.md (or --out FILE). Not part of ctest: it takes about
# 25 minutes per build and controller on the 2-core machine. Run it once per build to compare
# builds, e.g. CONCORD_BUILD_DIR=build-portable (configured with -DCONCORD_NATIVE=OFF); the table
# names the build it ran. Usage:
# tools/margin_table.sh [--controller distributed|centralized] [--only REGEX] [--out FILE]
#   --only REGEX  only the mismatches whose name matches (nominal, mass-5%, ...); their columns
#                 replace those of an existing --out table, the others are kept
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
controller=distributed
only=
out=$root/docs/margin_table.md
while (($# > 0)); do
  case $1 in
    --controller) controller=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --help|-h) sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "margin_table.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ $controller == distributed || $controller == centralized ]] ||
  { echo "margin_table.sh: --controller $controller: distributed or centralized" >&2; exit 2; }
build=${CONCORD_BUILD_DIR:-$root/build}
native=$(sed -n 's/^CONCORD_NATIVE:BOOL=//p' "$build/CMakeCache.txt" 2>/dev/null || echo "?")
build_name=${build#"$root"/}  # relative to the repository when inside it

# The motions: scenario (without the controller), duration (empty: the scenario's), condition.
motions=(
  "quadruped_trot|10|trot"
  "quadruped_turn_in_place|10|turn"
  "quadruped_push|7|push"
  "quadruped_two_foot_walk||two_foot"
  "arm_triangular_spiral||spiral"
)
# The mismatches: name and concord_simulator's options.
mismatches=(
  "nominal|"
  "mass-5%|--trunk-mass-scale 0.95"
  "mass+5%|--trunk-mass-scale 1.05"
  "payload 1 kg|--payload 1,0.15,0.05,0.05"
  "friction 0.6|--friction 0.6"
  "latency 1 tick|--latency-ticks 1"
  "start seed 1|--perturb-seed 1"
  "start seed 2|--perturb-seed 2"
  "start seed 3|--perturb-seed 3"
)
runs=$(mktemp -d "${TMPDIR:-/tmp}/concord_margin.XXXXXX")
rows=()
start=$(date +%s)
index=0
for m in "${mismatches[@]}"; do
  index=$((index + 1))
  name=${m%%|*}
  options=${m#*|}
  [[ -z $only || $name =~ $only ]] || continue
  for motion in "${motions[@]}"; do
    IFS='|' read -r base duration condition <<<"$motion"
    scenario=${base}_$controller
    dir=$runs/${index}_$scenario
    mkdir -p "$dir"
    echo "margin_table.sh: $scenario, $name ($(( $(date +%s) - start )) s so far)" >&2
    "$root/tools/launch.sh" --scenario "$scenario" ${duration:+--duration "$duration"} \
      --log-dir "$dir" ${options:+--plant "$options"} >"$dir.out" 2>&1 ||
      echo "margin_table.sh: $scenario ($name): launch exited non-zero (a fall ends a run so; see $dir.out)" >&2
    json=$(find "$dir" -maxdepth 2 -name summary.json | head -n 1)
    rows+=("$name|$scenario|$condition|${json:-none}")
  done
done
elapsed=$(( $(date +%s) - start ))
CONCORD_MARGIN_ONLY=$only python3 - "$out" "$controller" "$build_name" "$native" "$elapsed" "${rows[@]}" <<'PY'
import json, os, sys
out, controller, build, native, elapsed, rows = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5], sys.argv[6:]

def judge(condition, d):
    """pass / miss / fall with the figure that decides (docs/motions.md#pass-conditions)."""
    if d.get('falls', 0) > 0:
        return f"fall ({d['falls']})"
    if condition == "trot":  # the main job: forward RMS error below 0.05 m/s
        e = d.get('forward_rms_error_mps')
        return f"{'pass' if e is not None and e < 0.05 else 'miss'} ({e:.3f} m/s)" if e is not None else "no figure"
    if condition == "turn":  # yaw-rate RMS error below 0.1 rad/s
        e = d.get('yaw_rate_rms_error_radps')
        return f"{'pass' if e < 0.1 else 'miss'} ({e:.3f} rad/s)" if e is not None else "no figure"
    if condition == "push":  # the 50 N push at 4 s: no fall
        return f"pass (drift {d.get('push_max_lateral_drift_m', float('nan')):.2f} m)"
    if condition == "two_foot":
        ok = d.get('two_foot_pass')
        return ("pass" if ok else "miss") + f" (window {d.get('two_foot_window_s', float('nan')):.2f} s)"
    if condition == "spiral":
        n = d.get('end_effector_spirals', 0)
        rms = "/".join(f"{1e3 * d.get(f'end_effector_spiral{i}_rms_error_m', float('nan')):.1f}" for i in range(1, n + 1))
        return ("pass" if d.get('end_effector_spirals_pass') else "miss") + f" (RMS {rms} mm)"
    return "?"

names, scenarios, cells = [], [], {}
for row in rows:
    name, scenario, condition, path = row.split("|")
    if name not in names: names.append(name)
    if scenario not in scenarios: scenarios.append(scenario)
    try:
        cells[(scenario, name)] = judge(condition, json.load(open(path)))
    except Exception:
        cells[(scenario, name)] = "run failed"
note = f"the sweep took {int(elapsed) // 60} min {int(elapsed) % 60} s"
if os.environ.get("CONCORD_MARGIN_ONLY") and os.path.exists(out):  # keep the other columns
    table = [l for l in open(out).read().splitlines() if l.startswith("| ")]
    head = [c.strip() for c in table[0].strip("|").split("|")][1:]
    for l in table[1:]:
        parts = [c.strip() for c in l.strip("|").split("|")]
        if parts[0] not in scenarios: scenarios.append(parts[0])
        for n, c in zip(head, parts[1:]):
            if (parts[0], n) not in cells: cells[(parts[0], n)] = c
    names = [n for n in head if n] + [n for n in names if n not in head]
    note = f"the columns matching '{os.environ['CONCORD_MARGIN_ONLY']}' were rerun alone ({note})"
passed = sum(c.startswith("pass") for c in cells.values())
lines = [f"# Margin: motions under plants unlike the controller's model (`tools/margin_table.sh`)", "",
         f"Controller: {controller}. Build: {build} (CONCORD_NATIVE {native}). Lockstep, launched; the",
         "plant's mismatch is concord_simulator's (`--trunk-mass-scale`, `--payload KG,X,Y,Z` in the",
         "trunk frame, `--friction`, `--latency-ticks`, `--perturb-seed`), the controller keeps its model.",
         "Conditions (docs/motions.md#pass-conditions): no fall, and the trot's forward RMS error below",
         "0.05 m/s, the turn's yaw-rate RMS error below 0.1 rad/s, the push scenario's first (50 N) push",
         "survived (7 s), the two-foot walk's and the spiral's own conditions.",
         f"{passed} of {len(cells)} pass; {note}.", "",
         "| motion | " + " | ".join(names) + " |",
         "|---|" + "---|" * len(names)]
for s in scenarios:
    lines.append(f"| {s} | " + " | ".join(cells.get((s, n), "") for n in names) + " |")
open(out, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
rm -rf "$runs"
