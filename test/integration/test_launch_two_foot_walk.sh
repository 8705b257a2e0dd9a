#!/usr/bin/env bash
# Integration: the paper's Fig. 1 top (config/motions/quadruped_two_foot_walk.yaml) under the
# centralized controller (controllers/quadruped_two_foot_walk_centralized.yaml: three Ipopt
# iterations per tick) and then the distributed one (controllers/quadruped_two_foot_distributed.yaml:
# 8 ADMM iterations per tick) through tools/launch.sh (lockstep, on a private LCM port), for the
# motion's 21 s each (about 1 and 1.5 min): the quadruped rears up onto its hind feet, rises to the
# upright stance, walks forward on them, steps in place, lowers and comes back down onto four
# feet. Judged from the log by concord_log_report by every condition of DESIGN.md section 8
# (report.txt's "two feet" lines, the two_foot_* keys of summary.json):
# - no fall by the scenario's rule (section 8's: a link on the floor, or roll beyond 45 degrees);
# - a two-foot window (both front feet out of contact and above 0.10 m) of at least 5 s, in which
#   nothing but the hind feet touches the floor;
# - the trunk at least 0.4 m forward over the window, and at least three steps of each hind foot
#   in it (out of contact 50 ms, lifted 2 cm, landing 3 cm ahead);
# - nothing but the feet touches the floor at any time;
# - over the last 0.5 s all four feet down and the trunk within 3 cm of 0.3748 m.
set -uo pipefail
test_name=test_launch_two_foot_walk
url='udpm://239.255.76.67:7720?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")

# Runs scenario $1 for $2 s, prints its two-foot figures and checks the walk's conditions: a
# window of at least 5 s, the trunk at least 0.4 m forward in it, at least $3 steps of each hind
# foot. Sets json.
run_walk() {
  launch_two_foot "$1" "$2" 500
  local window forward rl rr
  window=$(json_get "$json" two_foot_window_s)
  forward=$(json_get "$json" two_foot_forward_m)
  rl=$(json_get "$json" two_foot_steps_RL_foot)
  rr=$(json_get "$json" two_foot_steps_RR_foot)
  note "figure ($1): two-foot window $window s, trunk forward $forward m, steps RL $rl RR $rr, final trunk height error $(json_get "$json" two_foot_final_height_error_m) m, max |roll| $(json_get "$json" two_foot_max_roll_deg) deg, tick time median $(json_get "$json" tick_time_median_s) s, p90 $(json_get "$json" tick_time_p90_s) s"
  check "$1: two-foot window $window s of at least 5 s" "w != \"\" && w != \"null\" && w >= 5" -v w="$window"
  check "$1: trunk $forward m forward in the window, at least 0.4 m" "d != \"\" && d != \"null\" && d >= 0.4" -v d="$forward"
  check "$1: RL took $rl steps, at least $3" "n >= m" -v n="${rl:-0}" -v m="$3"
  check "$1: RR took $rr steps, at least $3" "n >= m" -v n="${rr:-0}" -v m="$3"
}

for scenario in quadruped_two_foot_walk_centralized quadruped_two_foot_walk_distributed; do
  run_walk "$scenario" 21 3
  height=$(json_get "$json" two_foot_final_height_error_m)
  check "$scenario: no fall" "f == 0" -v f="$(json_get "$json" falls)"
  check "$scenario: only the hind feet down in the window" "v == \"true\"" -v v="$(json_get "$json" two_foot_only_hind_feet)"
  check "$scenario: nothing but the feet touched the floor" "v == \"true\"" -v v="$(json_get "$json" two_foot_feet_only)"
  check "$scenario: four feet down over the last 0.5 s" "v == \"true\"" -v v="$(json_get "$json" two_foot_four_feet_at_end)"
  check "$scenario: trunk within 3 cm of 0.3748 m at the end ($height m)" "e != \"\" && e != \"null\" && e <= 0.03" -v e="$height"
  check "$scenario: section 8 passes (two_foot_pass)" "v == \"true\"" -v v="$(json_get "$json" two_foot_pass)"
done
finish
