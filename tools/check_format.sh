#!/usr/bin/env bash
# Checks that every C++ file of the project (*.cpp, *.hpp, *.h that git tracks, or that are untracked
# but not ignored) is formatted as .clang-format says. Exits 1 and lists the files that are not.
#
#   tools/check_format.sh          check (what CI runs)
#   tools/check_format.sh --fix    rewrite the unformatted files in place
#
# Uses clang-format-14 (Debian bookworm) or $CLANG_FORMAT; other versions may format differently.
set -euo pipefail

usage() { sed -n '2,8s/^# \{0,1\}//p' "$0"; }

fix=0
case "${1:-}" in
  "") ;;
  --fix) fix=1 ;;
  -h | --help) usage; exit 0 ;;
  *) echo "check_format.sh: unknown argument '$1'" >&2; usage >&2; exit 2 ;;
esac

root="$(git -C "$(dirname "${BASH_SOURCE[0]}")" rev-parse --show-toplevel)"
cd "$root"

if [[ -z "${CLANG_FORMAT:-}" ]]; then
  if command -v clang-format-14 >/dev/null; then
    CLANG_FORMAT=clang-format-14
  else
    CLANG_FORMAT=clang-format
  fi
fi
if ! command -v "$CLANG_FORMAT" >/dev/null; then
  echo "check_format.sh: $CLANG_FORMAT not found (apt-get install clang-format)" >&2
  exit 2
fi
if ! "$CLANG_FORMAT" --version | grep -q 'version 14\.'; then
  echo "check_format.sh: warning: $("$CLANG_FORMAT" --version) is not clang-format 14" >&2
fi

files=()
while IFS= read -r -d '' f; do
  [[ -f "$f" ]] && files+=("$f")  # a tracked file deleted in the work tree is still listed
done < <(git ls-files -z -co --exclude-standard -- '*.cpp' '*.hpp' '*.h')

bad=()
for f in "${files[@]}"; do
  if ! "$CLANG_FORMAT" --dry-run --Werror "$f" >/dev/null 2>&1; then
    bad+=("$f")
  fi
done

if ((${#bad[@]} == 0)); then
  echo "check_format.sh: ${#files[@]} files formatted"
  exit 0
fi
if ((fix)); then
  "$CLANG_FORMAT" -i "${bad[@]}"
  printf 'reformatted %s\n' "${bad[@]}"
  exit 0
fi
echo "check_format.sh: ${#bad[@]} of ${#files[@]} files not formatted (run tools/check_format.sh --fix):" >&2
printf '  %s\n' "${bad[@]}" >&2
exit 1
