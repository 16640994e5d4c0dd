#!/usr/bin/env bash
# One closed-loop period of ours against one open-loop step of MuJoCo, measured from outside as a
# user runs them (issue 23, item 5; docs/performance.md, "Closed loop against MuJoCo, from outside"):
# whole `mrm-ftc simulate` runs, 10 s at 10 kHz (100000 periods), pairs alternating, each run's
# CPU time (user + system, getrusage of the child: the whole command, loading included; on a shared
# machine less disturbed than wall time) and its loop's wall time (summary.json's wall_time_s):
#   ours:   scenarios/paper_no_fault.yaml (mrm3 as shipped: rotor coupling, Stribeck friction;
#           nn_itsmc with its engineered defaults on every joint, the paper's reference and
#           disturbance), shortened to 10 s, one trajectory row per 10000 periods;
#   MuJoCo: the open-loop acceptance scenario on the MuJoCo plant (tests/fixtures/mujoco/
#           mrm3_viscous.xml, the export of mrm3_viscous; RK4): the open_loop controller's
#           torques of the acceptance fixture open_loop_viscous.yaml, no reference, no disturbance.
# ratio = MuJoCo's time / ours, per pair, on CPU time and on wall time; the median and [min..max]
# over the pairs, each pair's MuJoCo CPU time per step beside it. That time includes the open-loop
# run's own overhead (the open_loop controller's three expressions, the simulator's loop: about
# 1.7 us), so the machine's fast state (MuJoCo's bare step about 3.5 us in process,
# mujoco_compare) shows here as about 5.2 us; its slow state (about 5.5 us in process) would show
# proportionally at about 8 us (not seen while this script was written): the split is at 6.5 us.
# With two builds, each round runs the pair with the old build then with the new one.
# --open-loop: ours is the same open-loop run as MuJoCo's on our plant of the same arm
# (tests/fixtures/robots/mrm3_viscous.yaml: RK4, the same torques and initial state), so the ratio
# is one open-loop RK4 step against MuJoCo's, both with the same loop and expressions around it
# (issue 23, item 5's second figure); the block is then "closed_loop_vs_mujoco.sh --open-loop".
# Usage: closed_loop_vs_mujoco.sh BUILD [OLD_BUILD] [--open-loop] [--record DOC]   (PAIRS=7 by default;
#   RECORD_LABEL=TEXT records into the block "closed_loop_vs_mujoco.sh[ --open-loop] TEXT", beside an earlier one)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
new=$1
shift
old=""
[[ $# -gt 0 && $1 != --record && $1 != --open-loop ]] && { old=$1; shift; }
open_loop=0
[[ ${1:-} == --open-loop ]] && { open_loop=1; shift; }
record=""
[[ ${1:-} == --record ]] && record=${2:?}
pairs=${PAIRS:-7}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

sed -e 's/^  duration: .*/  duration: 10.0/' -e 's/^  every: .*/  every: 10000/' "$here/scenarios/paper_no_fault.yaml" \
  > "$scratch/ours.yaml"
cp "$here/tests/fixtures/mujoco/mrm3_viscous.xml" "$scratch/"
{
  sed -n '/^plant:/,/^parameters:/p' "$here/tests/fixtures/mujoco/campaign_base.yaml" | sed '$d'
  cat << 'EOF'
simulation: { duration: 10.0, control_period: 1.0e-4, substeps: 1 }
initial_state: { q: [0.1, -0.2, 0.3], dq: [0.0, 0.0, 0.0] }
controller:
  type: open_loop
  torque: ["0.05*sin(3*t)", "0.08*sin(2*t+1.5708)", "0.03*sin(5*t+0.5)"]
output: { every: 10000 }
EOF
} > "$scratch/mujoco.yaml"
if [[ $open_loop -eq 1 ]]; then  # ours: the same open-loop run on our plant of mrm3_viscous
  sed -e '/^plant:/,/^simulation:/{/^simulation:/!d}' "$scratch/mujoco.yaml" > "$scratch/ours.yaml"
  sed -i "1i robot: $here/tests/fixtures/robots/mrm3_viscous.yaml" "$scratch/ours.yaml"
fi

run() {  # BUILD SCENARIO: "cpu_s wall_s" of one simulate run
  /usr/bin/python3 -c 'import resource, subprocess, sys
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, check=True)
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print(r.ru_utime + r.ru_stime, end=" ")' "$1/mrm-ftc" simulate "$2" --out "$scratch/out"
  /usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["wall_time_s"])' "$scratch/out/summary.json"
  rm -rf "$scratch/out"
}
builds=(new)
[[ -n $old ]] && builds=(old new)
report="$scratch/report.txt"
{
  if [[ $open_loop -eq 1 ]]; then
    echo "closed_loop_vs_mujoco.sh --open-loop: $pairs pairs of 10 s runs (100000 steps), ratio = MuJoCo's open-loop time / ours (the same open-loop run on mrm3_viscous)"
  else
    echo "closed_loop_vs_mujoco.sh: $pairs pairs of 10 s runs (100000 periods), ratio = MuJoCo's open-loop time / our closed loop's"
  fi
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; this script's tree at commit $(git -C "$(dirname "$0")" rev-parse --short HEAD 2> /dev/null || echo unknown)"
  for side in "${builds[@]}"; do
    b=${!side}
    echo "  $side: $b ($("$b/mrm-ftc" --version 2> /dev/null | head -1))"
  done
  for ((r = 1; r <= pairs; r++)); do
    for side in "${builds[@]}"; do
      b=${!side}
      read -r mj_cpu mj_wall < <(run "$b" "$scratch/mujoco.yaml")
      read -r ours_cpu ours_wall < <(run "$b" "$scratch/ours.yaml")
      /usr/bin/python3 -c 'import sys
r, side, mc, mw, oc, ow, load = sys.argv[1:]; mc, mw, oc, ow = map(float, (mc, mw, oc, ow))
print(f"pair {r} {side}: CPU ours {oc / 1e5 * 1e9:.0f} ns per period, MuJoCo {mc / 1e5 * 1e9:.0f} ns per step, ratio {mc / oc:.3f};"
      f" wall ratio {mw / ow:.3f}; load {load}")' \
        "$r" "$side" "$mj_cpu" "$mj_wall" "$ours_cpu" "$ours_wall" "$(cut -d' ' -f1 /proc/loadavg)"
    done
  done | tee "$scratch/pairs"
  /usr/bin/python3 - "$scratch/pairs" "${builds[@]}" << 'PY'
import re, statistics, sys
rows = [re.match(r"pair \d+ (\w+): CPU ours (\d+) ns .* MuJoCo (\d+) ns .* ratio ([\d.]+); wall ratio ([\d.]+); load ([\d.]+)",
                 l).groups() for l in open(sys.argv[1])]
for side in sys.argv[2:]:
    mine = [r for r in rows if r[0] == side]
    for state, keep in (("all", lambda mj: True), ("fast state (MuJoCo < 6500 ns)", lambda mj: mj < 6500),
                        ("slow state (MuJoCo >= 6500 ns)", lambda mj: mj >= 6500)):
        sel = [r for r in mine if keep(int(r[2]))]
        if not sel:
            continue
        cpu = [float(r[3]) for r in sel]
        wall = [float(r[4]) for r in sel]
        ours = [int(r[1]) for r in sel]
        loads = [float(r[5]) for r in sel]
        print(f"{side}, {state}: {len(sel)} pairs, CPU ratio median {statistics.median(cpu):.3f} "
              f"[{min(cpu):.3f}..{max(cpu):.3f}], wall ratio median {statistics.median(wall):.3f} "
              f"[{min(wall):.3f}..{max(wall):.3f}], ours median {statistics.median(ours):.0f} ns CPU per period, "
              f"load {min(loads):.2f}..{max(loads):.2f}")
PY
} | tee "$report"
label=closed_loop_vs_mujoco.sh
[[ $open_loop -eq 1 ]] && label="closed_loop_vs_mujoco.sh --open-loop"
label="$label${RECORD_LABEL:+ $RECORD_LABEL}"
[[ -z $record ]] || /usr/bin/python3 "$here/bench/record_block.py" "$record" "$label" "$report" \
  bench/closed_loop_vs_mujoco.sh
