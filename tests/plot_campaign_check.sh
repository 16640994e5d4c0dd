#!/usr/bin/env bash
# scripts/plot_campaign.py on a small episode table: every figure in PNG and SVG, the same bytes
# when drawn again (no dates or random ids in the SVGs), and a clear exit 2 for a directory without
# episodes.csv. Skipped (exit 77) without numpy and matplotlib.
set -euo pipefail
src=$1 scratch=$2
python=/usr/bin/python3
[ -x "$python" ] || python=python3
"$python" -c "import numpy, matplotlib" 2>/dev/null || { echo "no python3 with numpy and matplotlib"; exit 77; }
rm -rf "$scratch" && mkdir -p "$scratch"
"$python" "$src/scripts/plot_campaign.py" "$src/tests/fixtures/campaign_out" --figures "$scratch/figures"
for f in rmse_per_joint rmse_total_cdf param_faults_0_joint param_faults_0_at param_parameters_A param_sensors_noise_q; do
  for ext in png svg; do
    [ -s "$scratch/figures/$f.$ext" ] || { echo "missing $f.$ext"; exit 1; }
  done
done
n=$(ls "$scratch/figures" | wc -l)
[ "$n" -eq 12 ] || { echo "expected 12 files, got $n"; exit 1; }
sleep 1  # a date in the files would differ
"$python" "$src/scripts/plot_campaign.py" "$src/tests/fixtures/campaign_out" --figures "$scratch/again"
for f in "$scratch/figures"/*; do
  cmp -s "$f" "$scratch/again/$(basename "$f")" || { echo "drawn twice, $(basename "$f") differs"; exit 1; }
done
mkdir -p "$scratch/empty"
set +e
"$python" "$src/scripts/plot_campaign.py" "$scratch/empty" 2> "$scratch/err.txt"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "expected exit 2 without episodes.csv, got $rc"; exit 1; }
grep -q "episodes.csv: cannot read" "$scratch/err.txt" || { echo "unclear message: $(cat "$scratch/err.txt")"; exit 1; }
echo "plot_campaign: 12 figures, the same bytes when drawn again, bad input exit 2"
