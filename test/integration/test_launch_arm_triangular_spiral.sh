#!/usr/bin/env bash
# Integration: docs/motions.md's triangular spiral (the paper's Fig. 1, bottom;
# config/motions/arm_triangular_spiral.yaml) once under the distributed controller through
# tools/launch.sh (lockstep, on a private LCM port), for the motion's length: standing, the spiral
# from t_s = 2 s to 14 s; trotting in place from 14 s, the spiral again from 16.5 s to 28.5 s.
# Judged from the log by concord_log_report (report.txt's spiral lines, the end_effector_spiral*
# keys it adds to summary.json), which recomputes each reference from the definition with the
# anchor taken from the logged trunk position at t_s:
# - no fall, two spirals scored over their whole 12 s;
# - the first standing, the second trotting (feet off the floor);
# - world-frame end-effector error: RMS below 5 mm standing and 1 cm trotting, maximum below 2 cm;
# - the controller's own logged references agree with the definition (within 1 um);
# - end_effector_spiral.csv and the 3-D plot end_effector_spiral.png were written.
set -uo pipefail
test_name=test_launch_arm_triangular_spiral
url='udpm://239.255.76.67:7717?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")

launch_lockstep arm_triangular_spiral_distributed 28.6 500
[[ -n $run_dir ]] || { fail "no run directory in $tmp"; finish; }
json=$run_dir/summary.json
[[ -f $json ]] || fail "no summary.json in $run_dir"
grep '^spiral' "$run_dir/report.txt" | sed 's/^/  | /'
check "no fall" "f == 0" -v f="$(json_get "$json" falls)"
check "two spirals scored" "n == 2" -v n="$(json_get "$json" end_effector_spirals)"
for i in 1 2; do
  k=end_effector_spiral${i}
  gait=$(json_get "$json" ${k}_gait)
  rms=$(json_get "$json" ${k}_rms_error_m)
  max=$(json_get "$json" ${k}_max_error_m)
  covered=$(json_get "$json" ${k}_covered_s)
  mismatch=$(json_get "$json" ${k}_reference_mismatch_m)
  expected=$([[ $i == 1 ]] && echo stand || echo trot)
  bound=$([[ $i == 1 ]] && echo 0.005 || echo 0.010)
  note "figure: spiral $i ($gait): RMS $rms m, max $max m over $covered s"
  check "spiral $i: $expected (got $gait)" "g == e" -v g="\"$gait\"" -v e="\"$expected\""
  check "spiral $i: scored over the whole 12 s ($covered s)" "c != \"\" && c >= 11.98" -v c="$covered"
  check "spiral $i: world-frame RMS error $rms m below $bound" "e != \"\" && e != \"null\" && e < b" \
    -v e="$rms" -v b="$bound"
  check "spiral $i: largest error $max m below 0.02" "e != \"\" && e != \"null\" && e < 0.02" -v e="$max"
  check "spiral $i: the logged references are the definition's (within $mismatch m)" \
    "m != \"\" && m != \"null\" && m < 1e-6" -v m="$mismatch"
done
check "spirals pass (summary.json)" "p == 1" -v p="$([[ $(json_get "$json" end_effector_spirals_pass) == true ]] && echo 1 || echo 0)"
rows=$(($(wc -l <"$run_dir/end_effector_spiral.csv" 2>/dev/null || echo 1) - 1))
check "end_effector_spiral.csv has both spirals' states ($rows rows)" "r >= 2 * 1190" -v r="$rows"
png=$run_dir/end_effector_spiral.png
if [[ -s $png && $(head -c 8 "$png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]]; then
  pass "end_effector_spiral.png is a PNG ($(wc -c <"$png") bytes)"
else
  fail "end_effector_spiral.png missing, empty or not a PNG (report.log: $(tail -n 2 "$run_dir/report.log" 2>/dev/null))"
fi
note "figure: tick time median $(json_get "$json" tick_time_median_s) s, p90 $(json_get "$json" tick_time_p90_s) s"
finish
