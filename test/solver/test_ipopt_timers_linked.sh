#!/usr/bin/env bash
# Every executable of the build that links libipopt must export Ipopt::CpuTime() and
# Ipopt::SysTime() (solver/ipopt_timers.cpp), or libipopt's PLT calls reach libipopt's own
# getrusage timers. test_ipopt_blas is the exception: a check of the stock library that links
# Ipopt alone. Usage: test_ipopt_timers_linked.sh BUILD_DIR
set -euo pipefail
build=$1
checked=0
failed=0
while IFS= read -r exe; do
  readelf -d "$exe" 2>/dev/null | grep -q 'NEEDED.*libipopt' || continue
  [[ $(basename "$exe") == test_ipopt_blas ]] && continue
  symbols=$(nm -D --defined-only "$exe")
  for s in _ZN5Ipopt7CpuTimeEv _ZN5Ipopt7SysTimeEv; do
    if ! grep -q " T $s\$" <<<"$symbols"; then
      echo "FAIL: $exe does not define and export $s" >&2
      failed=1
    fi
  done
  checked=$((checked + 1))
done < <(find "$build" -type f -perm -u+x -not -path '*/CMakeFiles/*' -not -name '*.sh')
[[ $checked -gt 0 ]] || { echo "FAIL: no executable linking libipopt found in $build" >&2; exit 1; }
[[ $failed -eq 0 ]] || exit 1
echo "$checked executables link libipopt; each exports Ipopt::CpuTime and Ipopt::SysTime"
