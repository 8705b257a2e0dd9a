#!/usr/bin/env bash
# The consensus and end-effector figures of concord_log_report and concord_log_summary against
# closed-form values, on a synthetic log of a made-up three-solver run of the arm robot
# (report_synthetic_log.cpp explains it: the answers to the last ADMM iteration count, tick 0 and a
# re-answer do not, an unusable answer drops out, the stand phase is left out of the end-effector
# figures). Checks: the summary's (text and JSON) and report.txt's disagreement median and p90; the
# ticks.csv columns horizon_disagreement and ee_error tick by tick; report.txt's end-effector median
# and p90 and its window (after the stand phase); the "n/a" of a robot config without an end
# effector and of no --config; a bad --config fails with exit 1.
#
#   test_log_report_figures.sh [BUILD_DIR]   (default: $CONCORD_BUILD_DIR, else <repo>/build)
set -uo pipefail
test_name=test_log_report_figures
url='none://' # no processes; common.sh wants a URL
[[ $# -ge 1 ]] && export CONCORD_BUILD_DIR=$1
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../integration/common.sh"
gen=$build/test/report/report_synthetic_log
report_exe=$build/tools/concord_log_report
summary_exe=$build/tools/concord_log_summary
for exe in "$gen" "$report_exe" "$summary_exe"; do
  [[ -x $exe ]] || {
    echo "$test_name: $exe is missing (build first)" >&2
    exit 1
  }
done
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")

if ! "$gen" "$tmp/lcm.log" "$tmp/expected.csv" >"$tmp/expected.txt" 2>"$tmp/gen.err"; then
  fail "report_synthetic_log failed: $(cat "$tmp/gen.err")"
  finish
fi
expect() { sed -n "s/^$1 //p" "$tmp/expected.txt"; }
h_med=$(expect horizon_median) h_p90=$(expect horizon_p90) h_n=$(expect horizon_count)
e_med=$(expect ee_median) e_p90=$(expect ee_p90) e_n=$(expect ee_count) e_from=$(expect ee_from)
note "expected: disagreement median $h_med m, p90 $h_p90 m ($h_n ticks); ee error median $e_med m, p90 $e_p90 m ($e_n states from $e_from s)"
# close A B TOL: |A - B| <= TOL
close() { echo "a != \"\" && (a - b) <= t && (b - a) <= t"; }

# ---- the summary ---------------------------------------------------------------------------------
"$summary_exe" "$tmp/lcm.log" --json >"$tmp/summary.json" 2>&1 || fail "concord_log_summary --json failed"
"$summary_exe" "$tmp/lcm.log" >"$tmp/summary.txt" 2>&1 || fail "concord_log_summary failed"
sed 's/^/  | /' "$tmp/summary.txt" | grep horizon
m=$(json_get "$tmp/summary.json" horizon_disagreement_median_m)
p=$(json_get "$tmp/summary.json" horizon_disagreement_p90_m)
n=$(json_get "$tmp/summary.json" horizon_disagreement_count)
s=$(json_get "$tmp/summary.json" subsystems)
check "summary.json: disagreement median $m m is $h_med" "$(close)" -v a="$m" -v b="$h_med" -v t=1e-11
check "summary.json: disagreement p90 $p m is $h_p90" "$(close)" -v a="$p" -v b="$h_p90" -v t=1e-11
check "summary.json: over $n ticks ($h_n expected), $s subsystems" "n == e && s == 3" -v n="${n:-0}" -v e="$h_n" -v s="${s:-0}"
line=$(grep '^horizon' "$tmp/summary.txt")
tm=$(sed -n 's/.*median \([0-9.]*\) mm.*/\1/p' <<<"$line")
tp=$(sed -n 's/.*p90 \([0-9.]*\) mm.*/\1/p' <<<"$line")
check "summary.txt: disagreement median $tm mm, p90 $tp mm (2 decimals)" \
  "(a - 1e3 * b) <= 0.0051 && (1e3 * b - a) <= 0.0051 && (c - 1e3 * d) <= 0.0051 && (1e3 * d - c) <= 0.0051" \
  -v a="${tm:-1e9}" -v b="$h_med" -v c="${tp:-1e9}" -v d="$h_p90"

# ---- the report, with the arm's config -----------------------------------------------------------
if ! "$report_exe" "$tmp/lcm.log" --out "$tmp/arm" --config "$root/config/aliengo_z1.yaml" >"$tmp/arm.out" 2>&1; then
  fail "concord_log_report --config config/aliengo_z1.yaml failed: $(cat "$tmp/arm.out")"
  finish
fi
sed 's/^/  | /' "$tmp/arm/report.txt"
text=$(tr '\n' ' ' <"$tmp/arm/report.txt" | tr -s ' ')
rm_=$(sed -n 's/.*first tick left out): median \([0-9.]*\) mm.*/\1/p' <<<"$text")
rp=$(sed -n 's/.*first tick left out): median [0-9.]* mm, p90 \([0-9.]*\) mm.*/\1/p' <<<"$text")
check "report.txt: disagreement median $rm_ mm is $h_med m (3 decimals)" \
  "(a - 1e3 * b) <= 0.00051 && (1e3 * b - a) <= 0.00051" -v a="${rm_:-1e9}" -v b="$h_med"
check "report.txt: disagreement p90 $rp mm is $h_p90 m (3 decimals)" \
  "(a - 1e3 * b) <= 0.00051 && (1e3 * b - a) <= 0.00051" -v a="${rp:-1e9}" -v b="$h_p90"
line=$(grep '^end effector' "$tmp/arm/report.txt")
em=$(sed -n 's/.*: median \([0-9.]*\) m, RMS.*/\1/p' <<<"$line")
ep=$(sed -n 's/.*, p90 \([0-9.]*\) m, max.*/\1/p' <<<"$line")
en=$(sed -n 's/.* m (\([0-9]*\) robot states from sim time \([0-9.]*\) s, after the stand phase.*/\1 \2/p' <<<"$line")
check "report.txt: ee error median $em m is $e_med (4 decimals)" "$(close)" -v a="$em" -v b="$e_med" -v t=0.000051
check "report.txt: ee error p90 $ep m is $e_p90 (4 decimals)" "$(close)" -v a="$ep" -v b="$e_p90" -v t=0.000051
check "report.txt: ee error over ${en% *} states from ${en#* } s ($e_n from $e_from s expected)" \
  "n == e && (f - g) <= 1e-9 && (g - f) <= 1e-9" -v n="${en% *}" -v e="$e_n" -v f="${en#* }" -v g="$e_from"

# ticks.csv against the expected values, tick by tick.
bad=$(awk -F, 'NR == FNR { if (FNR > 1) { h[$1] = $2; e[$1] = $3 } next }
  FNR == 1 { for (i = 1; i <= NF; ++i) { if ($i == "horizon_disagreement") ch = i; if ($i == "ee_error") ce = i } next }
  { n++; if (!ch || !ce || !($1 in h)) { bad++; next }
    dh = $ch - h[$1]; de = $ce - e[$1]
    if (dh > 1e-9 || -dh > 1e-9 || de > 1e-6 || -de > 1e-6) { bad++; if (bad < 4) print "tick " $1 ": " $ch " " $ce " against " h[$1] " " e[$1] > "/dev/stderr" } }
  END { print (n == 200 ? bad + 0 : "rows " n) }' "$tmp/expected.csv" "$tmp/arm/ticks.csv")
check "ticks.csv: horizon_disagreement and ee_error of all 200 ticks as expected (mismatches: $bad)" "b == \"0\"" -v b="$bad"

# ---- without an end effector, without --config, with a bad config --------------------------------
"$report_exe" "$tmp/lcm.log" --out "$tmp/quad" --config "$root/config/aliengo.yaml" >"$tmp/quad.out" 2>&1
rc=$?
check "concord_log_report --config config/aliengo.yaml exits 0 (got $rc)" "rc == 0" -v rc="$rc"
n=$(grep -c '^end effector error to its target: n/a (.*has no end effector)' "$tmp/quad/report.txt" 2>/dev/null)
check "report.txt says n/a for a robot without an end effector" "n == 1" -v n="${n:-0}"
"$report_exe" "$tmp/lcm.log" --out "$tmp/plain" >"$tmp/plain.out" 2>&1
n=$(grep -c '^end effector error to its target: n/a (no --config)' "$tmp/plain/report.txt" 2>/dev/null)
check "report.txt says n/a without --config" "n == 1" -v n="${n:-0}"
n=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "ee_error") c = i; next } c && $c != "nan" { k++ } END { print k + 0 }' "$tmp/plain/ticks.csv")
check "ticks.csv's ee_error is nan without --config ($n finite)" "n == 0" -v n="$n"
"$report_exe" "$tmp/lcm.log" --out "$tmp/bad" --config "$tmp/no_such.yaml" >"$tmp/bad.out" 2>&1
rc=$?
check "concord_log_report --config with a missing file exits 1 (got $rc)" "rc == 1" -v rc="$rc"

finish
