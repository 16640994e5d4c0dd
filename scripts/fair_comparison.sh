#!/usr/bin/env bash
# The fair comparison (docs/fair_comparison.md), reproduced by one command:
#   scripts/fair_comparison.sh [OUT] [--workers N] [--note TEXT]
# tunes every controller of scenarios/fair_comparison/tuning.yaml with the same budget, runs the
# held-out campaigns (mrm-ftc tune does both, into OUT, default out/fair_comparison), then writes
# docs/fair_comparison.md and docs/figures/fair_comparison/ from OUT. Uses build/mrm-ftc unless
# $MRM_FTC names another binary; the report script needs only /usr/bin/python3 (or python3).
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
python=/usr/bin/python3
[[ -x $python ]] || python=$(command -v python3 || true)
[[ -n $python ]] || { echo "$0: no python3 found for the report" >&2; exit 64; }
"$cli" tune "$here/scenarios/fair_comparison/tuning.yaml" --out "$out" "${workers[@]}"
"$python" "$here/scripts/fair_comparison_report.py" "$out" "$here/docs/fair_comparison.md" \
  "$here/docs/figures/fair_comparison" "$note"
echo "wrote $here/docs/fair_comparison.md and $here/docs/figures/fair_comparison/"
