#!/usr/bin/env bash
# Bad input through the command line: every scenario in tests/fixtures/bad/ (and a scenario file
# that does not exist) must make
#   mrm-ftc simulate FILE --out SCRATCH/out_X   exit with code 2, print exactly one line on
#                                               stderr naming the file, and create no SCRATCH/out_X;
#   mrm-ftc validate FILE                       exit with code 2.
# Usage: cli_bad_input.sh PATH/TO/mrm-ftc SCRATCH_DIR
set -u

if [[ $# -ne 2 ]]; then
  echo "usage: $0 PATH/TO/mrm-ftc SCRATCH_DIR" >&2
  exit 64
fi
cli=$1
scratch=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bad_dir="$here/fixtures/bad"

if [[ ! -x "$cli" ]]; then
  echo "not an executable: $cli" >&2
  exit 64
fi
mkdir -p "$scratch" || exit 64

passed=0
failed=0
fail() {  # prints one problem; check() counts the file once
  echo "FAIL $1: $2"
  ok=0
}

check() {  # check FILE NAME
  local file=$1 name=$2 out="$scratch/out_$2" err="$scratch/stderr_$2" rc lines
  rm -rf "$out"
  "$cli" simulate "$file" --out "$out" >/dev/null 2>"$err"
  rc=$?
  ok=1
  if [[ $rc -ne 2 ]]; then fail "$name" "simulate exited with $rc, expected 2"; fi
  lines=$(wc -l <"$err")
  if [[ $lines -ne 1 ]]; then
    fail "$name" "simulate printed $lines lines on stderr, expected exactly 1:"
    sed 's/^/    /' "$err"
  elif ! grep -qF "$(basename "$file")" "$err"; then
    fail "$name" "the message does not name $(basename "$file"): $(cat "$err")"
  fi
  if [[ -e "$out" ]]; then fail "$name" "simulate left $out behind"; fi

  "$cli" validate "$file" >/dev/null 2>&1
  rc=$?
  if [[ $rc -ne 2 ]]; then fail "$name" "validate exited with $rc, expected 2"; fi

  if [[ $ok -eq 1 ]]; then
    echo "ok   $name: $(cat "$err")"
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
  fi
}

shopt -s nullglob
files=("$bad_dir"/*.yaml)
if [[ ${#files[@]} -eq 0 ]]; then
  echo "no bad scenarios in $bad_dir" >&2
  exit 1
fi
for f in "${files[@]}"; do
  name=$(basename "$f" .yaml)
  check "$f" "$name"
done
check "$bad_dir/no_such_scenario.yaml" "missing_scenario_file"

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
