#!/usr/bin/env bash
# A MuJoCo-plant episode's cost against our plant's (docs/performance.md, "The MuJoCo plant"):
# the wall time of one simulate run (summary.json's wall_time_s: the loop, no loading), the best
# of REPEATS runs, for
#   mrm3_viscous, 2 s at 10 kHz, nn_itsmc: ours (tests/fixtures/campaign_base.yaml) and MuJoCo
#     (tests/fixtures/mujoco/campaign_base.yaml: the same arm exported, same motors; RK4, no contacts)
#   UR5, 8 s at 10 kHz, nn_itsmc: MuJoCo with contacts (scenarios/contact/ur5_table_contact.yaml)
#     and ours on the same reference (that file with robot: ur5 instead of plant:; rotor coupling).
# Usage: mujoco_plant_cost.sh [BUILD_DIR] [--record DOC]   (REPEATS=3 by default)
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
record=""
[[ ${2:-} == --record ]] && record=${3:?}
cli="$build/mrm-ftc"
repeats=${REPEATS:-3}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

# The UR5 table scenario on our plant: the same reference and controller, robot: ur5.
{ echo "robot: ur5"; sed -n '/^simulation:/,$p' "$here/scenarios/contact/ur5_table_contact.yaml"; } > "$scratch/ur5_ours.yaml"

best() {  # best SCENARIO: the smallest wall_time_s of REPEATS runs
  local b=""
  for ((r = 0; r < repeats; r++)); do
    "$cli" simulate "$1" --out "$scratch/out" > /dev/null
    w=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['wall_time_s'])" "$scratch/out/summary.json")
    b=$(python3 -c "import sys; a=sys.argv[1]; w=float(sys.argv[2]); print(w if a == '' else min(float(a), w))" "$b" "$w")
  done
  echo "$b"
}
report="$scratch/report.txt"
{
  ours=$(best "$here/tests/fixtures/campaign_base.yaml")
  mj=$(best "$here/tests/fixtures/mujoco/campaign_base.yaml")
  printf "mrm3_viscous, 2 s at 10 kHz (20000 periods), nn_itsmc, best of %d:\n" "$repeats"
  printf "  our plant     %.3f s  (%.1f us per period)\n" "$ours" "$(python3 -c "print($ours/20000*1e6)")"
  printf "  MuJoCo plant  %.3f s  (%.1f us per period, %.2f x ours)\n" "$mj" "$(python3 -c "print($mj/20000*1e6)")" \
    "$(python3 -c "print($mj/$ours)")"
  ours=$(best "$scratch/ur5_ours.yaml")
  mj=$(best "$here/scenarios/contact/ur5_table_contact.yaml")
  printf "UR5, 8 s at 10 kHz (80000 periods), nn_itsmc, the table scenario's reference, best of %d:\n" "$repeats"
  printf "  our plant (no table, rotor coupling)  %.3f s  (%.1f us per period)\n" "$ours" "$(python3 -c "print($ours/80000*1e6)")"
  printf "  MuJoCo plant (capsules, table contact) %.3f s  (%.1f us per period, %.2f x ours)\n" "$mj" \
    "$(python3 -c "print($mj/80000*1e6)")" "$(python3 -c "print($mj/$ours)")"
} > "$report"
cat "$report"
[[ -z $record ]] || /usr/bin/python3 "$here/bench/record_block.py" "$record" mujoco_plant_cost.sh "$report" bench/mujoco_plant_cost.sh
