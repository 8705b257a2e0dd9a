#!/usr/bin/env bash
# Integration: the paper's Fig. 1 top (config/motions/quadruped_two_foot_walk.yaml) under the
# centralized controller (controllers/quadruped_two_foot_walk_centralized.yaml: three Ipopt
# iterations per tick) and then the distributed one (controllers/quadruped_two_foot_distributed.yaml:
# 8 ADMM iterations per tick) through tools/launch.sh (lockstep, on a private LCM port), for the
# motion's 21 s each (about 1 and 1.5 min): the quadruped rears up onto its hind feet, rises to the
# upright stance, walks forward on them, steps in place, lowers and comes back down onto four
# feet. Judged from the log by concord_log_report by every condition of docs/motions.md
# (report.txt's "two feet" lines, the two_foot_* keys of summary.json):
# - no fall by the scenario's rule (on two feet: a link on the floor, or roll beyond 45 degrees);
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

# The walk's own conditions on top of launch_two_foot's: the trunk at least 0.4 m forward in the
# window, at least three steps of each hind foot, and concord_log_report's verdict.
for scenario in quadruped_two_foot_walk_centralized quadruped_two_foot_walk_distributed; do
  launch_two_foot "$scenario" 21 500
  forward=$(json_get "$json" two_foot_forward_m)
  check "$scenario: trunk $forward m forward in the window, at least 0.4 m" "d != \"\" && d != \"null\" && d >= 0.4" -v d="$forward"
  for foot in RL_foot RR_foot; do
    steps=$(json_get "$json" "two_foot_steps_$foot")
    check "$scenario: $foot took $steps steps, at least 3" "n != \"\" && n != \"null\" && n >= 3" -v n="$steps"
  done
  check "$scenario: the walk passes (two_foot_pass)" "v == \"true\"" -v v="$(json_get "$json" two_foot_pass)"
done
finish
