# shellcheck shell=bash
# Shared by the integration test scripts (sourced, not run). Sets root, build, probe; provides
# checks that count failures, JSON lookups in summary.json, and the leftover-process check.
# The caller sets test_name and url (its private LCM URL) before sourcing, and tmp (its temporary
# directory) before calling finish.
: "${test_name:?set test_name before sourcing common.sh}" "${url:?set url before sourcing common.sh}"

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${CONCORD_BUILD_DIR:-$root/build}
export CONCORD_BUILD_DIR=$build
# shellcheck disable=SC2034 # used by the scripts that source this file
probe=$build/test/integration/integration_log_probe
failures=0
# The realtime fault tests run the simulator's clock at half speed (launch.sh --real-time-factor):
# they test what a fault does, and a machine at half this one's speed, or one shared with other
# work, must still keep the control period (at full speed a tick took 4.5 ms on one day and 9.4
# ms on a CI machine, against 10 ms). CONCORD_TEST_REAL_TIME_FACTOR=1 runs them in real time.
real_time_factor=${CONCORD_TEST_REAL_TIME_FACTOR:-0.5}
# shellcheck disable=SC2034 # used by the scripts that source this file
realtime=(--clock realtime --real-time-factor "$real_time_factor")

note() { printf '%s: %s\n' "$test_name" "$*"; }
fail() {
  printf '%s: FAIL: %s\n' "$test_name" "$*" >&2
  failures=$((failures + 1))
}
pass() { printf '%s: ok: %s\n' "$test_name" "$*"; }

# check DESCRIPTION AWK-CONDITION  (numbers go in through -v: a=..., b=...)
check() {
  local what=$1 cond=$2
  shift 2
  if [[ $(awk "$@" "BEGIN { print (($cond) ? 1 : 0) }") == 1 ]]; then
    pass "$what"
  else
    fail "$what"
  fi
}

# The value of a flat key in a summary.json (numbers, true/false; strings without their quotes).
json_get() {
  sed -n -e "s/^ *\"$2\": *\"\(.*\)\",\{0,1\}$/\1/p" \
    -e "t" -e "s/^ *\"$2\": *\([^\",]*\),\{0,1\}$/\1/p" "$1" | head -n 1
}

# An ERE matching the URL literally (for pgrep -f).
url_regex() { printf '%s' "$url" | sed 's:[][\\.*^$?+(){}|]:\\&:g'; }

# Pids of the processes whose command line names the private URL (none may outlive a run).
run_processes() { pgrep -f -- "$(url_regex)" || true; }

# Kills (by pid) whatever process of the run is left: the scripts' EXIT trap.
kill_run_processes() {
  local p
  for p in $(run_processes); do kill -KILL "$p" 2>/dev/null; done
}

# Fails (and then kills them, by pid) if processes of the run are left.
check_no_leftovers() {
  local left
  left=$(run_processes)
  if [[ -z $left ]]; then
    pass "no process of the run remains"
    return
  fi
  fail "processes of the run remain: $(ps -o pid=,args= -p "$(echo "$left" | paste -sd,)" 2>/dev/null)"
  local p
  for p in $left; do kill -KILL "$p" 2>/dev/null; done
}

require_build() {
  local exe
  for exe in simulator/concord_simulator solver/concord_solver coordinator/concord_coordinator \
    tools/concord_log_summary test/integration/integration_log_probe; do
    if [[ ! -x $build/$exe ]]; then
      echo "$test_name: $build/$exe is missing (build first)" >&2
      exit 1
    fi
  done
  if [[ -n $(run_processes) ]]; then
    echo "$test_name: processes already use $url (another run of this test?):" >&2
    ps -o pid=,args= -p "$(run_processes | paste -sd,)" >&2
    exit 1
  fi
}

# Skips the test (exit 77, ctest's SKIP_RETURN_CODE) unless it runs as root; why: what needs it.
require_root() {
  if ((EUID != 0)); then
    echo "$test_name: SKIPPED: $1 need root"
    exit 77
  fi
}

# launch_lockstep SCENARIO DURATION TIMEOUT [LAUNCH OPTION...]: one run of tools/launch.sh in
# lockstep on the test's URL into $tmp (made by the caller); checks its exit status (0, or
# $launch_expected_status: 1 for a run known to fall) and that no process is left, prints its
# output, and sets run_dir to the run's directory (empty if none). The launch script stops
# everything on SIGTERM (SIGINT is ignored by background jobs of non-interactive shells);
# timeout's SIGKILL is the last resort.
launch_lockstep() {
  local scenario=$1 duration=$2 limit=$3 start=$SECONDS rc expected=${launch_expected_status:-0}
  shift 3
  note "tools/launch.sh --scenario $scenario --duration $duration (lockstep) --lcm-url $url $*"
  timeout --signal=TERM --kill-after=30 "$limit" "$root/tools/launch.sh" --scenario "$scenario" \
    --duration "$duration" --clock lockstep --lcm-url "$url" --log-dir "$tmp" "$@" >"$tmp/launch.out" 2>&1
  rc=$?
  sed 's/^/  | /' "$tmp/launch.out"
  note "launch.sh exited with $rc after $((SECONDS - start)) s"
  check "launch.sh exit status $expected (got $rc)" "rc == e" -v rc="$rc" -v e="$expected"
  check_no_leftovers
  # shellcheck disable=SC2034 # run_dir: for the caller
  run_dir=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d -name "*_$scenario" | head -n 1)
}

# launch_two_foot SCENARIO DURATION TIMEOUT: launch_lockstep, then the run's docs/motions.md
# figures (report.txt's "two feet" lines, summary.json's two_foot_* keys) and every condition of
# the two-foot walk but the walk's own (its forward travel and steps): no fall, a window of
# at least 5 s with only the hind feet down, nothing but the feet ever on the floor, four feet down
# over the last 0.5 s with the trunk within 3 cm of 0.3748 m. Sets json to the run's summary.json
# (ends the test if there is none).
launch_two_foot() {
  launch_lockstep "$1" "$2" "$3"
  [[ -n $run_dir ]] || { fail "no run directory in $tmp"; finish; }
  json=$run_dir/summary.json
  [[ -f $json ]] || { fail "no summary.json in $run_dir"; finish; }
  grep -A3 '^two feet' "$run_dir/report.txt" | sed 's/^/  | /'
  local window height
  window=$(json_get "$json" two_foot_window_s)
  height=$(json_get "$json" two_foot_final_height_error_m)
  note "figure ($1): two-foot window $window s from $(json_get "$json" two_foot_window_start_s) s, trunk forward $(json_get "$json" two_foot_forward_m) m, steps RL $(json_get "$json" two_foot_steps_RL_foot) RR $(json_get "$json" two_foot_steps_RR_foot), final trunk height error $height m, max |roll| $(json_get "$json" two_foot_max_roll_deg) deg, tick time median $(json_get "$json" tick_time_median_s) s, p90 $(json_get "$json" tick_time_p90_s) s"
  check "$1: no fall" "f == 0" -v f="$(json_get "$json" falls)"
  check "$1: two-foot window $window s of at least 5 s" "w != \"\" && w != \"null\" && w >= 5" -v w="$window"
  check "$1: only the hind feet down in the window" "v == \"true\"" -v v="$(json_get "$json" two_foot_only_hind_feet)"
  check "$1: nothing but the feet touched the floor" "v == \"true\"" -v v="$(json_get "$json" two_foot_feet_only)"
  check "$1: four feet down over the last 0.5 s" "v == \"true\"" -v v="$(json_get "$json" two_foot_four_feet_at_end)"
  check "$1: trunk within 3 cm of 0.3748 m at the end ($height m)" "e != \"\" && e != \"null\" && e <= 0.03" -v e="$height"
}

finish() {
  if ((failures > 0)); then
    echo "$test_name: $failures check(s) failed; the run is kept in ${tmp:-?}" >&2
    exit 1
  fi
  [[ -n ${tmp:-} ]] && rm -rf -- "$tmp"
  echo "$test_name: all checks passed"
  exit 0
}
