#!/usr/bin/env bash
# Integration: the distributed quadruped with the Z1 arm (front, hind and arm solvers) through
# tools/launch.sh, lockstep clock, 6 s (stand 1 s, trot 5 s at 0.3 m/s), on a private LCM port.
# Checks (distributed.sh): exit 0, no fall, mean forward speed over sim time 2 .. 6 s within
# 0.1 m/s of 0.3, end-of-horizon base position disagreement median below 5 mm (and the same from
# the raw answers), end-effector error median after the stand phase below 2 cm (report.txt, from
# the robot config launch.sh passes to concord_log_report), no process left.
set -uo pipefail
test_name=test_launch_arm_distributed
url='udpm://239.255.76.67:7714?ttl=0'
scenario=arm_trot_distributed
ee_limit=0.02
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
# shellcheck source=test/integration/distributed.sh
source "$(dirname "${BASH_SOURCE[0]}")/distributed.sh"
require_build
run_distributed
finish
