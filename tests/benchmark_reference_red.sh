#!/usr/bin/env bash
# The staleness check turns red: a copy of the committed ci reference rows with one number of one
# row changed (its last digit) must fail benchmark_reference_check.sh against freshly regenerated
# rows, naming the file; the unaltered copy must pass.
# Usage: benchmark_reference_red.sh MRM_FTC SOURCE_DIR SCRATCH
set -uo pipefail
cli=$1 src=$2 scratch=$3
fail() { echo "FAIL: $*"; exit 1; }
here=$(dirname "$0")
rm -rf "$scratch" && mkdir -p "$scratch"
"$cli" benchmark --reference --suite ci --out "$scratch/regenerated" --workers 2 > "$scratch/run.log" 2>&1 \
  || fail "mrm-ftc benchmark --reference: $(cat "$scratch/run.log")"
cp -r "$src/benchmarks/reference/ci" "$scratch/committed"
bash "$here/benchmark_reference_check.sh" "$cli" ci "$scratch/committed" "$scratch" "$scratch/regenerated" \
  > "$scratch/green.log" || fail "the unaltered copy does not pass: $(cat "$scratch/green.log")"
# The 3rd row of incipient_mrm3.csv: its rmse_total field, last digit changed.
python3 - "$scratch/committed/incipient_mrm3.csv" <<'PY'
import csv, io, sys
p = sys.argv[1]
rows = list(csv.reader(open(p, newline="")))
k = rows[0].index("rmse_total")
v = rows[3][k]
rows[3][k] = v[:-1] + ("1" if v[-1] != "1" else "2")
out = io.StringIO()
csv.writer(out, lineterminator="\n").writerows(rows)
open(p, "w").write(out.getvalue())
PY
if bash "$here/benchmark_reference_check.sh" "$cli" ci "$scratch/committed" "$scratch" "$scratch/regenerated" \
  > "$scratch/red.log"; then
  fail "an altered reference row passed the check"
fi
grep -q "incipient_mrm3.csv differs" "$scratch/red.log" || fail "the check did not name the file: $(cat "$scratch/red.log")"
echo "the staleness check fails on an altered row: $(head -1 "$scratch/red.log")"
