#!/usr/bin/env bash
# The coordinator process shares no Ipopt, MUMPS or OpenMP with the solvers (issue 13): what it
# needs of the solver side (references, stage layout, the iterate and answer) lives in
# common/control. Checked on the linked executable, with ldd; the solver must link Ipopt (so that
# the check can fail).
set -euo pipefail
build=$1
coordinator=$build/coordinator/concord_coordinator
solver=$build/solver/concord_solver
fail() { echo "FAIL: $*" >&2; exit 1; }
[[ -x $coordinator && -x $solver ]] || fail "executables missing in $build"
libs=$(ldd "$coordinator")
if grep -Ei 'ipopt|mumps|gomp|libomp' <<<"$libs"; then fail "concord_coordinator links the above"; fi
solver_libs=$(ldd "$solver")  # captured first: grep -q would cut the pipe (pipefail)
grep -qi ipopt <<<"$solver_libs" || fail "concord_solver does not link Ipopt: is ldd working?"
echo "concord_coordinator links no Ipopt, MUMPS or OpenMP; concord_solver links Ipopt"
