#!/usr/bin/env bash
# The end of scripts/quickstart.sh: make `mrm-ftc` callable and say where to look.
#   scripts/quickstart_done.sh BUILD_DIR OUT_DIR
# `mrm-ftc` goes on PATH as a link in ~/.local/bin when that directory is on PATH (an existing
# ~/.local/bin/mrm-ftc that is not such a link is left alone); otherwise the exact path is printed.
set -euo pipefail
[[ $# -eq 2 ]] || { echo "usage: $0 BUILD_DIR OUT_DIR" >&2; exit 64; }
cli=$(cd "$1" && pwd)/mrm-ftc
out=$2
[[ -x $cli ]] || { echo "$0: no mrm-ftc at $cli" >&2; exit 64; }

bin="${HOME:-}/.local/bin"
on_path=0
case ":$PATH:" in *":$bin:"*) on_path=1 ;; esac
if [[ $on_path -eq 1 && ( ! -e $bin/mrm-ftc || -L $bin/mrm-ftc ) ]]; then
  ln -sfn "$cli" "$bin/mrm-ftc"
  call="mrm-ftc"
  where="mrm-ftc is on your PATH: $bin/mrm-ftc -> $cli"
else
  call="$cli"
  why="~/.local/bin is not on PATH"
  [[ $on_path -eq 1 ]] && why="$bin/mrm-ftc exists and is not a link made here"
  where="mrm-ftc is $cli ($why; to call it as mrm-ftc: export PATH=\"$(dirname "$cli"):\$PATH\")"
fi

cat <<TEXT

Done. Where to look:
  $out/table1.md           Table 1: our RMSE beside the paper's
  $out/fig2_*.png ... fig7_*.png   Figures 2-7 (docs/reproduction.md: what they show, which claims hold)

Faults that matter: the paper's faults as Eq. 2 writes them barely act on this arm (docs/reproduction.md,
claim 4). The physical reading, where joint 2 loses 35 % of its torque and its limits drop to +-0.3 N m:
  $out/fig6_errors_fault_physical.png, fig7_inputs_fault_physical.png
  $call simulate scenarios/paper_fault_physical.yaml --out out/fault_physical
Many random faults (loss of effectiveness on a random joint at a random time), every controller paired:
  $call campaign tests/fixtures/campaigns/fault_robustness.yaml --out out/robustness   (docs/campaigns.md)
Every controller tuned with one budget and judged per fault class (no fault, loss of effectiveness, additive):
  docs/fair_comparison.md   ($call tune scenarios/fair_comparison/tuning.yaml --out out/tuning)

$where
TEXT
