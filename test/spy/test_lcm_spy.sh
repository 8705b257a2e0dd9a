#!/usr/bin/env bash
# Component: tools/lcm_spy.sh under Xvfb while a real run publishes on the same private LCM URL.
# Starts Xvfb on a free display, lcm-spy through the launcher, then tools/launch.sh
# (quadruped_trot_centralized, lockstep, 4 s); checks that the launcher found one concord type per
# lcmtypes/*.lcm file (and lcm-spy as many), that lcm-spy stays up while the messages flow and after,
# that it reports no decoding error, that every channel of the run's log decodes the way lcm-spy
# decodes it (SpyDecodeCheck.java), and that a screenshot taken mid-run shows the channel table
# filled; keeps the screenshot (PNG < 300 KB) as $1 (default: ./lcm_spy.png). Stops everything.
set -uo pipefail
test_name=test_lcm_spy
url='udpm://239.255.76.67:7731?ttl=0'
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=test/integration/common.sh
source "$here/../integration/common.sh"
require_build

shot_out=${1:-$PWD/lcm_spy.png}
duration=4            # simulated s of the run (lockstep: about as many wall-clock s, or more)
shot_after=2          # s after the simulator started: the screenshot, while messages flow
max_png_bytes=300000
py=/usr/bin/python3 # Debian's interpreter, with python3-pil (not one of a pyenv or venv)
lcm_jar=/usr/share/java/lcm.jar
types_jar=$build/lcmtypes/concord_lcmtypes.jar
mapfile -t lcm_files < <(ls "$root"/lcmtypes/*.lcm)
expected=${#lcm_files[@]}

for tool in Xvfb:xvfb xwd:x11-apps java:default-jre; do
  command -v "${tool%%:*}" >/dev/null || {
    echo "$test_name: ${tool%%:*} not found (Debian package ${tool#*:})" >&2
    exit 1
  }
done
"$py" -c 'import PIL' 2>/dev/null || {
  echo "$test_name: $py cannot import PIL (Debian package python3-pil)" >&2
  exit 1
}
[[ -r $types_jar ]] || {
  echo "$test_name: $types_jar is missing (build first)" >&2
  exit 1
}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
xvfb_pid=
spy_pid=
launch_pid=
# shellcheck disable=SC2317 # called by the EXIT trap
cleanup() {
  [[ -n $launch_pid ]] && kill -TERM "$launch_pid" 2>/dev/null
  [[ -n $spy_pid ]] && kill -KILL "$spy_pid" 2>/dev/null
  kill_run_processes
  [[ -n $xvfb_pid ]] && kill -KILL "$xvfb_pid" 2>/dev/null
}
trap cleanup EXIT

# Running (a zombie, dead but not yet reaped, is not).
alive() {
  local state
  [[ -n $1 ]] || return 1
  state=$(ps -o stat= -p "$1" 2>/dev/null) || return 1
  [[ -n $state && $state != Z* ]]
}

# Stops a process we started: SIGTERM, SIGKILL after 5 s. Prints how it ended.
stop_pid() {
  local pid=$1 i
  alive "$pid" || return 0
  kill -TERM "$pid" 2>/dev/null
  for ((i = 0; i < 50; i++)); do
    alive "$pid" || break
    sleep 0.1
  done
  alive "$pid" && kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
}

# ---- Xvfb on a free display (-displayfd: the server picks it and writes its number) -------------
Xvfb -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3>"$tmp/display" >"$tmp/xvfb.log" 2>&1 &
xvfb_pid=$!
display=
for ((i = 0; i < 100; i++)); do
  display=$(tr -dc 0-9 <"$tmp/display")
  [[ -n $display ]] && break
  alive "$xvfb_pid" || break
  sleep 0.1
done
if [[ -z $display ]]; then
  sed 's/^/  | /' "$tmp/xvfb.log"
  echo "$test_name: Xvfb did not start" >&2
  exit 1
fi
note "Xvfb on :$display (pid $xvfb_pid)"

# ---- lcm-spy --------------------------------------------------------------------------------------
note "tools/lcm_spy.sh --lcm-url $url --build-dir $build"
env -u CLASSPATH DISPLAY=":$display" "$root/tools/lcm_spy.sh" --lcm-url "$url" --build-dir "$build" \
  >"$tmp/spy.out" 2>&1 &
spy_pid=$! # the launcher execs java: the same pid
ready=0
for ((i = 0; i < 300; i++)); do # lcm-spy prints "Found N plugins" once its window is built
  grep -q '^Found [0-9]* plugins' "$tmp/spy.out" && ready=1 && break
  alive "$spy_pid" || break
  sleep 0.1
done
sleep 1 # the first paint
sed 's/^/  spy | /' "$tmp/spy.out"
if ((!ready)); then
  fail "lcm-spy did not come up (alive: $(alive "$spy_pid" && echo yes || echo no))"
  finish
fi
pass "lcm-spy is up (pid $spy_pid)"
grep -q "^concord_lcm_spy: found $expected concord types in $types_jar" "$tmp/spy.out" &&
  pass "the launcher reports $expected concord types in the jar" ||
  fail "the launcher does not report 'found $expected concord types in $types_jar'"
grep -q "^concord_lcm_spy: $expected types = $expected lcmtypes/\*\.lcm files" "$tmp/spy.out" &&
  pass "the launcher reports that they equal the $expected lcmtypes/*.lcm files" ||
  fail "the launcher does not report '$expected types = $expected lcmtypes/*.lcm files'"
grep -q "^Found $expected LCM types$" "$tmp/spy.out" &&
  pass "lcm-spy itself found $expected LCM types on its classpath" ||
  fail "lcm-spy did not print 'Found $expected LCM types'"

# ---- traffic: a real run on the same URL ----------------------------------------------------------
note "tools/launch.sh --scenario quadruped_trot_centralized --duration $duration --lcm-url $url"
timeout --signal=TERM --kill-after=30 240 "$root/tools/launch.sh" --scenario quadruped_trot_centralized \
  --duration "$duration" --clock lockstep --lcm-url "$url" --log-dir "$tmp" >"$tmp/launch.out" 2>&1 &
launch_pid=$!
running_at=
shot_taken=0
spy_died_during=0
while alive "$launch_pid"; do
  alive "$spy_pid" || spy_died_during=1
  if [[ -z $running_at ]] && grep -q '^concord_launch: running:' "$tmp/launch.out"; then
    running_at=$(date +%s.%N)
  fi
  if [[ -n $running_at ]] && ((!shot_taken)) &&
    [[ $(awk -v a="$running_at" -v b="$(date +%s.%N)" -v d="$shot_after" 'BEGIN { print (b - a >= d) }') == 1 ]]; then
    xwd -root -silent -display ":$display" >"$tmp/screen.xwd" && shot_taken=1
    note "screenshot taken $shot_after s after the simulator started"
  fi
  sleep 0.1
done
wait "$launch_pid"
rc=$?
launch_pid=
sed 's/^/  launch | /' "$tmp/launch.out"
check "launch.sh exit status 0 (got $rc)" "rc == 0" -v rc="$rc"
((spy_died_during)) && fail "lcm-spy died while the messages flowed" ||
  pass "lcm-spy stayed up while the messages flowed"
if ((!shot_taken)); then # the run was over sooner than expected: the table still lists its channels
  note "the run ended before $shot_after s: screenshot after its end"
  xwd -root -silent -display ":$display" >"$tmp/screen.xwd" && shot_taken=1
fi
sleep 1
alive "$spy_pid" && pass "lcm-spy is still alive after the run" || fail "lcm-spy is not alive after the run"
if grep -qE 'Spy\.messageReceived ex|Exception|Error' "$tmp/spy.out"; then
  fail "lcm-spy reported errors:"
  grep -E 'Spy\.messageReceived ex|Exception|Error' "$tmp/spy.out" | head -n 10 | sed 's/^/  spy | /' >&2
else
  pass "lcm-spy reported no decoding error or exception"
fi

# ---- every channel decodes as lcm-spy decodes it ------------------------------------------------
run_dir=$(find "$tmp" -mindepth 1 -maxdepth 1 -type d -name '*_quadruped_trot_centralized' | head -n 1)
log=${run_dir:+$run_dir/lcm.log}
if [[ -z $log || ! -s $log ]]; then
  fail "no lcm.log in $tmp"
else
  java -cp "$lcm_jar:$types_jar" "$here/SpyDecodeCheck.java" "$log" >"$tmp/decode.out" 2>&1
  drc=$?
  sed 's/^/  decode | /' "$tmp/decode.out"
  check "every channel of the run decodes with lcm-spy's type database (exit $drc)" "r == 0" -v r="$drc"
  channels=$(grep -c ' concord\.[a-z_]*_t ' "$tmp/decode.out")
  for ch in ROBOT_STATE JOINT_COMMAND ADMM_ITERATE_WHOLE SUBSYSTEM_SOLUTION_WHOLE ADMM_STATUS MPC_TIMING; do
    grep -qE "^$ch +concord\.[a-z_]+_t +[1-9][0-9]* messages, 0 undecodable" "$tmp/decode.out" ||
      fail "channel $ch is not in the log with a concord type and every message decoded"
  done
  check "$channels channels decoded as concord types (>= 6)" "n >= 6" -v n="$channels"
fi

# ---- the screenshot ---------------------------------------------------------------------------------
if ((shot_taken)); then
  if "$py" "$here/xwd_to_png.py" "$tmp/screen.xwd" "$tmp/lcm_spy.png" --max-bytes "$max_png_bytes" \
    --text-rows >"$tmp/png.out" 2>&1; then
    read -r dims bytes rows <"$tmp/png.out"
    note "screenshot $dims, $bytes bytes, $rows text rows in lcm-spy's channel table"
    check "screenshot PNG below $max_png_bytes bytes ($bytes)" "b > 0 && b < m" -v b="$bytes" -v m="$max_png_bytes"
    check "the channel table lists the run's channels ($rows rows of text, >= 6)" "r >= 6" -v r="$rows"
    mkdir -p "$(dirname "$shot_out")" && cp "$tmp/lcm_spy.png" "$shot_out" && note "screenshot kept as $shot_out"
  else
    fail "xwd_to_png.py failed: $(cat "$tmp/png.out")"
  fi
else
  fail "no screenshot (xwd failed)"
fi

# ---- stop everything --------------------------------------------------------------------------------
stop_pid "$spy_pid"
spy_pid=
stop_pid "$xvfb_pid"
alive "$xvfb_pid" && fail "Xvfb (pid $xvfb_pid) is still running" || pass "Xvfb stopped"
xvfb_pid=
check_no_leftovers
finish
