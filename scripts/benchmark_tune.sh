#!/usr/bin/env bash
# Regenerates the benchmark's tuned reference gains (docs/benchmark.md, "Tuned reference controllers"):
# runs `mrm-ftc tune benchmarks/tuning/ARM.yaml` for each arm and copies each controller's
# NAME/tuned.yaml (a controller block file) to benchmarks/tuned/ARM/NAME.yaml, with the run's
# tuning.json beside them (its settings, budget and best objective: the provenance).
# Usage: scripts/benchmark_tune.sh BUILD_DIR [WORKERS] [ARM...]   (default arms: mrm3 ur5 panda)
# Then regenerate the reference rows: scripts/benchmark_reference.sh BUILD_DIR.
set -euo pipefail
build=${1:?usage: scripts/benchmark_tune.sh BUILD_DIR [WORKERS] [ARM...]}
workers=${2:-2}
shift $(( $# >= 2 ? 2 : 1 ))
arms=("$@")
[ ${#arms[@]} -gt 0 ] || arms=(mrm3 ur5 panda)
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for arm in "${arms[@]}"; do
  "$build/mrm-ftc" tune "$root/benchmarks/tuning/$arm.yaml" --out "$tmp/$arm" --workers "$workers" --no-figures
  rm -rf "$root/benchmarks/tuned/$arm"
  mkdir -p "$root/benchmarks/tuned/$arm"
  for d in "$tmp/$arm"/*/; do
    name=$(basename "$d")
    # The comment line names the tuning file by the path given above: made relative to the tree.
    sed "1s#$root/##" "$d/tuned.yaml" > "$root/benchmarks/tuned/$arm/$name.yaml"
  done
  # Paths relative to the tree, the working directory "." (installed files name no build machine's tree).
  sed "s#$root/##g; s#\"$root\"#\".\"#g" "$tmp/$arm/tuning.json" > "$root/benchmarks/tuned/$arm/tuning.json"
done
