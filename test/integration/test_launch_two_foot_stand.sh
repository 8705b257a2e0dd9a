#!/usr/bin/env bash
# Integration: the first half of the paper's Fig. 1 top (config/motions/quadruped_two_foot_stand.yaml)
# under the centralized and then the distributed controller (controllers/centralized.yaml,
# controllers/quadruped_two_foot_distributed.yaml) through tools/launch.sh (lockstep, on a private
# LCM port), for the motion's 12 s each: the quadruped rears up onto its hind feet, balances on
# them and comes back down onto four feet. Judged from the log by concord_log_report by DESIGN.md
# section 8's definitions of the two-foot walk (report.txt's "two feet" lines, the two_foot_* keys
# of summary.json), all but the walk's (its forward travel and steps):
# - no fall by the scenario's rule (section 8's: a link on the floor, or roll beyond 45 degrees);
# - a two-foot window (both front feet out of contact and above 0.10 m) of at least 5 s, in which
#   nothing but the hind feet touches the floor;
# - nothing but the feet touches the floor at any time;
# - over the last 0.5 s all four feet down and the trunk within 3 cm of 0.3748 m.
set -uo pipefail
test_name=test_launch_two_foot_stand
url='udpm://239.255.76.67:7718?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")

# Runs scenario $1, prints its two-foot figures (report.txt's lines, window, roll, tick times) and
# checks its window: at least 5 s, only the hind feet down. Sets json, window and start.
run_stand() {
  launch_two_foot "$1" 12 400
  window=$(json_get "$json" two_foot_window_s)
  start=$(json_get "$json" two_foot_window_start_s)
  note "figure ($1): two-foot window $window s from $start s, final trunk height error $(json_get "$json" two_foot_final_height_error_m) m, max |roll| $(json_get "$json" two_foot_max_roll_deg) deg, tick time median $(json_get "$json" tick_time_median_s) s, p90 $(json_get "$json" tick_time_p90_s) s"
  check "$1: two-foot window $window s of at least 5 s" "w != \"\" && w != \"null\" && w >= 5" -v w="$window"
  check "$1: only the hind feet down in the window" "v == \"true\"" -v v="$(json_get "$json" two_foot_only_hind_feet)"
}

for scenario in quadruped_two_foot_stand_centralized quadruped_two_foot_stand_distributed; do
  run_stand "$scenario"
  height=$(json_get "$json" two_foot_final_height_error_m)
  check "$scenario: no fall" "f == 0" -v f="$(json_get "$json" falls)"
  check "$scenario: nothing but the feet touched the floor" "v == \"true\"" -v v="$(json_get "$json" two_foot_feet_only)"
  check "$scenario: four feet down over the last 0.5 s" "v == \"true\"" -v v="$(json_get "$json" two_foot_four_feet_at_end)"
  check "$scenario: trunk within 3 cm of 0.3748 m at the end ($height m)" "e != \"\" && e != \"null\" && e <= 0.03" -v e="$height"
done
finish
