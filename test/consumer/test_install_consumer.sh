#!/usr/bin/env bash
# The installed package (docs/install.md): installs the build tree into a temporary prefix (cmake
# --install BUILD --prefix TMP), then, with nothing of the build or source tree:
#   - the installed tree has the programs, the launcher, the libraries, headers, LCM types, models,
#     config and the package config; no installed program holds the source tree's path;
#   - test/consumer (one source file) configures with find_package(concord), builds and runs: the
#     Aliengo model through concord::rbd, the standing OCP solved and evaluated through
#     concord::ocp, a robot state translated into its message, Ipopt's own timers, Ipopt's
#     algorithm headers not on its include path;
#   - an installed program finds its scenario relative to its prefix (concord_closed_loop
#     --scenario NAME), and refuses a CONCORD_DATA_DIR without config/;
#   - the installed launcher (bin/concord_launch) runs a short lockstep run with the installed
#     programs and config, on a private LCM port, and leaves no process behind.
# Usage: test_install_consumer.sh BUILD_DIR CXX_COMPILER [COMPILER_LAUNCHER]
set -uo pipefail
test_name=test_install_consumer
build=$1
cxx=$2
launcher=${3:-}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_root=$(cd "$here/../.." && pwd)
url='udpm://239.255.76.67:7761?ttl=0'
unset CONCORD_BUILD_DIR CONCORD_DATA_DIR DESTDIR

failures=0
pass() { printf '%s: ok: %s\n' "$test_name" "$*"; }
fail() {
  printf '%s: FAIL: %s\n' "$test_name" "$*" >&2
  failures=$((failures + 1))
}
finish() {
  if ((failures > 0)); then
    echo "$test_name: $failures check(s) failed (logs in $tmp)" >&2
    trap - EXIT
    kill_leftovers
    exit 1
  fi
  echo "$test_name: passed"
  exit 0
}
url_processes() { pgrep -f -- "$(printf '%s' "$url" | sed 's:[][\\.*^$?+(){}|]:\\&:g')" || true; }
kill_leftovers() {
  local p
  for p in $(url_processes); do kill -KILL "$p" 2>/dev/null; done
}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/concord_$test_name.XXXXXX")
trap 'kill_leftovers; rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

# ---- install ------------------------------------------------------------------------------------
if ! cmake --install "$build" --prefix "$prefix" >"$tmp/install.log" 2>&1; then
  tail -n 20 "$tmp/install.log" >&2
  fail "cmake --install $build --prefix $prefix failed (build everything first)"
  finish
fi
pass "cmake --install into $prefix"
for f in bin/concord_simulator bin/concord_solver bin/concord_coordinator bin/concord_log_summary \
  bin/concord_resolve bin/concord_closed_loop bin/concord_launch \
  lib/libconcord_rbd.a lib/libconcord_ocp.a lib/libconcord_config.a \
  lib/cmake/concord/concordConfig.cmake lib/cmake/concord/concordConfigVersion.cmake \
  lib/cmake/concord/FindLCM.cmake lib/cmake/concord/FindSuiteSparse.cmake \
  include/concord/common/rbd/model.hpp include/concord/solver/ocp.hpp \
  include/concord/robot_state_t.hpp include/concord/lcm/channels.hpp \
  share/concord/config/aliengo.yaml share/concord/config/scenarios/quadruped_trot_centralized.yaml \
  share/concord/models/aliengo.urdf share/concord/models/aliengo_scene.xml \
  share/concord/lcmtypes/robot_state.lcm share/concord/tools/launch.sh \
  share/concord/tools/install_layout.sh; do
  [[ -e $prefix/$f ]] || fail "the install has no $f"
done
[[ -e $build/lcmtypes/concord_lcmtypes.jar && ! -e $prefix/share/concord/lcmtypes/concord_lcmtypes.jar ]] &&
  fail "the install has no share/concord/lcmtypes/concord_lcmtypes.jar"
holding=()
for exe in "$prefix"/bin/*; do
  grep -qF -- "$source_root/" "$exe" && holding+=("$(basename "$exe")")
done
if ((${#holding[@]} == 0)); then
  pass "no installed program holds the source tree's path ($source_root)"
else
  fail "installed programs hold the source tree's path $source_root: ${holding[*]}"
fi

# ---- the consumer project -----------------------------------------------------------------------
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
configure=(cmake -S "$here" -B "$tmp/consumer" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx")
[[ -n $launcher ]] && configure+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
if ! "${configure[@]}" >"$tmp/consumer_configure.log" 2>&1; then
  tail -n 20 "$tmp/consumer_configure.log" >&2
  fail "the consumer does not configure with find_package(concord)"
  finish
fi
pass "the consumer configures with find_package(concord) from $prefix"
if ! cmake --build "$tmp/consumer" >"$tmp/consumer_build.log" 2>&1; then
  tail -n 30 "$tmp/consumer_build.log" >&2
  fail "the consumer does not build against the installed package"
  finish
fi
pass "the consumer builds against the installed package"
# Its compile and link lines name the prefix only: no include directory of the source tree, nothing
# of the build tree.
if grep -qF -e "-I$source_root" -e "-isystem $source_root" -e "$build/" "$tmp/consumer/build.ninja" \
  "$tmp/consumer/CMakeFiles/concord_consumer.dir/flags.make" "$tmp/consumer/CMakeFiles/concord_consumer.dir/link.txt" 2>/dev/null; then
  fail "the consumer's build names the source tree's headers or the build tree ($source_root, $build)"
else
  pass "the consumer's compile and link lines name neither the source tree's headers nor the build tree"
fi

if ! CONCORD_DATA_DIR=$prefix/share/concord "$tmp/consumer/concord_consumer" >"$tmp/consumer.out" 2>&1; then
  cat "$tmp/consumer.out" >&2
  fail "concord_consumer failed"
  finish
fi
sed 's/^/    /' "$tmp/consumer.out"
field() { # field LINE_KEY NAME: the value after NAME on the output line that starts with LINE_KEY
  awk -v k="$1" -v n="$2" '$1 == k { for (i = 2; i < NF; ++i) if ($i == n) print $(i + 1) }' \
    "$tmp/consumer.out"
}
check() { # check DESCRIPTION AWK-CONDITION -v a=...
  local what=$1 cond=$2
  shift 2
  if [[ $(awk "$@" "BEGIN { print (($cond) ? 1 : 0) }") == 1 ]]; then pass "$what"; else fail "$what"; fi
}
data=$(awk '$1 == "data_dir" { print $2 }' "$tmp/consumer.out")
[[ $data == "$prefix/share/concord" ]] && pass "data directory from CONCORD_DATA_DIR ($data)" ||
  fail "data directory $data, not $prefix/share/concord"
check "the Aliengo model: nq 19, nv 18, 24.937 kg" "q == 19 && v == 18 && m > 24.936 && m < 24.938" \
  -v q="$(field model nq)" -v v="$(field model nv)" -v m="$(field model mass)"
check "standing at 0.3748 m: the foot's centre at its radius 0.0265 m ($(field model foot_z))" \
  "z > 0.0255 && z < 0.0275" -v z="$(field model foot_z)"
check "RNEA at rest: the base carries the weight, 24.937 x 9.81 N ($(field model gravity_fz))" \
  "f > 244.6 && f < 244.7" -v f="$(field model gravity_fz)"
check "the standing OCP solves (status $(field ocp status)) to a dynamics residual under 1e-6 ($(field ocp dynamics))" \
  "s == 0 && d < 1e-6" -v s="$(field ocp status)" -v d="$(field ocp dynamics)"
check "its first-stage contact forces carry the weight ($(field ocp fz) N, within 5 %)" \
  "f > 0.95 * 244.63 && f < 1.05 * 244.63" -v f="$(field ocp fz)"
check "a robot state into robot_state_t: tick 7, 12 joints" "t == 7 && j == 12" \
  -v t="$(field robot_state_t tick)" -v j="$(field robot_state_t joints)"
grep -qx 'ipopt_timers ipopt cpu_time_positive 1' "$tmp/consumer.out" &&
  pass "the consumer keeps Ipopt's own timers (CPU time read by getrusage)" ||
  fail "the consumer's Ipopt timers are not Ipopt's"
grep -qx 'ipopt_algorithm_headers hidden' "$tmp/consumer.out" &&
  pass "Ipopt's algorithm headers (the solver library's own) are not on the consumer's include path" ||
  fail "Ipopt's algorithm headers are on the consumer's include path"

# ---- installed programs find their data ---------------------------------------------------------
if "$prefix/bin/concord_closed_loop" --scenario quadruped_trot_centralized --duration 0.05 \
  --trace-every 0 >"$tmp/closed_loop.out" 2>&1; then
  pass "installed concord_closed_loop --scenario quadruped_trot_centralized finds it under $prefix"
else
  tail -n 5 "$tmp/closed_loop.out" >&2
  fail "installed concord_closed_loop --scenario quadruped_trot_centralized failed"
fi
CONCORD_DATA_DIR=$tmp/nowhere "$prefix/bin/concord_closed_loop" --scenario quadruped_trot_centralized \
  >"$tmp/nowhere.out" 2>&1
status=$?
if ((status != 0)) && grep -q "CONCORD_DATA_DIR=$tmp/nowhere: no config/" "$tmp/nowhere.out"; then
  pass "a CONCORD_DATA_DIR without config/ is refused, naming it (exit $status)"
else
  fail "CONCORD_DATA_DIR=$tmp/nowhere: exit $status, $(head -n 1 "$tmp/nowhere.out")"
fi

# ---- the installed launcher ---------------------------------------------------------------------
if [[ -n $(url_processes) ]]; then
  fail "processes on $url are running before the launch"
  finish
fi
(cd "$tmp" && "$prefix/bin/concord_launch" --scenario quadruped_trot_centralized --duration 0.5 \
  --lcm-url "$url" >"$tmp/launch.out" 2>&1)
status=$?
run_dir=$(sed -n 's/^concord_launch: run directory: //p' "$tmp/launch.out" | head -n 1)
if ((status == 0)) && [[ $run_dir == "$tmp/runs/"* && -s $run_dir/summary.txt ]]; then
  pass "bin/concord_launch ran 0.5 s lockstep into ./runs (exit 0, summary.txt)"
else
  tail -n 10 "$tmp/launch.out" >&2
  fail "bin/concord_launch: exit $status, run directory '$run_dir'"
fi
for p in concord_solver concord_coordinator concord_simulator; do
  grep -q "started $p.*: $prefix/bin/$p .*$prefix/share/concord/config/" "$run_dir/launch.log" 2>/dev/null ||
    fail "the launcher did not start $prefix/bin/$p on the installed config"
done
[[ -n $(url_processes) ]] && fail "processes of the launch remain"

finish
