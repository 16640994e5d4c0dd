#!/usr/bin/env bash
# clang-tidy (.clang-tidy's checks, clang-tidy 14) over the library's and the CLI's sources:
#   scripts/tidy.sh BUILD_DIR     (a build configured with CMAKE_EXPORT_COMPILE_COMMANDS, e.g. the
#                                  release preset's; scripts/test.sh runs it on its build)
# Exit 1 when a check fires (the checks are errors: WarningsAsErrors in .clang-tidy).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/tidy.sh BUILD_DIR}
tidy=$(command -v clang-tidy-14 || command -v clang-tidy || true)
[[ -n $tidy ]] || { echo "tidy.sh: clang-tidy not found (Debian: apt-get install clang-tidy-14)" >&2; exit 1; }
[[ -f $build/compile_commands.json ]] || { echo "tidy.sh: no $build/compile_commands.json (configure with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)" >&2; exit 1; }
# The sources the build compiles (app/commands/campaign_no_mpi.cpp only without MPI).
mapfile -t files < <(/usr/bin/python3 -c '
import json, os, sys
root = os.getcwd()
seen = set()
for e in json.load(open(sys.argv[1])):
    f = os.path.relpath(e["file"], root)
    if (f.startswith("src/") or f.startswith("app/")) and f not in seen:
        seen.add(f); print(f)' "$build/compile_commands.json")
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# -Wno-unknown-warning-option: the build's GCC flags (-Wno-restrict) are not clang's.
if ! printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 4 "$tidy" -p "$build" --quiet \
     --extra-arg=-Wno-unknown-warning-option > "$log" 2>&1; then
  grep -E 'warning:|error:' "$log" | grep -v 'warnings generated' >&2 || cat "$log" >&2
  echo "tidy.sh: clang-tidy found problems in the ${#files[@]} sources (above)" >&2
  exit 1
fi
echo "tidy.sh: ${#files[@]} sources pass .clang-tidy ($("$tidy" --version | grep -m1 version))"
