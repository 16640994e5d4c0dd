#!/usr/bin/env bash
# The tree's C and C++ formatting (.clang-format, clang-format 14):
#   scripts/format.sh          format every tracked C++ file in place
#   scripts/format.sh --check  list the files that are not formatted; exit 1 if any (CI)
set -euo pipefail
cd "$(dirname "$0")/.."
cf=$(command -v clang-format-14 || command -v clang-format || true)
[[ -n $cf ]] || { echo "format.sh: clang-format not found (Debian: apt-get install clang-format)" >&2; exit 1; }
mapfile -t files < <(git ls-files --cached --others --exclude-standard '*.cpp' '*.hpp' '*.h' '*.cc' '*.c' |
                     while read -r f; do [[ -f $f ]] && echo "$f"; done)
if [[ ${1:-} == --check ]]; then
  bad=()
  for f in "${files[@]}"; do
    "$cf" --dry-run --Werror "$f" > /dev/null 2>&1 || bad+=("$f")
  done
  if [[ ${#bad[@]} -gt 0 ]]; then
    echo "format.sh: ${#bad[@]} of ${#files[@]} files are not formatted (run scripts/format.sh):" >&2
    printf '  %s\n' "${bad[@]}" >&2
    exit 1
  fi
  echo "format.sh: all ${#files[@]} C++ files are formatted ($("$cf" --version | head -1))"
else
  "$cf" -i "${files[@]}"
  echo "format.sh: formatted ${#files[@]} files"
fi
