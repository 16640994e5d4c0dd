#!/usr/bin/env bash
# The fair comparison (docs/fair_comparison.md), reproduced by one command:
#   scripts/fair_comparison.sh [OUT] [--workers N] [--note TEXT] [--short] [--reuse]
# tunes every controller of scenarios/fair_comparison/tuning.yaml with the same budget, runs the
# held-out campaigns (mrm-ftc tune does both, into OUT, default out/fair_comparison), does the same
# for the two objectives together (tuning_pareto.yaml, into OUT_pareto: NSGA-II, each front's
# points held out), searches beyond the bound each tuned gain that sits at one (scripts/bound_scan.py,
# into OUT_bounds), then writes docs/fair_comparison.md and docs/figures/fair_comparison/ from all
# three. It runs in the source directory (the outputs' provenance names the files relative to it).
# --reuse: skip the two tunings and use OUT and OUT_pareto as an earlier run of this script left
# them (the bound scans and the page are redone). Uses build/mrm-ftc unless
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
reuse=0
while [[ $# -gt 0 ]]; do
  case $1 in
    --workers) workers=(--workers "$2"); shift 2 ;;
    --note) note=$2; shift 2 ;;
    --short) short=1; shift ;;
    --reuse) reuse=1; shift ;;
    -*) echo "usage: $0 [OUT] [--workers N] [--note TEXT] [--short] [--reuse]" >&2; exit 64 ;;
    *) out=$1; shift ;;
  esac
done
cli=$(realpath -m "${MRM_FTC:-$here/build/mrm-ftc}")
[[ -x $cli ]] || { echo "$0: no mrm-ftc at $cli (build it, or set MRM_FTC)" >&2; exit 64; }
out=$(realpath -m "$out")
cd "$here"
python=""
for p in /usr/bin/python3 "$(command -v python3 || true)"; do
  [[ -n $p && -x $p ]] && "$p" -c 'import matplotlib, yaml' 2>/dev/null && { python=$p; break; }
done
[[ -n $python ]] || { echo "$0: no python3 with matplotlib and PyYAML for the report (Debian: python3-matplotlib python3-yaml)" >&2; exit 64; }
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
scan_args=(60)            # evaluations per scan, every gain at a bound
[[ $short -eq 1 ]] && scan_args=(20 2)  # the short run: 20 evaluations, at most 2 gains
if [[ $reuse -eq 0 ]]; then
  "$cli" tune "$files/tuning.yaml" --out "$out" "${workers[@]}"
  "$cli" tune "$files/tuning_pareto.yaml" --out "${out}_pareto" "${workers[@]}"
else
  for d in "$out" "${out}_pareto"; do
    [[ -f $d/tuning.json ]] || { echo "$0: --reuse: no earlier run in $d (no tuning.json)" >&2; exit 64; }
  done
fi
scans=$("$python" "$here/scripts/bound_scan.py" plan "$out" "$files/tuning.yaml" "${out}_bounds" "${scan_args[@]}")
for scan in $scans; do
  "$cli" tune "$scan" --out "${scan%.yaml}" --no-figures "${workers[@]}"
done
"$python" "$here/scripts/fair_comparison_report.py" "$out" "$doc" "$figures" "$note" --pareto "${out}_pareto" \
  --bound-scan "${out}_bounds"
echo "wrote $doc and $figures/"
