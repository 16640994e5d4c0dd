#!/usr/bin/env bash
# ctest fair_comparison_short: scripts/fair_comparison.sh end to end with --short (a budget of 40,
# 2 front points held out): both tunings, the held-out campaigns, the bound scans and the report, into SCRATCH,
# never docs/. The page must have its verdict and a valid seal (scripts/doc_seal.py).
#   fair_comparison_short.sh SOURCE_DIR MRM_FTC SCRATCH
set -euo pipefail
src=$1
cli=$2
scratch=$3
/usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null || exit 77
rm -rf "$scratch"
MRM_FTC=$cli bash "$src/scripts/fair_comparison.sh" "$scratch/out" --short --workers 2
page=$scratch/out.files/fair_comparison.md
grep -q '^\*\*In short' "$page" || { echo "FAIL: $page has no 'In short' verdict"; exit 1; }
grep -q '^### Beyond the bounds' "$page" || { echo "FAIL: $page has no bound scan section"; exit 1; }
grep -q '^- \*\*Made from\*\*: .*`models/mrm3.yaml` [0-9a-f]\{16\}' "$page" ||
  { echo "FAIL: $page does not name the files it was made from"; exit 1; }
/usr/bin/python3 - "$src/scripts" "$page" <<'PY'
import sys
sys.path.insert(0, sys.argv[1])
import doc_seal
if not doc_seal.whole_seal_valid(open(sys.argv[2], encoding="utf-8").read()):
    sys.exit(f"FAIL: {sys.argv[2]} has no valid seal line")
print(f"fair_comparison_short: {sys.argv[2]} written and sealed")
PY
