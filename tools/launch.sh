#!/usr/bin/env bash
# Launches one concord run: lcm-logger, the scenario's solvers, the coordinator and the simulator on
# one LCM URL, each with its own output log in a fresh run directory; stops them all at the end, on
# Ctrl-C, or when one dies early; prints and saves the log summary. See docs/running.md.
set -uo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
readonly root
readonly build=${CONCORD_BUILD_DIR:-$root/build}
# Installed (cmake --install, docs/install.md), this is <prefix>/share/concord/tools/launch.sh: the
# programs are in <prefix>/bin (tools/install_layout.sh says where), runs go under the current
# directory; CONCORD_BUILD_DIR still picks a build tree's.
concord_bin_dir=
[[ -z ${CONCORD_BUILD_DIR:-} && -f $root/tools/install_layout.sh ]] && source "$root/tools/install_layout.sh"
readonly concord_bin_dir
program() { # program FOLDER NAME: the build tree's FOLDER/NAME, or the installed NAME
  if [[ -n $concord_bin_dir ]]; then echo "$concord_bin_dir/$2"; else echo "$build/$1/$2"; fi
}
readonly me=concord_launch
readonly stop_timeout=5     # s between SIGTERM and SIGKILL
readonly settle=0.5         # s after starting a stage, to catch processes that die at once
readonly drain=0.5          # s after the simulator's end, so that the last messages are logged

usage() {
  cat <<EOF
usage: tools/launch.sh [--scenario NAME|FILE] [--duration S] [--clock lockstep|realtime]
                       [--real-time-factor F]
                       [--lcm-url URL] [--log-dir DIR] [--grace S] [--viewer] [--pin-solvers]
                       [--linear-solver S] [--ipopt-call lean|stock]
                       [--dispatch parallel|sequential] [--no-restart]
                       [--solver-netns NS] [--plant "OPTIONS"] [--pictures] [--help]

Runs lcm-logger, the scenario's solvers, the coordinator and the simulator (started in that order,
all on the same LCM URL) until the simulator has simulated --duration seconds, then stops them and
prints the log summary (concord_log_summary). Everything goes to a fresh run directory
DIR/<YYYYmmdd-HHMMSS>_<scenario>/: lcm.log, one output log per process, launch.log, summary.txt,
summary.json, the timing report (report.txt, CSVs) and its plots (PNGs).

  --scenario NAME|FILE  config/scenarios/NAME.yaml, or a scenario file (default: quadruped_trot_distributed)
  --duration S          simulated seconds (default: the scenario's 'duration' key, else 10)
  --clock C             lockstep (wait for every command: deterministic; default) or realtime
  --real-time-factor F  realtime: simulated seconds per wall-clock second (default 1); 0.5 runs
                        at half speed, and every realtime wait (the coordinator's, the
                        simulator's, --grace) is twice as long: a slower machine keeps the
                        control period
  --lcm-url URL         default: \$LCM_DEFAULT_URL, else a port of its own,
                        udpm://239.255.76.67:PORT?ttl=0 with the first PORT from 7700 that no
                        live concord process uses (written to the run directory's lcm_url, where
                        tools/lcm_spy.sh --run finds it); a URL a live run uses is refused.
                        Each launch also draws a random run id (written to the run directory's
                        run_id) that every process stamps on what it publishes: messages of
                        another run (a replayed log, another launch) are dropped as foreign
  --log-dir DIR         where run directories are made (default: <repo>/runs; installed: ./runs)
  --grace S             when the controller dies early (realtime) or commands the safe stop, keep
                        the simulator (in its safe stop) and the logger running S more simulated
                        seconds (default: 3)
  --viewer              open the simulator's MuJoCo window
  --pin-solvers         pin solver i to the i-th allowed CPU (modulo their number) with taskset, so
                        that each keeps its core (and its cache) when the solvers fit on the cores
  --linear-solver S     every solver's KKT solver: riccati (default), mumps-cached or mumps
  --ipopt-call C        every solver's Ipopt call: lean (Ipopt's algorithm objects kept, the
                        default where the build has it) or stock (ReOptimizeTNLP); docs/ocp.md
  --dispatch D          the coordinator's dispatch: parallel (default) or sequential (a
                        measurement mode: one solver at a time, so that each computes alone, as
                        with a core per subsystem; same iterates, longer ticks)
  --no-restart          a solver that dies is not restarted (by default it is, up to 3 times;
                        meanwhile the coordinator commands its joints from its last plan)
  --solver-netns NS     start the solvers in the network namespace NS (ip netns exec; needs
                        root): another "host" (tools/two_hosts.sh sets it up)
  --plant "OPTIONS"     more options for the simulator, a plant unlike the controller's model
                        (concord_simulator --help): e.g. --plant "--trunk-mass-scale 1.05
                        --latency-ticks 1"; tools/margin_table.sh uses it
  --pictures            after the run, render its pictures (tools/render.sh: snapshot PNGs,
                        strip.png, video.mp4 where ffmpeg is on PATH; its own Xvfb when there is
                        no display); off by default
  --help                this text

Executables come from \$CONCORD_BUILD_DIR (default: <repo>/build; installed: <prefix>/bin).
Exit status: 0 run completed, 1 a process died early or the robot fell, 2 bad usage or missing
executables, 3 the controller did not control (fewer than 90 % of the ticks got a command), 4 the
run ended in the safe stop (the robot lowered onto its belly), 130 interrupted (Ctrl-C or SIGTERM).
Tracking goes into the summary, not into the exit status.
EOF
}

die_usage() {
  echo "$me: $*" >&2
  echo "(tools/launch.sh --help for usage)" >&2
  exit 2
}

is_number() { [[ $1 =~ ^([0-9]+([.][0-9]*)?|[.][0-9]+)$ ]]; }

# ---- command line -------------------------------------------------------------------------------
scenario=quadruped_trot_distributed
duration= # the scenario's `duration` (10 s unless it says), read once the scenario is known
clock=lockstep
url=${LCM_DEFAULT_URL:-}
log_dir=$root/runs
[[ -n $concord_bin_dir ]] && log_dir=$PWD/runs
grace=3
real_time_factor=1
viewer=0
pin_solvers=0
linear_solver=riccati
ipopt_call= # the solver's default
dispatch=parallel
restart=1
solver_netns=
plant_options=
pictures=0
readonly max_restarts=3
while (($# > 0)); do
  opt=$1
  if [[ $opt == --*=* ]]; then # --opt=value
    value=${opt#*=}
    opt=${opt%%=*}
    shift
    has_value=1
  else
    shift
    has_value=0
  fi
  case $opt in
    --scenario | --duration | --clock | --real-time-factor | --lcm-url | --log-dir | --grace | --linear-solver | --ipopt-call | --dispatch | --solver-netns | --plant)
      if ((!has_value)); then
        (($# > 0)) || die_usage "$opt needs a value"
        value=$1
        shift
      fi
      ;;
    --help | -h | --viewer | --pin-solvers | --no-restart | --pictures)
      ((has_value)) && die_usage "$opt takes no value"
      ;;
    *) die_usage "unknown argument '$opt'" ;;
  esac
  case $opt in
    --help | -h)
      usage
      exit 0
      ;;
    --scenario) scenario=$value ;;
    --duration) duration=$value ;;
    --clock) clock=$value ;;
    --real-time-factor) real_time_factor=$value ;;
    --lcm-url) url=$value ;;
    --log-dir) log_dir=$value ;;
    --grace) grace=$value ;;
    --viewer) viewer=1 ;;
    --pin-solvers) pin_solvers=1 ;;
    --linear-solver) linear_solver=$value ;;
    --ipopt-call) ipopt_call=$value ;;
    --dispatch) dispatch=$value ;;
    --no-restart) restart=0 ;;
    --solver-netns) solver_netns=$value ;;
    --plant) plant_options=$value ;;
    --pictures) pictures=1 ;;
  esac
done

if [[ -n $duration ]] && { ! is_number "$duration" || [[ $(awk -v d="$duration" 'BEGIN { print (d > 0) }') != 1 ]]; }; then
  die_usage "--duration $duration: must be a number of seconds > 0"
fi
is_number "$grace" || die_usage "--grace $grace: must be a number of seconds >= 0"
{ is_number "$real_time_factor" && [[ $(awk -v f="$real_time_factor" 'BEGIN { print (f > 0) }') == 1 ]]; } ||
  die_usage "--real-time-factor $real_time_factor: must be a number > 0"
# Wall-clock seconds of the grace: simulated seconds at the real-time factor (lockstep: 1).
grace_wall=$grace
[[ $clock == realtime ]] && grace_wall=$(awk -v g="$grace" -v f="$real_time_factor" 'BEGIN { print g / f }')
[[ $clock == lockstep || $clock == realtime ]] || die_usage "--clock $clock: must be lockstep or realtime"
[[ $linear_solver == riccati || $linear_solver == mumps-cached || $linear_solver == mumps ]] ||
  die_usage "--linear-solver $linear_solver: must be riccati, mumps-cached or mumps"
[[ -z $ipopt_call || $ipopt_call == lean || $ipopt_call == stock ]] ||
  die_usage "--ipopt-call $ipopt_call: must be lean or stock"
[[ $dispatch == parallel || $dispatch == sequential ]] ||
  die_usage "--dispatch $dispatch: must be parallel or sequential"
[[ -n $log_dir ]] || die_usage "--log-dir: empty directory name"
if [[ -n $solver_netns ]] && ! ip netns exec "$solver_netns" true 2>/dev/null; then
  die_usage "--solver-netns $solver_netns: no such network namespace (or not root)"
fi

if [[ -f $scenario ]]; then
  scenario_file=$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")
elif [[ $scenario == */* || $scenario == *.yaml ]]; then
  die_usage "--scenario $scenario: no such file"
elif [[ -f $root/config/scenarios/$scenario.yaml ]]; then
  scenario_file=$root/config/scenarios/$scenario.yaml
else
  known=
  for f in "$root"/config/scenarios/*.yaml; do
    [[ -f $f ]] && known+=" $(basename "$f" .yaml)"
  done
  die_usage "--scenario $scenario: no config/scenarios/$scenario.yaml (known:${known:- none})"
fi
scenario_name=$(basename "$scenario_file")
scenario_name=${scenario_name%.yaml}
scenario_name=${scenario_name%.yml}

simulator_exe=$(program simulator concord_simulator)
solver_exe=$(program solver concord_solver)
coordinator_exe=$(program coordinator concord_coordinator)
summary_exe=$(program tools concord_log_summary)
for exe in "$simulator_exe" "$solver_exe" "$coordinator_exe" "$summary_exe"; do
  [[ -x $exe ]] || {
    echo "$me: $exe is missing: build first (tools/build.sh, or set CONCORD_BUILD_DIR)" >&2
    exit 2
  }
done
command -v lcm-logger >/dev/null || {
  echo "$me: lcm-logger not found (Debian package liblcm-bin; tools/setup.sh installs it)" >&2
  exit 2
}
command -v setsid >/dev/null || {
  echo "$me: setsid not found (Debian package util-linux)" >&2
  exit 2
}

# What the launch needs of the scenario, answered in one place: concord_coordinator --print-scenario
# prints one "key value" line each (solvers, config, duration, rate, fall_rule).
if ! facts=$("$coordinator_exe" --scenario "$scenario_file" --print-scenario 2>&1); then
  echo "$me: cannot read the scenario $scenario_file:" >&2
  echo "$facts" >&2
  exit 2
fi
fact() { printf '%s\n' "$facts" | sed -n "s/^$1 //p"; }
read -ra solvers <<<"$(fact solvers)"
((${#solvers[@]} > 0)) || {
  echo "$me: the scenario $scenario_file names no solver" >&2
  exit 2
}
config_file=$(fact config)
[[ -n $duration ]] || duration=$(fact duration)
rate=$(fact rate)           # the simulator's control rate
fall_rule=$(fact fall_rule) # what counts as a fall
# Every process checks what it will load (scenario, config, URDF, MJCF, each subsystem's OCP) before
# anything starts: a bad file is one line and exit 2, not a process dying after the others started.
precheck() {
  local out
  if ! out=$("$@" --check 2>&1); then
    echo "$me: $(printf '%s\n' "$out" | grep -v '^$' | paste -sd ' ')" >&2
    exit 2
  fi
}
precheck "$coordinator_exe" --scenario "$scenario_file"
plant_args=()
[[ -n $plant_options ]] && read -r -a plant_args <<<"$plant_options"
precheck "$simulator_exe" --config "$config_file" ${plant_args[@]+"${plant_args[@]}"}
for s in "${solvers[@]}"; do precheck "$solver_exe" --config "$config_file" --subsystem "$s"; done

# ---- LCM URL: one of its own, never one a live run uses -------------------------------------------
# Prints the concord processes (pid and command line) that use URL.
users_of_url() {
  local regex
  regex=$(printf '%s' "$1" | sed 's:[][\\.*^$?+(){}|]:\\&:g')
  pgrep -af -- "$regex" 2>/dev/null | grep -E 'concord_(simulator|solver|coordinator)|lcm-logger' || true
}
# Holds a lock on the URL for as long as this script runs (two launches started at the same moment
# must not both take it); the children close it (their start redirects fd 9 away).
lock_url() {
  local file
  file=${TMPDIR:-/tmp}/concord-lcm-$(printf '%s' "$1" | tr -c 'A-Za-z0-9' '_').lock
  exec 9>"$file" || return 1
  flock -n 9
}
if [[ -z $url ]]; then
  for ((port = 7700; port < 7800; ++port)); do
    candidate="udpm://239.255.76.67:$port?ttl=0"
    if [[ -z $(users_of_url "$candidate") ]] && lock_url "$candidate"; then
      url=$candidate
      break
    fi
  done
  [[ -n $url ]] || {
    echo "$me: every port 7700..7799 is in use by live concord runs: give --lcm-url" >&2
    exit 2
  }
elif [[ -n $(users_of_url "$url") ]] || ! lock_url "$url"; then
  echo "$me: $url is in use by a live run (so the runs would hear each other):" >&2
  users_of_url "$url" | sed 's/^/    /' >&2
  echo "$me: give another --lcm-url, or leave it out to get a port of its own" >&2
  exit 2
fi

# ---- run id: every process stamps it on what it publishes and drops the messages of another run
# (a replayed log, another launch on the URL); 62 random bits, never 0 (the processes' default)
run_id_hex=$(od -An -N8 -tx8 /dev/urandom 2>/dev/null | tr -d ' \n')
[[ $run_id_hex =~ ^[0-9a-f]{16}$ ]] || {
  echo "$me: cannot read 8 random bytes from /dev/urandom for the run id" >&2
  exit 2
}
run_id=$((0x$run_id_hex & 0x3FFFFFFFFFFFFFFF))
((run_id > 0)) || run_id=1
readonly run_id

# ---- run directory ------------------------------------------------------------------------------
mkdir -p -- "$log_dir" || exit 2
stamp=$(date +%Y%m%d-%H%M%S)
run_dir=$log_dir/${stamp}_$scenario_name
n=1
until mkdir -- "$run_dir" 2>/dev/null; do # mkdir is atomic: two launches never share a directory
  n=$((n + 1))
  run_dir=$log_dir/${stamp}_${scenario_name}_$n
  ((n < 100)) || {
    echo "$me: cannot create a run directory in $log_dir" >&2
    exit 2
  }
done
run_dir=$(cd "$run_dir" && pwd)
printf '%s\n' "$url" >"$run_dir/lcm_url"
printf '%s\n' "$run_id" >"$run_dir/run_id"

say() { printf '%s: %s\n' "$me" "$*" | tee -a "$run_dir/launch.log"; }
warn() { printf '%s: %s\n' "$me" "$*" | tee -a "$run_dir/launch.log" >&2; }

# ---- processes ----------------------------------------------------------------------------------
declare -A label=() logfile=() live=() exit_status=()
order=()            # pids in start order
controller=()       # solvers and coordinator
logger_pid=
coordinator_pid=
simulator_pid=
interrupts=0
trap 'interrupts=$((interrupts + 1))' INT TERM HUP

# Starts one process in its own session and process group (so that Ctrl-C reaches only this
# script, which then stops everything in order), output to its log file in the run directory.
start() {
  local name=$1 log=$2
  shift 2
  printf '%s: started %s: %s\n' "$me" "$name" "$*" >>"$run_dir/launch.log"
  LCM_DEFAULT_URL=$url setsid "$@" </dev/null >>"$run_dir/$log" 2>&1 9>&- &
  local pid=$!
  label[$pid]=$name
  logfile[$pid]=$log
  live[$pid]=1
  order+=("$pid")
  started_pid=$pid
}

# Signals the process group of a running pid (the process itself if it has no group of its own).
signal_group() {
  kill -s "$1" -- "-$2" 2>/dev/null || kill -s "$1" "$2" 2>/dev/null
}
# After a pid has been reaped: SIGKILL to what is left of its group, never to the pid itself (the
# number may already belong to another process).
kill_remains() {
  kill -s KILL -- "-$1" 2>/dev/null
}

# Waits until one of the given pids exits, the timeout passes (s; 0 = none) or a signal arrives.
# Sets event_pid (empty on a timeout or signal) and records the exit status of the pid.
wait_any() {
  local timeout=$1 timer='' finished='' rc
  shift
  local pids=("$@")
  event_pid=
  ((${#pids[@]} > 0)) || return 0
  if [[ $timeout != 0 ]]; then
    sleep "$timeout" &
    timer=$!
    pids+=("$timer")
  fi
  wait -n -p finished "${pids[@]}" 2>/dev/null # (bash reports a killed job itself: not needed)
  rc=$?
  if [[ -n $timer ]]; then
    [[ ${finished:-} == "$timer" ]] || kill "$timer" 2>/dev/null
    wait "$timer" 2>/dev/null
  fi
  if [[ -n ${finished:-} && ${finished:-} != "$timer" ]]; then
    event_pid=$finished
    exit_status[$finished]=$rc
    unset "live[$finished]"
    kill_remains "$finished" # anything the process left behind in its group
  fi
}

live_of() { # prints those of the given pids still running
  local p
  for p in "$@"; do [[ -n ${live[$p]:-} ]] && printf '%s\n' "$p"; done
}

describe_status() {
  local rc=$1
  if ((rc > 128)); then
    local sig
    sig=$(kill -l $((rc - 128)) 2>/dev/null) || sig=$((rc - 128))
    echo "killed by signal $sig (exit status $rc)"
  else
    echo "exited with status $rc"
  fi
}

# Stops the given processes: SIGTERM to their groups, SIGKILL after stop_timeout s (at once on a
# second Ctrl-C).
stop() {
  local pids
  mapfile -t pids < <(live_of "$@")
  ((${#pids[@]} > 0)) || return 0
  local p
  for p in "${pids[@]}"; do signal_group TERM "$p"; done
  local deadline=$((SECONDS + stop_timeout)) first_interrupts=$interrupts
  while :; do
    mapfile -t pids < <(live_of "${pids[@]}")
    ((${#pids[@]} > 0)) || return 0
    ((SECONDS < deadline && interrupts == first_interrupts)) || break
    wait_any 0.2 "${pids[@]}"
  done
  for p in "${pids[@]}"; do
    warn "${label[$p]} (pid $p) did not stop on SIGTERM: SIGKILL"
    signal_group KILL "$p"
  done
  for p in "${pids[@]}"; do
    wait "$p" 2>/dev/null
    exit_status[$p]=$?
    unset "live[$p]"
    kill_remains "$p"
  done
}

stop_all() { # the reverse of the start: simulator, coordinator, solvers, the logger last
  stop ${simulator_pid:+"$simulator_pid"}
  stop ${coordinator_pid:+"$coordinator_pid"}
  stop ${controller[@]+"${controller[@]}"}
  stop ${logger_pid:+"$logger_pid"}
}

# Never leave a process behind, whatever happens to this script.
# shellcheck disable=SC2317 # called by the EXIT trap
kill_leftovers() {
  local p
  for p in $(live_of "${order[@]}"); do signal_group KILL "$p"; done
}
trap kill_leftovers EXIT

report_death() {
  local p=$1
  warn "${label[$p]} (pid $p) died early, $(describe_status "${exit_status[$p]}"); last lines of ${logfile[$p]}:"
  tail -n 5 "$run_dir/${logfile[$p]}" 2>/dev/null | sed 's/^/    /' | tee -a "$run_dir/launch.log" >&2
}

# Waits the settle time; an exit meanwhile is an early death (event_pid).
settle_or_death() {
  wait_any "$settle" "${!live[@]}"
  [[ -z $event_pid ]]
}

# Starts solver i (its output appended to solver_<name>.log, also after a restart).
declare -A solver_of=() restarts=()
start_solver() {
  local i=$1 s=${solvers[$1]} prefix=()
  [[ -n $solver_netns ]] && prefix=(ip netns exec "$solver_netns")  # ip execs: the pid stays the solver's
  ((pin_solvers)) && prefix+=(taskset -c "${cpu_ids[$((i % ${#cpu_ids[@]}))]}")
  start "concord_solver[$s]" "solver_$s.log" "${prefix[@]}" "$solver_exe" --config "$config_file" --subsystem "$s" --lcm-url "$url" --run-id "$run_id" --linear-solver "$linear_solver" ${ipopt_call:+--ipopt-call "$ipopt_call"}
  solver_of[$started_pid]=$i
}
# A dead solver (docs/faults.md): named, restarted (up to max_restarts times) while the
# coordinator commands its joints from its last plan; false when it is not to be restarted.
restart_solver() {
  local p=$1 i=${solver_of[$1]:-}
  [[ -n $i ]] && ((restart)) || return 1
  local n=$((${restarts[$i]:-0} + 1))
  ((n <= max_restarts)) || return 1
  restarts[$i]=$n
  report_death "$p"
  start_solver "$i"
  local k
  for k in "${!controller[@]}"; do [[ ${controller[$k]} == "$p" ]] && controller[k]=$started_pid; done
  say "restarted ${label[$started_pid]} (pid $started_pid; restart $n of $max_restarts)"
}

died=
say "run directory $run_dir"
say "scenario $scenario_name ($scenario_file), ${#solvers[@]} solver(s): ${solvers[*]} ($linear_solver${ipopt_call:+, $ipopt_call Ipopt call}, $dispatch dispatch); $clock clock$([[ $clock == realtime && $real_time_factor != 1 ]] && echo " at real-time factor $real_time_factor"), ${duration} s; LCM $url, run id $run_id"

start lcm-logger lcm-logger.log lcm-logger --lcm-url="$url" "$run_dir/lcm.log"
logger_pid=$started_pid
settle_or_death || died=$event_pid
if [[ -z $died ]] && ((interrupts == 0)); then
  # The CPUs this script may use (a container or cgroup may allow other IDs than 0..n-1).
  cpu_ids=()
  IFS=, read -ra cpu_ranges <<<"$(awk '/^Cpus_allowed_list/ { print $2 }' /proc/self/status 2>/dev/null)"
  for range in "${cpu_ranges[@]}"; do
    if [[ $range == *-* ]]; then
      for ((c = ${range%-*}; c <= ${range#*-}; ++c)); do cpu_ids+=("$c"); done
    else
      cpu_ids+=("$range")
    fi
  done
  ((${#cpu_ids[@]} > 0)) || cpu_ids=(0)
  for ((i = 0; i < ${#solvers[@]}; ++i)); do
    start_solver "$i"
    controller+=("$started_pid")
  done
  start concord_coordinator coordinator.log "$coordinator_exe" --scenario "$scenario_file" --lcm-url "$url" --run-id "$run_id" --dispatch "$dispatch" --clock "$clock" --real-time-factor "$real_time_factor"
  coordinator_pid=$started_pid
  controller+=("$started_pid")
  settle_or_death || died=$event_pid
fi
if [[ -z $died ]] && ((interrupts == 0)); then
  sim_args=(--config "$config_file" --clock "$clock" --real-time-factor "$real_time_factor" --rate "$rate" --fall-rule "$fall_rule" --duration "$duration" --lcm-url "$url" --run-id "$run_id")
  ((viewer)) && sim_args+=(--viewer)
  sim_args+=(${plant_args[@]+"${plant_args[@]}"})
  start concord_simulator simulator.log "$simulator_exe" "${sim_args[@]}"
  simulator_pid=$started_pid
  say "running: $(for p in "${order[@]}"; do printf '%s (pid %s) ' "${label[$p]}" "$p"; done)"
  while [[ -z $died ]] && ((interrupts == 0)) && [[ -n ${live[$simulator_pid]:-} ]]; do
    wait_any 0 "${!live[@]}"
    [[ -n $event_pid && $event_pid != "$simulator_pid" ]] || continue
    restart_solver "$event_pid" || died=$event_pid
  done
fi

outcome=completed
if ((interrupts > 0)); then
  outcome=interrupted
  say "interrupted: stopping every process"
  stop_all
elif [[ -n $died && $died == "$coordinator_pid" && ${exit_status[$died]} == 4 ]]; then
  outcome=safe_stop
  say "the coordinator commanded the safe stop (see HEALTH in summary.txt) and exited"
  if [[ -n ${live[$simulator_pid]:-} && -n ${live[$logger_pid]:-} ]]; then
    stop "${controller[@]}"
    say "recording the safe stop for up to $grace_wall s"
    wait_any "$grace_wall" "$simulator_pid" "$logger_pid"
  fi
  stop_all
elif [[ -n $died ]]; then
  outcome=died
  report_death "$died"
  if [[ $clock == realtime && -n $simulator_pid && $died != "$logger_pid" ]] &&
    [[ -n ${live[$simulator_pid]:-} && -n ${live[$logger_pid]:-} ]]; then
    # The controller is broken: stop it, and record for a while how the plant takes it (its
    # watchdog starts the safe stop when the commands stop).
    stop "${controller[@]}"
    say "recording the simulator's reaction for up to $grace_wall s"
    wait_any "$grace_wall" "$simulator_pid" "$logger_pid"
  fi
  stop_all
else
  sim_rc=${exit_status[$simulator_pid]}
  if ((sim_rc != 0)); then
    outcome=died
    died=$simulator_pid
    report_death "$simulator_pid"
  fi
  sleep "$drain" & # the last command and status are still on their way to the logger
  wait $! 2>/dev/null
  stop_all
fi
leftover=$(live_of "${order[@]}")
[[ -z $leftover ]] || warn "processes still running after the stop: $leftover"

# ---- summary ------------------------------------------------------------------------------------
rc=0
[[ $outcome == died ]] && rc=1
[[ $outcome == safe_stop ]] && rc=4
if [[ -s $run_dir/lcm.log ]]; then
  if "$summary_exe" "$run_dir/lcm.log" --fall-rule "$fall_rule" >"$run_dir/summary.txt" 2>&1 &&
    "$summary_exe" "$run_dir/lcm.log" --fall-rule "$fall_rule" --json >"$run_dir/summary.json" 2>/dev/null; then
    echo
    cat "$run_dir/summary.txt"
    echo
    json_int() { sed -n "s/^ *\"$1\": *\([0-9-]*\).*/\1/p" "$run_dir/summary.json"; }
    json_number() { sed -n "s/^ *\"$1\": *\([0-9.eE+-]*\).*/\1/p" "$run_dir/summary.json"; }
    falls=$(json_int falls)
    states=$(json_int robot_states)
    commanded=$(json_number commanded_fraction)
    safe_stop=$(sed -n 's/^ *"safe_stop": *\(true\|false\).*/\1/p' "$run_dir/summary.json")
    if [[ ${falls:-0} != 0 ]]; then
      warn "the robot fell ($falls time(s); see summary.txt)"
      ((rc == 0 || rc == 4)) && rc=1
    fi
    if [[ $outcome == completed && ${states:-0} == 0 ]]; then
      warn "lcm-logger recorded no robot state: is LCM multicast working for $url?"
      rc=1
    fi
    if [[ $safe_stop == true ]] && ((rc == 0)); then
      warn "the run ended in the safe stop (see the safe stop and health lines of summary.txt)"
      rc=4
    elif [[ ${states:-0} != 0 ]] && awk -v f="${commanded:-1}" 'BEGIN { exit !(f < 0.9) }' && ((rc == 0)); then
      warn "the controller did not control: $(awk -v f="$commanded" 'BEGIN { printf "%.1f", 100 * f }') % of the ticks got a command (fewer than 90 %)"
      rc=3
    fi
  else
    warn "concord_log_summary failed:"
    sed 's/^/    /' "$run_dir/summary.txt" >&2
    ((rc == 0)) && rc=1
  fi
else
  warn "no log recorded ($run_dir/lcm.log is missing or empty)"
  ((rc == 0)) && rc=1
fi

# ---- report and plots (concord_log_report, tools/plot_run.py): warnings only, never the exit status
if [[ -s $run_dir/lcm.log ]]; then
  report_exe=$(program tools concord_log_report)
  if [[ ! -x $report_exe ]]; then
    warn "warning: $report_exe is missing: no report.txt nor plots (build it)"
  elif ! "$report_exe" "$run_dir/lcm.log" --out "$run_dir" --config "$config_file" --fall-rule "$fall_rule" >"$run_dir/report.log" 2>&1; then
    warn "warning: concord_log_report failed (see report.log); no report.txt nor plots:"
    tail -n 5 "$run_dir/report.log" | sed 's/^/    /' >&2
  else
    say "report: $run_dir/report.txt (and ticks.csv, residuals.csv, solves.csv)"
    if "$root/tools/plot_run.py" "$run_dir" --title "$(basename "$run_dir")" >>"$run_dir/report.log" 2>&1; then
      say "plots: $run_dir/*.png"
    else
      warn "warning: tools/plot_run.py failed (needs /usr/bin/python3 with python3-matplotlib; see report.log):"
      tail -n 5 "$run_dir/report.log" | sed 's/^/    /' >&2
    fi
  fi
  if ((pictures)); then # tools/render.sh: concord_render, under its own Xvfb without a display
    if "$root/tools/render.sh" "$run_dir" --config "$config_file" >"$run_dir/pictures.log" 2>&1; then
      say "pictures: $run_dir/snapshot_*.png, strip.png$([[ -f $run_dir/video.mp4 ]] && echo ', video.mp4')"
      grep -h 'no video' "$run_dir/pictures.log" | sed 's/^concord_render: //' | while read -r l; do say "$l"; done
    else
      warn "warning: tools/render.sh failed (see pictures.log); no pictures:"
      tail -n 3 "$run_dir/pictures.log" | sed 's/^/    /' >&2
    fi
  fi
fi
((interrupts > 0)) && rc=130

case $outcome in
  completed)
    if ((rc == 0)); then
      say "run completed${restarts[*]:+ (solver restarts: ${restarts[*]})}"
    else
      say "run completed, but failed (exit status $rc)"
    fi
    ;;
  died) say "run failed: ${label[$died]} died early" ;;
  safe_stop) say "run ended in the safe stop (exit status $rc)" ;;
  interrupted) say "run interrupted" ;;
esac
say "run directory: $run_dir"
exit "$rc"
