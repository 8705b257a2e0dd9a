#!/usr/bin/env bash
# Integration: the everyday motions of docs/motions.md that concord has so far, each once under
# the distributed controller through tools/launch.sh (lockstep, on a private LCM port), for the
# shortest time that scores it (the command at 1 s, scored from 3 s on), judged from the log by
# concord_log_summary's tracking line (summary.json):
# - turning in place at 0.5 rad/s: yaw-rate RMS error below 0.1 rad/s (the condition);
# - pacing at 0.3 m/s: mean forward speed within 15 % of the command (the condition);
# - crawl at 0.3 m/s, lateral walk at 0.2 m/s and trot at 0.5 m/s: no fall, moving the commanded
#   way at over 60 % of the command. The conditions ask more (crawl within 15 %, the others an RMS
#   error below 0.05 m/s), which the distributed controller does not reach yet (docs/motions.md has
#   the measured figures); these guard against regressions;
# - a switch trot -> crawl -> trot while moving at 0.3 m/s: no fall, over 60 % of the speed after
#   each switch (the condition: within 15 %; not reached yet by the crawl, docs/motions.md);
# - the standing pose changes (height 0.30 and 0.42 m, pitch +15 and -15 degrees): no fall, four
#   holds scored, their errors under 8 cm and 8 degrees (the condition is 1 cm and 2 degrees:
#   not reached yet, docs/motions.md);
# - trotting at 0.3 m/s, pushed sideways by 50 N and then 100 N for 0.2 s: no fall, both pushes
#   scored and recovered (the condition is no fall, and the drift and recovery time reported);
# - the arm robot trotting at 0.3 m/s while its end-effector target goes round a 0.10 m circle at
#   0.25 Hz: end-effector RMS error below 1 cm (the condition; report.txt, from 2 s after
#   the circle's command).
set -uo pipefail
test_name=test_launch_motions
url='udpm://239.255.76.67:7716?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")

summary_of() {  # scenario duration: launches and leaves summary.json's path in $json
  launch_lockstep "$1" "$2" 240
  json=$run_dir/summary.json
  [[ -f $json ]] || fail "$1: no summary.json in $run_dir"
  check "$1: no fall" "falls == 0" -v falls="$(json_get "$json" falls)"
  check "$1: a command was logged and scored over at least 2 s" "w >= 2" \
    -v w="$(json_get "$json" tracking_window_s)"
}

summary_of quadruped_turn_in_place_distributed 5.5
e=$(json_get "$json" yaw_rate_rms_error_radps)
check "turn in place: yaw-rate RMS error $e rad/s below 0.1" "e < 0.1" -v e="$e"

summary_of quadruped_lateral_walk_distributed 5.5
distance=$(json_get "$json" distance_m)
dy=$(json_get "$json" displacement_y_m)
check "lateral walk: moved left (dy $dy m, commanded 0.2 m/s from 1 s)" "dy > 0.6 * 0.2 * 4.5 * 0.8" -v dy="$dy"
check "lateral walk: little forward drift (distance $distance m, dy $dy m)" "distance - dy < 0.3" \
  -v distance="$distance" -v dy="$dy"

summary_of quadruped_pace_distributed 5.5
mean=$(json_get "$json" tracking_mean_forward_mps)
check "pace at 0.3 m/s: mean forward speed $mean m/s within 15 %" "m > 0.255 && m < 0.345" -v m="$mean"

summary_of quadruped_crawl_distributed 5.5
mean=$(json_get "$json" tracking_mean_forward_mps)
check "crawl at 0.3 m/s: mean forward speed $mean m/s over 60 % of the command" "m > 0.18" -v m="$mean"

launch_lockstep quadruped_pose_distributed 13 240
json=$run_dir/summary.json
holds=$(json_get "$json" holds)
height=$(json_get "$json" hold_max_height_error_m)
angle=$(json_get "$json" hold_max_angle_error_deg)
check "pose: four holds scored ($holds)" "h == 4" -v h="$holds"
check "pose: no fall" "f == 0" -v f="$(json_get "$json" falls)"
check "pose: height error $height m and angle error $angle deg under 8 cm and 8 deg" \
  "h < 0.08 && a < 8" -v h="$height" -v a="$angle"

launch_lockstep quadruped_gait_switch_distributed 12 240
json=$run_dir/summary.json
check "gait switch: no fall" "f == 0" -v f="$(json_get "$json" falls)"
read -r crawl _ < <("$probe" "$run_dir/lcm.log" forward-speed 6 8)
read -r trot _ < <("$probe" "$run_dir/lcm.log" forward-speed 10 12)
check "gait switch: crawling at $crawl m/s after trot -> crawl, trotting at $trot m/s after crawl -> trot (over 60 % of 0.3)" \
  "c > 0.18 && t > 0.18" -v c="${crawl:-0}" -v t="${trot:-0}"

summary_of quadruped_trot_fast_distributed 5.5
forward=$(json_get "$json" forward_rms_error_mps)
speed=$(json_get "$json" mean_forward_speed_mps)
check "trot at 0.5 m/s: forward RMS error $forward m/s below 0.2" "f < 0.2" -v f="$forward"
check "trot at 0.5 m/s: mean forward speed $speed m/s over the run above 0.6 x 0.5 x 4.5 / 5.5" \
  "s > 0.6 * 0.5 * 4.5 / 5.5" -v s="$speed"

launch_lockstep quadruped_push_distributed 12 240
json=$run_dir/summary.json
check "push: no fall" "f == 0" -v f="$(json_get "$json" falls)"
check "push: both pushes scored" "n == 2" -v n="$(json_get "$json" pushes)"
drift=$(json_get "$json" push_max_lateral_drift_m)
recovery=$(json_get "$json" push_recovery_time_s)
note "figure: pushes of 50 and 100 N: largest lateral drift $drift m, longest recovery $recovery s"
check "push: both recovered (longest $recovery s after the push's end)" \
  "r != \"\" && r != \"null\" && r >= 0" -v r="$recovery"

launch_lockstep arm_circle_distributed 7 240
line=$(grep '^end effector' "$run_dir/report.txt")
rms=$(sed -n 's/.*, RMS \([0-9.]*\) m, p90.*/\1/p' <<<"$line")
check "arm circle: no fall" "f == 0" -v f="$(json_get "$run_dir/summary.json" falls)"
check "arm circle: end-effector RMS error ${rms:-?} m below 0.01 ($line)" "e != \"\" && e < 0.01" \
  -v e="${rms:-}"
finish
