#!/usr/bin/env bash
# ctest doc_study_red: scripts/doc_figures.py's study check must pass on a copy of the tree with
# the files docs/fair_comparison.md was made from, and fail when one of them is edited (a range of
# tuning.yaml), is gone (the arm), or when the page no longer names them.
#   doc_study_red.sh SOURCE_DIR SCRATCH
set -euo pipefail
src=$1
scratch=$2
python=/usr/bin/python3
fresh() {
  rm -rf "$scratch/tree"
  mkdir -p "$scratch/tree/docs/figures" "$scratch/tree/scenarios" "$scratch/tree/models"
  cp "$src/docs/fair_comparison.md" "$scratch/tree/docs/"
  cp "$src/docs/figures/sources.yaml" "$scratch/tree/docs/figures/"
  cp -r "$src/scenarios/fair_comparison" "$scratch/tree/scenarios/"
  cp "$src/models/mrm3.yaml" "$scratch/tree/models/"
}
check() {
  "$python" - "$src/scripts" "$scratch/tree" <<'PY'
import os, sys
sys.path.insert(0, sys.argv[1])
import doc_figures
doc_figures.HERE = sys.argv[2]
doc_figures.FIGURES = os.path.join(sys.argv[2], "docs", "figures")
problems = doc_figures.study_problems(doc_figures.load_sources())
for p in problems:
    print(f"FAIL {p}")
sys.exit(1 if problems else 0)
PY
}
fresh
check || { echo "FAIL: the unedited copy does not pass"; exit 1; }
fails=0
expect_red() {
  if check > "$scratch/out.txt"; then echo "FAIL: $1 was not caught"; fails=1
  elif grep -q "$2" "$scratch/out.txt"; then echo "red as it must be: $1 ($(head -1 "$scratch/out.txt"))"
  else echo "FAIL: $1 gave another problem: $(cat "$scratch/out.txt")"; fails=1; fi
}
fresh; sed -i -E '0,/psi: \{ range: \[1, 1000\]/s//psi: { range: [1, 2000]/' "$scratch/tree/scenarios/fair_comparison/tuning.yaml"
expect_red "a range of tuning.yaml edited" "scenarios/fair_comparison/tuning.yaml"
fresh; rm "$scratch/tree/models/mrm3.yaml"; expect_red "the arm gone" "models/mrm3.yaml .* gone"
fresh; sed -i '/^- \*\*Made from\*\*/d' "$scratch/tree/docs/fair_comparison.md"
expect_red "the Made from line removed" "does not name the files"
exit $fails
