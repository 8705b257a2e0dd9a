#!/usr/bin/env bash
# Component test of the run report (issue 6): a short real run, quadruped_trot_centralized in
# lockstep for 2 s, through tools/launch.sh on a private LCM port into a temporary log directory.
# The launch script's end-of-run step runs concord_log_report and tools/plot_run.py into the run
# directory. Checks: report.txt, the CSV files and every PNG exist and are not empty (the PNGs are
# PNG files); report.txt's tick count equals the number of MPC_TIMING messages in the log
# (concord_log_summary --json), and so do the rows of ticks.csv; solves.csv has a row per
# SUBSYSTEM_SOLUTION_WHOLE message; the tick-time median and max and the falls of report.txt match
# the summary's; the end-of-horizon disagreement is n/a (one subsystem) and the end-effector error
# n/a (no end effector in config/aliengo.yaml, which launch.sh passes with --config), with nan
# columns in ticks.csv; the comparison mode of plot_run.py writes its histogram; the CLI's usage
# errors; no process of the run is left.
#
#   test_log_report.sh [BUILD_DIR]   (default: $CONCORD_BUILD_DIR, else <repo>/build)
set -uo pipefail
test_name=test_log_report
url='udpm://239.255.76.67:7721?ttl=0'
duration=2
scenario=quadruped_trot_centralized

[[ $# -ge 1 ]] && export CONCORD_BUILD_DIR=$1
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../integration/common.sh"
build=$(cd "$build" 2>/dev/null && pwd) || {
  echo "$test_name: no build directory $CONCORD_BUILD_DIR" >&2
  exit 1
}
summary_exe=$build/tools/concord_log_summary
report_exe=$build/tools/concord_log_report
plot=$root/tools/plot_run.py
pngs=(solve_time_hist residual_vs_iteration residual_over_time tracking compute_per_process)

for exe in simulator/concord_simulator solver/concord_solver coordinator/concord_coordinator \
  tools/concord_log_summary tools/concord_log_report; do
  if [[ ! -x $build/$exe ]]; then
    echo "$test_name: $build/$exe is missing (build first)" >&2
    exit 1
  fi
done
if [[ -n $(run_processes) ]]; then
  echo "$test_name: processes already use $url (another run of this test?)" >&2
  exit 1
fi
if ! /usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null; then
  echo "$test_name: /usr/bin/python3 lacks matplotlib or numpy (apt-get install python3-matplotlib python3-numpy)" >&2
  exit 1
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap kill_run_processes EXIT

# ---- the CLI's usage -----------------------------------------------------------------------------
"$report_exe" --help >"$tmp/help.out" 2>&1
rc=$?
check "concord_log_report --help exits 0 (got $rc) and prints its usage" "rc == 0 && u > 0" \
  -v rc="$rc" -v u="$(grep -c '^usage: concord_log_report' "$tmp/help.out")"
"$report_exe" "$tmp/none.log" >/dev/null 2>&1
rc=$?
check "concord_log_report without --out exits 2 (got $rc)" "rc == 2" -v rc="$rc"
"$report_exe" "$tmp/none.log" --out "$tmp/none" >/dev/null 2>&1
rc=$?
check "concord_log_report on a missing log exits 1 (got $rc)" "rc == 1" -v rc="$rc"

# ---- the run -------------------------------------------------------------------------------------
launch_lockstep "$scenario" "$duration" 300

if [[ -z $run_dir || ! -s $run_dir/lcm.log ]]; then
  fail "no run directory with an lcm.log in $tmp"
  echo "$test_name: the run is kept in $tmp" >&2
  exit 1
fi
grep -q '^concord_launch: report: ' "$tmp/launch.out" || fail "launch.sh did not announce the report"
grep -q '^concord_launch: plots: ' "$tmp/launch.out" || fail "launch.sh did not announce the plots"
if grep -q 'warning: .*\(concord_log_report\|plot_run.py\)' "$tmp/launch.out"; then
  fail "launch.sh warned about the report or the plots (report.log follows)"
  sed 's/^/  | /' "$run_dir/report.log" 2>/dev/null
fi

# ---- the files -----------------------------------------------------------------------------------
for f in report.txt ticks.csv residuals.csv solves.csv; do
  if [[ -s $run_dir/$f ]]; then pass "$f written ($(wc -c <"$run_dir/$f") bytes)"; else fail "no $f in the run directory"; fi
done
for p in "${pngs[@]}"; do
  f=$run_dir/$p.png
  if [[ -s $f && $(head -c 8 "$f" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]]; then
    pass "$p.png is a PNG ($(wc -c <"$f") bytes)"
  else
    fail "$p.png missing, empty or not a PNG"
  fi
done
[[ -s $run_dir/report.txt ]] && sed 's/^/  | /' "$run_dir/report.txt"

# ---- the numbers against the log -----------------------------------------------------------------
if ! "$summary_exe" "$run_dir/lcm.log" --json >"$tmp/summary.json" 2>"$tmp/summary.err"; then
  fail "concord_log_summary --json failed: $(cat "$tmp/summary.err")"
fi
timing=$(json_get "$tmp/summary.json" count_MPC_TIMING)
solutions=$(json_get "$tmp/summary.json" count_SUBSYSTEM_SOLUTION_WHOLE)
undecodable=$(json_get "$tmp/summary.json" undecodable)
report_ticks=$(sed -n 's/^ticks  *\([0-9][0-9]*\) (MPC_TIMING messages).*/\1/p' "$run_dir/report.txt")
check "report.txt's tick count ($report_ticks) equals the MPC_TIMING messages of the log ($timing)" \
  "t > 0 && r == t" -v r="${report_ticks:--1}" -v t="${timing:-0}"
check "no undecodable event in the log ($undecodable)" "n == 0" -v n="${undecodable:-1}"
rows=$(($(wc -l <"$run_dir/ticks.csv") - 1))
check "ticks.csv: one row per MPC_TIMING message ($rows rows, $timing messages)" "r == t" \
  -v r="$rows" -v t="${timing:-0}"
rows=$(($(wc -l <"$run_dir/solves.csv") - 1))
check "solves.csv: one row per SUBSYSTEM_SOLUTION_WHOLE message ($rows rows, $solutions messages)" \
  "s > 0 && r == s" -v r="$rows" -v s="${solutions:-0}"
# The message latencies of every answer: from the iterate's publication to the solver, and from the
# answer's publication to the logger; both from the log's own time stamps, finite and >= 0 (to the
# microsecond of LCM's utime).
bad=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  { a = $col["to_solver"]; b = $col["to_logger"];
    if (a == "nan" || b == "nan" || a + 0 < -2e-6 || b + 0 < -2e-6 || a + 0 > 1 || b + 0 > 1) ++n }
  END { print n + 0 }' "$run_dir/solves.csv")
check "solves.csv: every answer has its latencies to the solver and back ($bad rows without)" \
  "b == 0" -v b="$bad"
rows=$(($(wc -l <"$run_dir/residuals.csv") - 1))
check "residuals.csv has a row per ADMM iteration ($rows rows)" "r > 0" -v r="$rows"

# Tick time: report.txt prints ms to 2 decimals, the summary s.
line=$(grep '^tick time' "$run_dir/report.txt")
median_ms=$(sed -n 's/.*median \([0-9.]*\) ms.*/\1/p' <<<"$line")
max_ms=$(sed -n 's/.*, max \([0-9.]*\) ms.*/\1/p' <<<"$line")
median_s=$(json_get "$tmp/summary.json" tick_time_median_s)
max_s=$(json_get "$tmp/summary.json" tick_time_max_s)
check "tick time median of report.txt ($median_ms ms) is the summary's ($median_s s)" \
  "m != \"\" && (m - 1e3 * s) < 0.006 && (1e3 * s - m) < 0.006" -v m="${median_ms:-}" -v s="${median_s:-0}"
check "tick time max of report.txt ($max_ms ms) is the summary's ($max_s s)" \
  "m != \"\" && (m - 1e3 * s) < 0.006 && (1e3 * s - m) < 0.006" -v m="${max_ms:-}" -v s="${max_s:-0}"
report_falls=$(sed -n 's/^falls  *\([0-9][0-9]*\).*/\1/p' "$run_dir/report.txt")
falls=$(json_get "$tmp/summary.json" falls)
check "falls of report.txt ($report_falls) are the summary's ($falls)" "r != \"\" && r == f" \
  -v r="${report_falls:-}" -v f="${falls:--1}"
over=$(sed -n 's/^over budget  *\([0-9][0-9]*\) of \([0-9][0-9]*\) ticks.*/\1 \2/p' "$run_dir/report.txt")
check "report.txt counts ticks over budget out of every tick ($over)" "o != \"\" && t == n" \
  -v o="${over%% *}" -v t="${over##* }" -v n="${timing:-0}"
tracking=$(grep -c '^tracking     forward velocity RMS error [0-9.]* m/s over [1-9]' "$run_dir/report.txt")
check "report.txt has a forward velocity tracking RMS" "n == 1" -v n="$tracking"

# The consensus and end-effector figures of a centralized run (test_log_report_figures.sh checks
# their values): one subsystem, and launch.sh's --config names a robot without an end effector.
n=$(grep -c 'first tick left out): n/a (one subsystem)$' "$run_dir/report.txt")
check "report.txt: end-of-horizon disagreement n/a (one subsystem)" "n == 1" -v n="$n"
h=$(json_get "$tmp/summary.json" horizon_disagreement)
check "summary.json: horizon_disagreement \"$h\"" "h == \"n/a (one subsystem)\"" -v h="$h"
n=$(grep -c '^end effector error to its target: n/a (.*/config/aliengo.yaml has no end effector)$' "$run_dir/report.txt")
check "report.txt: end-effector error n/a (launch.sh passed the robot config without an end effector)" \
  "n == 1" -v n="$n"
n=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) { if ($i == "horizon_disagreement") h = i; if ($i == "ee_error") e = i }; next }
  h && e && $h == "nan" && $e == "nan" { k++ } END { print (h && e) ? k + 0 : -1 }' "$run_dir/ticks.csv")
check "ticks.csv: horizon_disagreement and ee_error columns, nan on every row ($n rows)" \
  "n == t" -v n="$n" -v t="${timing:-0}"

# ---- the comparison mode -------------------------------------------------------------------------
if "$plot" --compare "$run_dir" "$run_dir" --labels centralized same --out "$tmp/compare" \
  >"$tmp/compare.out" 2>&1 && [[ -s $tmp/compare/solve_time_compare.png ]]; then
  pass "plot_run.py --compare wrote solve_time_compare.png"
else
  fail "plot_run.py --compare: $(cat "$tmp/compare.out")"
fi
"$plot" --compare "$run_dir" >/dev/null 2>&1
rc=$?
check "plot_run.py --compare with one directory exits 2 (got $rc)" "rc == 2" -v rc="$rc"

finish
