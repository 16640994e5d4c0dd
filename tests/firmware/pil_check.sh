#!/usr/bin/env bash
# A 1 s processor-in-the-loop episode of the paper's fault scenario on mrm3, one emulated
# processor per joint: on the Cortex-M7 (double) the closed loop equals the host's exactly; on
# the Cortex-M4F (float) it stays within 1e-5 rad of it; both write trajectory.csv, summary.json
# and pil.json. With a computation delay and lost frames the run still completes and the report
# counts the lost frames.
source "$(dirname "$0")/common.sh"
paper_fault 1.0 "$scratch/pf.yaml"
"$cli" pil "$scratch/pf.yaml" --out "$scratch/m7" --target m7 > /dev/null || fail "pil m7"
for f in trajectory.csv summary.json pil.json; do [[ -f $scratch/m7/$f ]] || fail "m7: no $f"; done
json "$scratch/m7/pil.json" "all(x['q_difference_max_abs_rad'] == 0.0 for x in j['joints'])" | grep -q True ||
  fail "m7: the closed loop differs from the host's: $(json "$scratch/m7/pil.json" "[x['q_difference_max_abs_rad'] for x in j['joints']]")"
"$cli" pil "$scratch/pf.yaml" --out "$scratch/m4f" --target m4f > /dev/null || fail "pil m4f"
json "$scratch/m4f/pil.json" "all(0.0 < x['q_difference_max_abs_rad'] < 1e-5 for x in j['joints'])" | grep -q True ||
  fail "m4f: |q - q_host| $(json "$scratch/m4f/pil.json" "[x['q_difference_max_abs_rad'] for x in j['joints']]")"
"$cli" pil "$scratch/pf.yaml" --out "$scratch/faulty_link" --target m4f --delay-periods 1 --lost-frames 0.05 > /dev/null ||
  fail "pil with delay and lost frames"
lost=$(json "$scratch/faulty_link/pil.json" "sum(x['lost_frames'] for x in j['joints'])")
[[ $lost -gt 1000 && $lost -lt 2000 ]] || fail "lost frames: $lost of 30000 at 5 %"
[[ $status -eq 0 ]] && echo "pil_check: m7 equal to the host, m4f within 1e-5 rad, delay and $lost lost frames run"
exit $status
