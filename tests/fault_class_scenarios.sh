#!/usr/bin/env bash
# The fault-class scenarios the benchmark suite uses (scenarios/faults/*.yaml, docs/benchmark.md
# "Fault classes"): each validates (exit 0) and runs to its end without diverging (exit 0).
# Usage: fault_class_scenarios.sh PATH/TO/mrm-ftc SOURCE_DIR SCRATCH_DIR
set -u
if [[ $# -ne 3 ]]; then
  echo "usage: $0 PATH/TO/mrm-ftc SOURCE_DIR SCRATCH_DIR" >&2
  exit 64
fi
cli=$1
src=$2
scratch=$3
rm -rf "$scratch"
mkdir -p "$scratch" || exit 64
shopt -s nullglob
files=("$src"/scenarios/faults/*.yaml)
if [[ ${#files[@]} -lt 11 ]]; then
  echo "FAIL: expected at least 11 scenarios in $src/scenarios/faults, found ${#files[@]}"
  exit 1
fi
failed=0
for f in "${files[@]}"; do
  name=$(basename "$f" .yaml)
  if ! "$cli" validate "$f" >"$scratch/$name.validate" 2>&1; then
    echo "FAIL $name: validate: $(cat "$scratch/$name.validate")"
    failed=$((failed + 1))
    continue
  fi
  if ! "$cli" simulate "$f" --out "$scratch/$name" >/dev/null 2>"$scratch/$name.err"; then
    echo "FAIL $name: simulate: $(cat "$scratch/$name.err")"
    failed=$((failed + 1))
    continue
  fi
  if ! grep -q '"diverged": *false' "$scratch/$name/summary.json"; then
    echo "FAIL $name: the run diverged or wrote no summary"
    failed=$((failed + 1))
    continue
  fi
  echo "ok   $name"
done
[[ $failed -eq 0 ]]
