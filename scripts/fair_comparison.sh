#!/usr/bin/env bash
# The fair comparison (docs/fair_comparison.md), reproduced by one command:
#   scripts/fair_comparison.sh [OUT] [--workers N] [--note TEXT]
# tunes every controller of scenarios/fair_comparison/tuning.yaml with the same budget, runs the
# held-out campaigns (mrm-ftc tune does both, into OUT, default out/fair_comparison), does the same
# for the two objectives together (tuning_pareto.yaml, into OUT_pareto: NSGA-II, each front's
# points held out), then writes docs/fair_comparison.md and docs/figures/fair_comparison/ from both. Uses build/mrm-ftc unless
# $MRM_FTC names another binary; the report script needs /usr/bin/python3 (or a python3) with matplotlib.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=out/fair_comparison
workers=()
note=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --workers) workers=(--workers "$2"); shift 2 ;;
    --note) note=$2; shift 2 ;;
    -*) echo "usage: $0 [OUT] [--workers N] [--note TEXT]" >&2; exit 64 ;;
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
"$cli" tune "$here/scenarios/fair_comparison/tuning.yaml" --out "$out" "${workers[@]}"
"$cli" tune "$here/scenarios/fair_comparison/tuning_pareto.yaml" --out "${out}_pareto" "${workers[@]}"
"$python" "$here/scripts/fair_comparison_report.py" "$out" "$here/docs/fair_comparison.md" \
  "$here/docs/figures/fair_comparison" "$note" --pareto "${out}_pareto"
echo "wrote $here/docs/fair_comparison.md and $here/docs/figures/fair_comparison/"
