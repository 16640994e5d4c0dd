#!/usr/bin/env bash
# Regenerates the benchmark suites' committed reference rows (docs/benchmark.md, "Reference rows"):
# `mrm-ftc benchmark --reference --suite SUITE --out benchmarks/reference/SUITE` for each suite: the
# shipped controllers (each campaign's own, default gains, and the tuned ones of benchmarks/tuned/)
# on every entry, one CLASS_ARM.csv per entry and reference.json (the provenance). Run it after a
# change to a campaign, an arm, a robot file, the tuned gains or a law (the ctest
# benchmark_reference_ci fails until the ci suite's rows are regenerated), then rerun
# scripts/doc_numbers.py docs/benchmark.md for the docs' scorecards.
# Usage: scripts/benchmark_reference.sh BUILD_DIR [WORKERS] [SUITE...]   (default suites: standard ci)
set -euo pipefail
build=${1:?usage: scripts/benchmark_reference.sh BUILD_DIR [WORKERS] [SUITE...]}
workers=${2:-2}
shift $(( $# >= 2 ? 2 : 1 ))
suites=("$@")
[ ${#suites[@]} -gt 0 ] || suites=(standard ci)
root=$(cd "$(dirname "$0")/.." && pwd)
for suite in "${suites[@]}"; do
  # Run from the tree's root so that the provenance's working directory is the same everywhere.
  (cd "$root" && "$build/mrm-ftc" benchmark --reference --suite "$suite" --out "benchmarks/reference/$suite" \
     --workers "$workers")
done
