#!/usr/bin/env bash
# Integration: the distributed quadruped (front and hind solvers) through tools/launch.sh, lockstep
# clock, 6 s (stand 1 s, trot 5 s at 0.3 m/s), on a private LCM port. Checks (distributed.sh): exit
# 0, no fall, mean forward speed over sim time 2 .. 6 s within 0.1 m/s of 0.3, end-of-horizon base
# position disagreement median below 5 mm (and the same from the raw answers), no process left.
set -uo pipefail
test_name=test_launch_distributed
url='udpm://239.255.76.67:7713?ttl=0'
scenario=quadruped_trot_distributed
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
# shellcheck source=test/integration/distributed.sh
source "$(dirname "${BASH_SOURCE[0]}")/distributed.sh"
require_build
run_distributed
finish
