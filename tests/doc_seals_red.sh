#!/usr/bin/env bash
# ctest doc_seals_red: scripts/doc_seal.py must fail on a copy of the docs with generated text
# edited by hand: a digit of a measurement block, of a fragment, of a doc written whole, and a
# removed seal. Each edit alone must turn the check red; the unedited copy must pass.
#   doc_seals_red.sh SOURCE_DIR SCRATCH
set -euo pipefail
src=$1
scratch=$2
python=/usr/bin/python3
check() { "$python" "$src/scripts/doc_seal.py" check --root "$scratch/tree"; }
fresh() {
  rm -rf "$scratch/tree"
  mkdir -p "$scratch/tree/docs/figures"
  cp "$src/README.md" "$scratch/tree/"
  cp "$src"/docs/*.md "$scratch/tree/docs/"
  cp "$src/docs/figures/sources.yaml" "$scratch/tree/docs/figures/"
}
# edit FILE PATTERN: changes the first digit after the first line matching PATTERN's marker
edit() {
  "$python" - "$scratch/tree/$1" "$2" <<'PY'
import re, sys
path, marker = sys.argv[1:]
text = open(path, encoding="utf-8").read()
at = text.index(marker) + len(marker)
m = re.compile(r"[0-8]").search(text, at)
open(path, "w", encoding="utf-8").write(text[:m.start()] + str(int(m.group()) + 1) + text[m.end():])
PY
}
fresh
check > "$scratch/clean.txt" || { cat "$scratch/clean.txt"; echo "FAIL: the unedited copy does not pass"; exit 1; }
fails=0
expect_red() {
  if check > "$scratch/out.txt"; then echo "FAIL: $1 was not caught"; fails=1
  else grep -q "FAIL" "$scratch/out.txt" && echo "red as it must be: $1 ($(grep -m1 FAIL "$scratch/out.txt"))"; fi
}
fresh; edit docs/performance.md "<!-- begin compare_builds.sh -->"; expect_red "a measurement block's digit"
fresh; edit docs/campaigns.md "<!-- generated: campaign_example"; expect_red "a fragment's digit"
fresh; edit docs/fair_comparison.md "## "; expect_red "a digit of a doc written whole"
fresh; sed -i -E '0,/<!-- end python_controller_cost.py sha256=[0-9a-f]+ -->/s//<!-- end python_controller_cost.py -->/' \
  "$scratch/tree/docs/python.md"; expect_red "a removed seal"
exit $fails
