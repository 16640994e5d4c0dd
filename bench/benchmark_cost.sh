#!/usr/bin/env bash
# The benchmark suites' cost (docs/benchmark.md, "The suite"): the wall time of the reference rows
# (every shipped controller, default and tuned) and of one submitted controller (pd_jtf), for the
# standard and the ci suite, with --workers 2; recorded in docs/benchmark.md's "benchmark cost"
# block by bench/record_block.py.
# Usage: bench/benchmark_cost.sh BUILD_DIR [--record]
set -euo pipefail
build=${1:?usage: bench/benchmark_cost.sh BUILD_DIR [--record]}
root=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
report="$tmp/report.txt"
run() {  # run LABEL ARGS...
  local label=$1; shift
  local start end
  start=$(date +%s.%N)
  "$build/mrm-ftc" benchmark "$@" --workers 2 > "$tmp/out.log" 2>&1
  end=$(date +%s.%N)
  printf '%-44s %7.1f s   (%s)\n' "$label" "$(echo "$end - $start" | bc)" "$(grep "^suite" "$tmp/out.log" | sed 's/ on 2 worker.*//')" >> "$report"
}
run "standard suite, reference rows (8 laws)" --reference --suite standard --out "$tmp/ref_standard"
run "standard suite, one submitted (pd_jtf)" --controller pd_jtf --suite standard --out "$tmp/sub_standard" --no-figures
run "ci suite, reference rows (8 laws)" --reference --suite ci --out "$tmp/ref_ci"
run "ci suite, one submitted (pd_jtf)" --controller pd_jtf --suite ci --out "$tmp/sub_ci" --no-figures
cat "$report"
if [ "${2:-}" = "--record" ]; then
  python3 "$root/bench/record_block.py" "$root/docs/benchmark.md" "benchmark cost" "$report" bench/benchmark_cost.sh
fi
