#!/usr/bin/env bash
# Plays a recorded concord log (runs/<run>/lcm.log) back onto LCM with lcm-logplayer, e.g. to watch
# it in lcm-spy (tools/lcm_spy.sh). See docs/replay.md.
set -uo pipefail

readonly me=concord_replay

usage() {
  cat <<EOF
usage: tools/replay.sh LOG [--lcm-url URL] [--speed X] [--channels REGEX] [--force] [--help]

Publishes every event of LOG (an lcm-logger log, e.g. runs/<run>/lcm.log) on the LCM URL with its
recorded timing, through lcm-logplayer (Debian package liblcm-bin), and exits when the log ends
(Ctrl-C stops it). Watch it with lcm-spy on the same URL.

  --lcm-url URL     where to publish (default: \$LCM_DEFAULT_URL, else
                    udpm://239.255.76.67:7667?ttl=0, the launch script's default)
  --speed X         playback speed multiplier, > 0 (default: 1; 2 = twice as fast)
  --channels REGEX  only the channels matching this GLib regular expression (default: all)
  --force           play even when concord processes run on the URL (see below)
  --help            this text

The log carries ROBOT_STATE and JOINT_COMMAND. Every message carries its run's id (tools/launch.sh
draws one per launch, RUN_DIR/run_id): a live run drops another run's messages as foreign, so a
replay cannot drive it, but its log then holds both (the summary leaves the replay out). The
script refuses when it sees a concord process whose command line names the URL (as
tools/launch.sh starts them); use a port of your own, e.g.
--lcm-url 'udpm://239.255.76.67:7790?ttl=0', or --force. It refuses even with --force when such a
process has the log's own run id (the run_id file beside the log): that run would take the replay
for its own messages.

Exit status: 0 the log was played to its end, 1 lcm-logplayer failed, 2 bad usage or missing
lcm-logplayer, 130 interrupted.
EOF
}

die_usage() {
  echo "$me: $*" >&2
  echo "(tools/replay.sh --help for usage)" >&2
  exit 2
}

is_number() { [[ $1 =~ ^([0-9]+([.][0-9]*)?|[.][0-9]+)([eE][-+]?[0-9]+)?$ ]]; }

log=
url=${LCM_DEFAULT_URL:-}
[[ -n $url ]] || url='udpm://239.255.76.67:7667?ttl=0'
speed=1
channels=
force=0
while (($# > 0)); do
  opt=$1
  shift
  has_value=0
  if [[ $opt == --*=* ]]; then # --opt=value
    value=${opt#*=}
    opt=${opt%%=*}
    has_value=1
  fi
  case $opt in
    --lcm-url | --speed | --channels)
      if ((!has_value)); then
        (($# > 0)) || die_usage "$opt needs a value"
        value=$1
        shift
      fi
      ;;
    --help | -h | --force)
      ((has_value)) && die_usage "$opt takes no value"
      ;;
    -*) die_usage "unknown option '$opt'" ;;
    *)
      [[ -z $log ]] || die_usage "one log only (got '$log' and '$opt')"
      log=$opt
      continue
      ;;
  esac
  case $opt in
    --help | -h)
      usage
      exit 0
      ;;
    --lcm-url) url=$value ;;
    --speed) speed=$value ;;
    --channels) channels=$value ;;
    --force) force=1 ;;
  esac
done

[[ -n $log ]] || die_usage "no log given"
[[ -f $log && -r $log ]] || die_usage "$log: no such readable file"
[[ -s $log ]] || die_usage "$log: empty log"
[[ -n $url ]] || die_usage "--lcm-url: empty URL"
if ! is_number "$speed" || [[ $(awk -v s="$speed" 'BEGIN { print (s > 0) }') != 1 ]]; then
  die_usage "--speed $speed: must be a number > 0"
fi
command -v lcm-logplayer >/dev/null || {
  echo "$me: lcm-logplayer not found (Debian package liblcm-bin; tools/setup.sh installs it)" >&2
  exit 2
}

# The log's run id, when it sits in a run directory of tools/launch.sh.
log_run_id=
run_id_file=$(dirname "$log")/run_id
if [[ -s $run_id_file ]]; then
  log_run_id=$(head -n 1 "$run_id_file")
  [[ $log_run_id =~ ^-?[0-9]+$ ]] || die_usage "$run_id_file: '$log_run_id' is not a run id"
fi

# Concord processes on the URL drop the replay as foreign unless they are of the log's own run.
url_regex=$(printf '%s' "$url" | sed 's:[][\\.*^$?+(){}|]:\\&:g')
live=$(pgrep -af -- "$url_regex" 2>/dev/null | grep -E 'concord_(simulator|solver|coordinator)' || true)
if [[ -n $live && -n $log_run_id ]] && grep -qE -- "--run-id(=| )$log_run_id( |$)" <<<"$live"; then
  echo "$me: concord processes of the log's own run (run id $log_run_id) run on $url: they would" \
    "take the replay for their own messages; refusing (even with --force):" >&2
  printf '%s\n' "$live" | sed 's/^/    /' >&2
  exit 2
fi
if [[ -n $live ]]; then
  if ((force)); then
    echo "$me: warning: concord processes run on $url and will receive the replay (of another" \
      "run than theirs: dropped as foreign, and recorded in their log):" >&2
  else
    echo "$me: concord processes run on $url and would receive the replay (use another" \
      "--lcm-url, or --force):" >&2
  fi
  printf '%s\n' "$live" | sed 's/^/    /' >&2
  ((force)) || exit 2
fi

args=(--lcm-url="$url" --speed="$speed")
[[ -n $channels ]] && args+=(--regexp="$channels")
echo "$me: playing $log ($(wc -c <"$log") bytes${log_run_id:+, run id $log_run_id}) on $url at speed $speed${channels:+, channels matching $channels}"

# In the background (so that this script can forward Ctrl-C and SIGTERM: a background job of a
# non-interactive shell ignores SIGINT).
lcm-logplayer "${args[@]}" "$log" &
player=$!
trap 'kill -TERM "$player" 2>/dev/null' INT TERM HUP
wait "$player"
rc=$?
while kill -0 "$player" 2>/dev/null; do # wait returns early when a trapped signal arrives
  wait "$player"
  rc=$?
done
trap - INT TERM HUP
if ((rc > 128)); then
  echo "$me: interrupted" >&2
  exit 130
fi
if ((rc != 0)); then
  echo "$me: lcm-logplayer exited with status $rc" >&2
  exit 1
fi
echo "$me: done"
exit 0
