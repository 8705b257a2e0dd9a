#!/usr/bin/env bash
# Renders a run's pictures (concord_render: snapshots, strip.png, video.mp4 where ffmpeg is on
# PATH) into its run directory. Where there is no display (DISPLAY unset), starts its own Xvfb on a
# free display for the renderer's hidden OpenGL window, and stops it afterwards. See
# docs/running.md, "Pictures".
#
#   tools/render.sh RUN_DIR|LOG [concord_render options...]     (concord_render --help lists them)
#   tools/render.sh --check --config FILE     (can an OpenGL context be made here? exit 0 or 3)
#
# Exit status: concord_render's (0 written, 1 failed, 2 bad usage, 3 no OpenGL context: also when
# Xvfb is missing or does not start).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${CONCORD_BUILD_DIR:-$root/build}
render=$build/tools/concord_render
if [[ -z ${CONCORD_BUILD_DIR:-} && -f $root/tools/install_layout.sh ]]; then # installed: docs/install.md
  source "$root/tools/install_layout.sh"
  render=$concord_bin_dir/concord_render
fi
me=render.sh

if [[ ${1:-} == --help || ${1:-} == -h || $# == 0 ]]; then
  sed -n 2,10p "$0" | sed 's/^# \{0,1\}//'
  exit $(($# == 0 ? 2 : 0))
fi
args=("$@")
[[ -d $1 ]] && args[0]=$1/lcm.log # a run directory: its log
[[ -x $render ]] || {
  echo "$me: $render is missing: build it (tools/build.sh; needs zlib1g-dev)" >&2
  exit 1
}
if [[ -n ${DISPLAY:-} || -n ${WAYLAND_DISPLAY:-} ]]; then
  exec "$render" "${args[@]}"
fi

command -v Xvfb >/dev/null || {
  echo "$me: no display (DISPLAY unset) and no Xvfb (Debian package xvfb): no OpenGL context" >&2
  exit 3
}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_render.XXXXXX") || exit 1
xvfb_pid=
cleanup() {
  if [[ -n $xvfb_pid ]]; then
    kill -TERM "$xvfb_pid" 2>/dev/null
    wait "$xvfb_pid" 2>/dev/null
  fi
  rm -rf -- "$tmp"
}
trap cleanup EXIT
# -displayfd: the server picks a free display and writes its number (no race, no xauth needed).
: >"$tmp/display"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$tmp/display" >"$tmp/xvfb.log" 2>&1 &
xvfb_pid=$!
display=
for ((i = 0; i < 100; i++)); do
  display=$(tr -dc 0-9 <"$tmp/display")
  [[ -n $display ]] && break
  kill -0 "$xvfb_pid" 2>/dev/null || break
  sleep 0.1
done
if [[ -z $display ]]; then
  echo "$me: Xvfb did not start: no OpenGL context; its output:" >&2
  sed 's/^/    /' "$tmp/xvfb.log" >&2
  exit 3
fi
echo "$me: no display: Xvfb on :$display"
DISPLAY=:$display "$render" "${args[@]}"
