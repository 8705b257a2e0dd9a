#!/usr/bin/env bash
# Integration (docs/faults.md): bad configuration, files and flags. Each row of the table gives
# tools/launch.sh one fault; it must exit 2 with one line naming the file, key or value, before any
# process starts (no run directory is made, no process uses the URL).
set -uo pipefail
test_name=test_launch_bad_input
url='udpm://239.255.76.67:7798?ttl=0'
# shellcheck source=test/integration/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_build

tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap kill_run_processes EXIT
config=$root/config/aliengo.yaml

# A variant of the robot config (model paths absolute) and a scenario that uses it.
variant() { # NAME SED-EXPRESSION
  sed -e "s|\.\./models/|$root/models/|" -e "$2" "$config" >"$tmp/$1.yaml"
  cat >"$tmp/$1_scenario.yaml" <<YAML
include: [$root/config/motions/quadruped_trot.yaml, $root/config/controllers/centralized.yaml]
config: $tmp/$1.yaml
YAML
  printf '%s' "$tmp/$1_scenario.yaml"
}
grep -q '^config:' "$root/config/controllers/centralized.yaml" "$root/config/motions/quadruped_trot.yaml" ||
  note "(the scenarios name their robot config with 'config:')"

# expect_refusal WHAT NEEDLE LAUNCH-ARGUMENTS...
expect_refusal() {
  local what=$1 needle=$2
  shift 2
  local out rc
  out=$("$root/tools/launch.sh" --duration 1 --lcm-url "$url" --log-dir "$tmp/runs" "$@" 2>&1)
  rc=$?
  local lines
  lines=$(printf '%s\n' "$out" | grep -c '^concord_launch: ')
  if ((rc == 2)) && [[ $out == *"$needle"* ]] && [[ ! -d $tmp/runs || -z $(ls -A "$tmp/runs") ]] &&
    [[ -z $(run_processes) ]]; then
    pass "$what: exit 2, $(printf '%s\n' "$out" | grep -m 1 -F -- "$needle")"
  else
    fail "$what: exit $rc (want 2), output '$out' (want '$needle' in it, no run directory, no process)"
  fi
  ((lines <= 2)) || fail "$what: $lines lines of error (want one, and the usage hint)"
}

expect_refusal "unknown flag" "unknown argument '--bogus'" --bogus
expect_refusal "negative duration" "--duration -1" --duration -1
expect_refusal "unknown scenario" "no config/scenarios/nonexistent.yaml" --scenario nonexistent
expect_refusal "missing required key robot.urdf" "robot.urdf" \
  --scenario "$(variant no_urdf_key '/^  urdf:/d')"
expect_refusal "missing URDF file" "nonexistent.urdf" \
  --scenario "$(variant missing_urdf "s|urdf: .*|urdf: $tmp/nonexistent.urdf|")"
expect_refusal "missing MJCF file" "nonexistent.xml" \
  --scenario "$(variant missing_mjcf "s|mjcf: .*|mjcf: $tmp/nonexistent.xml|")"
expect_refusal "a foot the URDF does not have" "XX_foot" \
  --scenario "$(variant bad_foot 's/RR_foot/XX_foot/g')"
expect_refusal "wrong type" "gait.frequency" \
  --scenario "$(variant wrong_type 's/^  frequency: 1.4 .*/  frequency: fast/')"
expect_refusal "negative value" "gait.frequency" \
  --scenario "$(variant negative 's/^  frequency: 1.4 .*/  frequency: -1.4/')"
expect_refusal "NaN value" "gait.duty" \
  --scenario "$(variant nan 's/^  duty: 0.65 .*/  duty: .nan/')"
expect_refusal "unknown joint in the safe stop" "safe_stop.rest_joints.XX_joint" \
  --scenario "$(variant safe_stop_joint 's/^    RR_calf_joint: -2.7/    XX_joint: -2.7/')"
printf 'include: %s\nadmm: {rhoo: 1}\n' "$root/config/scenarios/quadruped_trot_distributed.yaml" \
  >"$tmp/typo_scenario.yaml"
expect_refusal "an unknown key (a typo of admm.rho)" "admm.rhoo: unknown key" \
  --scenario "$tmp/typo_scenario.yaml"
out=$("$build/solver/concord_solver" --config "$config" --subsystem whole --threads -4 --check 2>&1)
rc=$?
check "concord_solver --threads -4: exit 2 ($rc: $out)" "r == 2" -v r="$rc"
finish
