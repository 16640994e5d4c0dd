#!/usr/bin/env bash
# The committed reference rows of a benchmark suite are what the code makes now: regenerates the
# suite's rows (mrm-ftc benchmark --reference) and requires every CLASS_ARM.csv to be the same
# bytes as the committed one, and the same set of files. Bitwise: a campaign's rows are the same
# bytes for any number of workers on one platform (docs/campaigns.md); another C library or
# compiler may change the last digit of a number, and then the rows are regenerated there
# (scripts/benchmark_reference.sh). reference.json (the provenance: version, revision, working
# directory) is not compared.
# Usage: benchmark_reference_check.sh MRM_FTC SUITE COMMITTED_DIR SCRATCH [REGENERATED_DIR]
#   REGENERATED_DIR: rows already regenerated (the red test reuses them); otherwise made in SCRATCH.
set -uo pipefail
cli=$1 suite=$2 committed=$3 scratch=$4 regenerated=${5:-}
fail() { echo "FAIL: $*"; exit 1; }
if [ -z "$regenerated" ]; then
  rm -rf "$scratch" && mkdir -p "$scratch"
  regenerated="$scratch/regenerated"
  "$cli" benchmark --reference --suite "$suite" --out "$regenerated" --workers 2 > "$scratch/run.log" 2>&1 \
    || fail "mrm-ftc benchmark --reference: $(cat "$scratch/run.log")"
fi
a=$(cd "$committed" && ls *.csv 2>/dev/null | sort)
b=$(cd "$regenerated" && ls *.csv | sort)
[ "$a" = "$b" ] || fail "the committed reference rows of suite $suite are other files than it makes now: committed [$a], now [$b]; regenerate them: scripts/benchmark_reference.sh BUILD_DIR"
status=0
for f in $b; do
  if ! cmp -s "$committed/$f" "$regenerated/$f"; then
    line=$(cmp "$committed/$f" "$regenerated/$f" 2>&1 | sed 's/.*line //')
    echo "FAIL: $committed/$f differs from the rows the code makes now (first at line $line); regenerate them: scripts/benchmark_reference.sh BUILD_DIR"
    status=1
  fi
done
# The ci suite's entries are the standard suite's first episodes: its committed rows must be the
# first lines of the standard suite's (which CI does not rerun), so the two cannot drift apart.
standard="$committed/../standard"
if [ "$suite" = ci ] && [ -d "$standard" ]; then
  for f in $b; do
    n=$(wc -l < "$committed/$f")
    if ! cmp -s "$committed/$f" <(head -n "$n" "$standard/$f"); then
      echo "FAIL: $committed/$f is not the first $n lines of $standard/$f (the standard suite's rows are stale; regenerate them: scripts/benchmark_reference.sh BUILD_DIR)"
      status=1
    fi
  done
fi
[ "$status" -eq 0 ] && echo "the committed reference rows of suite $suite are the rows the code makes now ($(echo $b | wc -w) files, bitwise)"
exit $status
