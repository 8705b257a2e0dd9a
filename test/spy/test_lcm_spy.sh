#!/usr/bin/env bash
# Component: tools/lcm_spy.sh under Xvfb while a real run publishes on the same private LCM URL.
# Starts Xvfb on a free display, lcm-spy through the launcher, then tools/launch.sh
# (quadruped_trot_centralized, lockstep, 6 s) on the same URL. Checks that the launcher found one
# concord type per lcmtypes/*.lcm file (and lcm-spy itself as many), that lcm-spy stays up while the
# messages flow and after, that it reports no decoding error, and that every channel of the run's
# log decodes the way lcm-spy decodes it (SpyDecodeCheck.java). Mid-run it takes a screenshot of the
# channel table (which must list the run's channels), double-clicks the ROBOT_STATE row (lcm-spy's
# structure viewer must open, titled ROBOT_STATE) and takes a second screenshot with the viewer
# moved beside the table. Keeps the second (PNG < 300 KB) as $1 (default ./lcm_spy.png) and the
# first as <$1 without .png>_table.png. Stops everything it started.
set -uo pipefail
test_name=test_lcm_spy
url='udpm://239.255.76.67:7731?ttl=0'
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# Sets root and build; note, pass, fail, check, check_no_leftovers, kill_run_processes, finish.
# shellcheck source=test/integration/common.sh
source "$here/../integration/common.sh"
require_build

shot_out=${1:-$PWD/lcm_spy.png}
duration=6   # simulated s of the run (lockstep: 6 to 15 wall-clock s on 2 cores)
shot_after=3 # s after the simulator started: the screenshots, while the messages flow
max_png_bytes=300000
py=/usr/bin/python3 # Debian's interpreter, with python3-pil (not one of a pyenv or venv)
lcm_jar=/usr/share/java/lcm.jar
jchart_jar=/usr/share/java/jchart2d.jar
types_jar=$build/lcmtypes/concord_lcmtypes.jar
lcm_files=("$root"/lcmtypes/*.lcm)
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

# verify DESCRIPTION COMMAND...: passes or fails DESCRIPTION by the command's status.
verify() {
  local what=$1
  shift
  if "$@"; then pass "$what"; else fail "$what"; fi
}

# Running (a zombie, dead but not yet reaped, is not).
alive() {
  local state
  [[ -n $1 ]] || return 1
  state=$(ps -o stat= -p "$1" 2>/dev/null) || return 1
  [[ -n $state && $state != Z* ]]
}

# Stops a process we started: SIGTERM, SIGKILL after 5 s.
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
verify "the launcher reports: found $expected concord types in .../concord_lcmtypes.jar" \
  grep -qE "^concord_lcm_spy: found $expected concord types in .*/concord_lcmtypes\.jar:" "$tmp/spy.out"
verify "the launcher reports: $expected types = $expected lcmtypes/*.lcm files" \
  grep -qF "concord_lcm_spy: $expected types = $expected lcmtypes/*.lcm files" "$tmp/spy.out"
verify "lcm-spy itself reports: Found $expected LCM types" grep -qx "Found $expected LCM types" "$tmp/spy.out"

# ---- the screenshots (while the run goes on) ----------------------------------------------------
x11() { DISPLAY=":$display" "$py" "$here/x11_window.py" "$@"; }
shot() { xwd -root -silent -display ":$display" >"$1"; }
table_shot=0 # 1: the table screenshot is in $tmp/table.xwd
viewer_shot=0
viewer_title=
# The channel table; then a double-click on the ROBOT_STATE row (the rows are sorted by channel:
# ADMM_ITERATE_WHOLE, ADMM_STATUS, JOINT_COMMAND, [LCM_SELF_TEST,] MPC_TIMING, ROBOT_STATE,
# SUBSYSTEM_SOLUTION_WHOLE: it is the last but one) opens lcm-spy's structure viewer of the channel,
# at (0, 0) like every window without a window manager: it is moved below the table's rows.
take_screenshots() {
  shot "$tmp/table.xwd" || return
  table_shot=1
  "$py" "$here/xwd_to_png.py" "$tmp/table.xwd" "$tmp/table.png" --text-rows >"$tmp/table_png.out" 2>&1 || return
  local ys
  read -r _ _ _ ys <"$tmp/table_png.out"
  local rows=()
  IFS=, read -r -a rows <<<"$ys"
  ((${#rows[@]} >= 2)) || return
  x11 double-click 60 "${rows[${#rows[@]} - 2]}"
  local i
  for ((i = 0; i < 30; i++)); do # the viewer: an 650x400 window titled with the channel's name
    sleep 0.1
    viewer_title=$(x11 list | awk '$4 == "650x400" { $1 = $2 = $3 = $4 = ""; sub(/^ +/, ""); print; exit }')
    [[ -n $viewer_title ]] && break
  done
  [[ -n $viewer_title ]] || return
  x11 move "$viewer_title" 150 160
  sleep 1.5 # a few live updates of the viewer
  shot "$tmp/viewer.xwd" && viewer_shot=1
}

# ---- traffic: a real run on the same URL ----------------------------------------------------------
note "tools/launch.sh --scenario quadruped_trot_centralized --duration $duration --lcm-url $url"
timeout --signal=TERM --kill-after=30 240 "$root/tools/launch.sh" --scenario quadruped_trot_centralized \
  --duration "$duration" --clock lockstep --lcm-url "$url" --log-dir "$tmp" >"$tmp/launch.out" 2>&1 &
launch_pid=$!
running_at=
shots_done=0
shots_mid_run=0
spy_died_during=0
while alive "$launch_pid"; do
  alive "$spy_pid" || spy_died_during=1
  if [[ -z $running_at ]] && grep -q '^concord_launch: running:' "$tmp/launch.out"; then
    running_at=$(date +%s.%N)
  fi
  if [[ -n $running_at ]] && ((!shots_done)) &&
    [[ $(awk -v a="$running_at" -v b="$(date +%s.%N)" -v d="$shot_after" 'BEGIN { print (b - a >= d) }') == 1 ]]; then
    take_screenshots
    shots_done=1
    alive "$launch_pid" && shots_mid_run=1
    note "screenshots taken from $shot_after s after the simulator started (run still going: $((shots_mid_run)))"
  fi
  sleep 0.1
done
wait "$launch_pid"
rc=$?
launch_pid=
sed 's/^/  launch | /' "$tmp/launch.out"
check "launch.sh exit status 0 (got $rc)" "rc == 0" -v rc="$rc"
verify "lcm-spy stayed up while the messages flowed" test "$spy_died_during" = 0
if ((!shots_done)); then # the run was over sooner than expected: the table still lists its channels
  note "the run ended before $shot_after s: screenshots after its end"
  take_screenshots
fi
sleep 1
verify "lcm-spy is still alive after the run" alive "$spy_pid"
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
  java -cp "$lcm_jar:$jchart_jar:$types_jar" "$here/SpyDecodeCheck.java" "$log" >"$tmp/decode.out" 2>&1
  drc=$?
  sed 's/^/  decode | /' "$tmp/decode.out"
  check "every concord channel of the run decodes with lcm-spy's type database (exit $drc)" "r == 0" -v r="$drc"
  channels=$(grep -c ' concord\.[a-z_]*_t ' "$tmp/decode.out")
  for ch in ROBOT_STATE JOINT_COMMAND ADMM_ITERATE_WHOLE SUBSYSTEM_SOLUTION_WHOLE ADMM_STATUS MPC_TIMING; do
    grep -qE "^$ch +concord\.[a-z_]+_t +[1-9][0-9]* messages, 0 undecodable" "$tmp/decode.out" ||
      fail "channel $ch is not in the log with a concord type and every message decoded"
  done
  check "$channels channels decoded as concord types (>= 6)" "n >= 6" -v n="$channels"
fi

# ---- the screenshots ------------------------------------------------------------------------------
if ((table_shot)) && [[ -s $tmp/table.png ]]; then
  read -r dims bytes nrows _ <"$tmp/table_png.out"
  note "table screenshot $dims, $bytes bytes, $nrows rows of text in lcm-spy's channel table"
  check "the channel table lists the run's channels ($nrows rows of text, >= 6)" "r >= 6" -v r="$nrows"
  mkdir -p "$(dirname "$shot_out")" && cp "$tmp/table.png" "${shot_out%.png}_table.png"
else
  fail "no screenshot of the channel table: $(cat "$tmp/table_png.out" 2>/dev/null)"
fi
verify "a double-click on the ROBOT_STATE row opened lcm-spy's structure viewer (window: '${viewer_title:-none}')" \
  test "$viewer_title" = ROBOT_STATE
if ((viewer_shot)); then
  if "$py" "$here/xwd_to_png.py" "$tmp/viewer.xwd" "$tmp/lcm_spy.png" --max-bytes "$max_png_bytes" \
    >"$tmp/png.out" 2>&1; then
    read -r dims bytes <"$tmp/png.out"
    note "screenshot with the viewer $dims, $bytes bytes"
    check "screenshot PNG below $max_png_bytes bytes ($bytes)" "b > 0 && b < m" -v b="$bytes" -v m="$max_png_bytes"
    cp "$tmp/lcm_spy.png" "$shot_out" && note "screenshots kept as $shot_out and ${shot_out%.png}_table.png"
  else
    fail "xwd_to_png.py failed: $(cat "$tmp/png.out")"
  fi
fi

# ---- stop everything --------------------------------------------------------------------------------
stop_pid "$spy_pid"
spy_pid=
stop_pid "$xvfb_pid"
verify "Xvfb (pid $xvfb_pid) stopped" test -z "$(alive "$xvfb_pid" && echo running)"
xvfb_pid=
check_no_leftovers
finish
