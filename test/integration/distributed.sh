# shellcheck shell=bash
# shellcheck disable=SC2154 # test_name, url, scenario, root, probe: set by the caller and common.sh
# Shared by test_launch_distributed.sh and test_launch_arm_distributed.sh (sourced after common.sh,
# not run): one distributed scenario through tools/launch.sh, lockstep clock, 6 s (stand 1 s, trot
# 5 s at 0.3 m/s), on the caller's private LCM port into a temporary log directory, and the checks
# both make. The caller sets scenario (and, for a robot with an arm, ee_limit in m) and calls
# run_distributed, then finish.
#
# Checks: exit 0; no process left; never fell; the mean forward speed between sim time 2 and 6 s
# (integration_log_probe forward-speed: base displacement along the heading over the sim time)
# within 0.1 m/s of 0.3; the end-of-horizon base position disagreement (summary.json, over the
# ticks after the first) has a median below 5 mm, and equals the one integration_log_probe computes
# from the raw solver answers, as does the ticks.csv column; the solvers' calls overlap in time
# (the coordinator's parallel dispatch) in at least 90 % of the iterations; with ee_limit, report.txt's
# end-effector error median (after the stand phase) below ee_limit and ticks.csv has its column.
# The figures are printed as "figure: ..." lines.

duration=6
speed=0.3
speed_tolerance=0.1
trot_from=2
disagreement_limit=0.005 # m
: "${ee_limit:=}"

# median of the finite values of a ticks.csv column, skipping the first data row (tick 0)
csv_median() {
  local file=$1 column=$2
  awk -F, -v c="$column" 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == c) k = i; next }
    NR > 2 && k && $k != "nan" && $k != "" { print $k }' "$file" | sort -g |
    awk '{ v[NR] = $1 } END { if (NR == 0) { print "none"; exit }
      p = 0.5 * (NR - 1); lo = int(p); f = p - lo
      printf "%.12g\n", v[lo + 1] + f * (v[(lo + 2 <= NR ? lo + 2 : NR)] - v[lo + 1]) }'
}

run_distributed() {
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
  trap kill_run_processes EXIT
  launch_lockstep "$scenario" "$duration" 480 --pin-solvers
  local json=$run_dir/summary.json
  if [[ -z $run_dir || ! -s $json || ! -s $run_dir/lcm.log ]]; then
    fail "no run directory with an lcm.log and a summary.json in $tmp"
    finish
  fi
  local pinned
  pinned=$(grep -c 'started concord_solver\[.*taskset -c [0-9]' "$run_dir/launch.log")
  check "--pin-solvers: every solver started under taskset ($pinned)" "p >= 2" -v p="${pinned:-0}"
  [[ -s $run_dir/report.txt ]] && sed 's/^/  | /' "$run_dir/report.txt"
  local overlapping iterations
  read -r overlapping iterations < <("$probe" "$run_dir/lcm.log" solver-overlap)
  check "parallel dispatch: the solvers computed at the same time ($overlapping of $iterations iterations overlap)" \
    "o + 0 == o && i + 0 == i && i > 0 && o >= 0.9 * i" -v o="${overlapping:-x}" -v i="${iterations:-x}"
  grep -q "^dispatch     parallel: the solvers' calls overlapped in $overlapping of $iterations " "$run_dir/report.txt" ||
    fail "report.txt's dispatch line does not give the probe's $overlapping of $iterations overlapping iterations"

  local falls fwd
  falls=$(json_get "$json" falls)
  check "never fell (falls $falls, min trunk $(json_get "$json" min_trunk_height_m) m)" "n == 0" -v n="${falls:-1}"

  read -r fwd _ < <("$probe" "$run_dir/lcm.log" forward-speed "$trot_from" "$duration" 2>&1)
  note "figure: mean forward speed over sim time $trot_from .. $duration s: ${fwd:-?} m/s (commanded $speed)"
  check "mean forward speed over sim time $trot_from .. $duration s ($fwd m/s) within $speed_tolerance m/s of $speed" \
    "f != \"\" && f + 0 == f && f >= s - d && f <= s + d" -v f="${fwd:-}" -v s="$speed" -v d="$speed_tolerance"

  local median p90 count n_sub probe_median probe_p90 probe_count csv
  median=$(json_get "$json" horizon_disagreement_median_m)
  p90=$(json_get "$json" horizon_disagreement_p90_m)
  count=$(json_get "$json" horizon_disagreement_count)
  n_sub=$(json_get "$json" subsystems)
  note "figure: end-of-horizon base position disagreement: median $(awk -v m="${median:-nan}" 'BEGIN { printf "%.3f", 1e3 * m }') mm, p90 $(awk -v m="${p90:-nan}" 'BEGIN { printf "%.3f", 1e3 * m }') mm over $count ticks ($n_sub subsystems)"
  read -r probe_median probe_p90 probe_count < <("$probe" "$run_dir/lcm.log" horizon-disagreement 2>&1)
  check "summary.json's disagreement median and p90 ($median, $p90 m; $count ticks) are those computed from the raw answers ($probe_median, $probe_p90 m; $probe_count ticks)" \
    "c == pc && c > 0 && (m - pm) <= 1e-9 + 1e-6 * pm && (pm - m) <= 1e-9 + 1e-6 * pm && (p - pp) <= 1e-9 + 1e-6 * pp && (pp - p) <= 1e-9 + 1e-6 * pp" \
    -v m="${median:-nan}" -v p="${p90:-nan}" -v c="${count:-0}" -v pm="${probe_median:-1e9}" \
    -v pp="${probe_p90:-1e9}" -v pc="${probe_count:--1}"
  csv=$(csv_median "$run_dir/ticks.csv" horizon_disagreement)
  check "ticks.csv's horizon_disagreement column has the same median ($csv m)" \
    "c != \"none\" && (c - m) <= 1e-9 + 1e-6 * m && (m - c) <= 1e-9 + 1e-6 * m" -v c="$csv" -v m="${median:-nan}"
  check "end-of-horizon disagreement median below $(awk -v l="$disagreement_limit" 'BEGIN { print 1e3 * l }') mm ($median m)" \
    "m != \"\" && m != \"null\" && m < l" -v m="${median:-}" -v l="$disagreement_limit"

  if [[ -n $ee_limit ]]; then
    local line ee ee_rms ee_p90 ee_csv
    line=$(grep '^end effector' "$run_dir/report.txt")
    ee=$(sed -n 's/.*: median \([0-9.]*\) m, RMS.*/\1/p' <<<"$line")
    ee_rms=$(sed -n 's/.*, RMS \([0-9.]*\) m, p90.*/\1/p' <<<"$line")
    ee_p90=$(sed -n 's/.*, p90 \([0-9.]*\) m, max.*/\1/p' <<<"$line")
    note "figure: end-effector error after the stand phase: median ${ee:-?} m, RMS ${ee_rms:-?} m, p90 ${ee_p90:-?} m ($line)"
    ee_csv=$(csv_median "$run_dir/ticks.csv" ee_error)
    check "ticks.csv has the ee_error column (median over all ticks $ee_csv m)" "c != \"none\"" -v c="$ee_csv"
    check "end-effector error median below $ee_limit m ($ee m)" "e != \"\" && e < l" -v e="${ee:-}" -v l="$ee_limit"
  fi
}
