#!/usr/bin/env bash
# Integration: the first half of the paper's Fig. 1 top (config/motions/quadruped_two_foot_stand.yaml)
# under the centralized and then the distributed controller (controllers/centralized.yaml,
# controllers/quadruped_two_foot_distributed.yaml) through tools/launch.sh (lockstep, on a private
# LCM port), for the motion's 12 s each: the quadruped rears up onto its hind feet, balances on
# them and comes back down onto four feet. Judged from the log by concord_log_report by the
# definitions of docs/motions.md#the-two-foot-walk (report.txt's "two feet" lines, the two_foot_*
# keys of summary.json), all but the walk's (its forward travel and steps):
# - no fall by the scenario's rule (on two feet: a link on the floor, or roll beyond 45 degrees);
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

for scenario in quadruped_two_foot_stand_centralized quadruped_two_foot_stand_distributed; do
  launch_two_foot "$scenario" 12 400
done
finish
