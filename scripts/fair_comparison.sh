#!/usr/bin/env bash
# The fair comparison (docs/fair_comparison.md), reproduced by one command:
#   scripts/fair_comparison.sh [OUT] [--workers N] [--note TEXT] [--short]
# tunes every controller of scenarios/fair_comparison/tuning.yaml with the same budget, runs the
# held-out campaigns (mrm-ftc tune does both, into OUT, default out/fair_comparison), does the same
# for the two objectives together (tuning_pareto.yaml, into OUT_pareto: NSGA-II, each front's
# points held out), then writes docs/fair_comparison.md and docs/figures/fair_comparison/ from both. Uses build/mrm-ftc unless
# $MRM_FTC names another binary; the report script needs /usr/bin/python3 (or a python3) with matplotlib.
# --short (CI's check of this script, ctest fair_comparison_short): the same files with a budget of
# 40 evaluations and 2 front points held out, the page written to OUT/fair_comparison.md, never
# to docs/.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=out/fair_comparison
workers=()
note=""
short=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --workers) workers=(--workers "$2"); shift 2 ;;
    --note) note=$2; shift 2 ;;
    --short) short=1; shift ;;
    -*) echo "usage: $0 [OUT] [--workers N] [--note TEXT] [--short]" >&2; exit 64 ;;
    *) out=$1; shift ;;
  esac
done
cli=${MRM_FTC:-$here/build/mrm-ftc}
[[ -x $cli ]] || { echo "$0: no mrm-ftc at $cli (build it, or set MRM_FTC)" >&2; exit 64; }
python=""
for p in /usr/bin/python3 "$(command -v python3 || true)"; do
  [[ -n $p && -x $p ]] && "$p" -c 'import matplotlib' 2>/dev/null && { python=$p; break; }
done
[[ -n $python ]] || { echo "$0: no python3 with matplotlib for the report (Debian: python3-matplotlib)" >&2; exit 64; }
files=$here/scenarios/fair_comparison
doc=$here/docs/fair_comparison.md
figures=$here/docs/figures/fair_comparison
if [[ $short -eq 1 ]]; then
  # the shipped files with the budget and the held-out front cut, the campaigns they name absolute
  mkdir -p "$out.files"
  for f in tuning.yaml tuning_pareto.yaml; do
    sed -E -e 's/^budget: [0-9]+/budget: 40/' -e 's/^held_out_front: [0-9]+/held_out_front: 2/' \
      -e "s#: ([a-z_]+\.yaml)\$#: $files/\1#" "$files/$f" > "$out.files/$f"
  done
  files=$out.files
  doc=$out.files/fair_comparison.md
  figures=$out.files/figures
fi
"$cli" tune "$files/tuning.yaml" --out "$out" "${workers[@]}"
"$cli" tune "$files/tuning_pareto.yaml" --out "${out}_pareto" "${workers[@]}"
"$python" "$here/scripts/fair_comparison_report.py" "$out" "$doc" "$figures" "$note" --pareto "${out}_pareto"
echo "wrote $doc and $figures/"
