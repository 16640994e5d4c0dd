#!/usr/bin/env bash
# Two builds against MuJoCo in process, in one sitting, alternating (docs/performance.md, "The
# single episode against MuJoCo, from outside"): per round and build, `mujoco_compare --closed-loop
# scenarios/paper_no_fault.yaml` (one closed-loop period of nn_itsmc with its defaults on mrm3
# against MuJoCo's open-loop RK4 step of mrm3_viscous) and `mujoco_compare` (one open-loop RK4 step
# of mrm3_viscous, ours against MuJoCo's), REPS repetitions each (ours and MuJoCo alternating
# inside the program), the load beside each line; then the medians over the rounds and
# MuJoCo/ours (issue 23, item 5: goals >= 2 for the closed loop, >= 4 for the open-loop step).
# Usage: bench/mujoco_compare_builds.sh OLD_BUILD NEW_BUILD [ROUNDS [--record DOC]]
#   (REPS=7 by default; OLD_BUILD may be - for the new build alone; RECORD_LABEL=TEXT records into
#   the block "mujoco_compare_builds.sh TEXT", beside an earlier one)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
old=$1 new=$2
rounds=${3:-3}
record=""
[[ ${4:-} == --record ]] && record=${5:?}
reps=${REPS:-7}
builds=(old new)
[[ $old == - ]] && builds=(new)
for side in "${builds[@]}"; do
  b=${!side}
  [[ -x $b/bench/mujoco_compare ]] || { echo "$0: $b has no bench/mujoco_compare" >&2; exit 64; }
done
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
report="$scratch/report.txt"
{
  echo "mujoco_compare_builds.sh: $rounds rounds, --reps $reps, medians in ns (MuJoCo: open-loop RK4 step of mrm3_viscous)"
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; tree at commit $(git -C "$here" rev-parse --short HEAD)"
  for side in "${builds[@]}"; do echo "  $side: ${!side}"; done
  for ((r = 1; r <= rounds; r++)); do
    for side in "${builds[@]}"; do
      b=${!side}
      load=$(cut -d' ' -f1 /proc/loadavg)
      cl=$(cd "$here" && "$b/bench/mujoco_compare" --closed-loop scenarios/paper_no_fault.yaml --reps "$reps" |
        sed -n 's/^one closed-loop period.*: ours \([0-9]*\) ns .*MuJoCo open-loop RK4 step ([^)]*) \([0-9]*\) ns .*/\1 \2/p')
      ol=$(cd "$here" && "$b/bench/mujoco_compare" --reps "$reps" |
        sed -n 's/^one RK4 step.*: ours \([0-9]*\) ns .*MuJoCo \([0-9]*\) ns .*/\1 \2/p')
      read -r co cm <<< "$cl"
      read -r oo om <<< "$ol"
      /usr/bin/python3 -c 'import sys
r, side, co, cm, oo, om, load = sys.argv[1:]; co, cm, oo, om = map(float, (co, cm, oo, om))
print(f"round {r} {side}: closed loop ours {co:.0f} MuJoCo {cm:.0f} MuJoCo/ours {cm / co:.3f}; "
      f"open-loop step ours {oo:.0f} MuJoCo {om:.0f} MuJoCo/ours {om / oo:.3f}; load {load}")' \
        "$r" "$side" "$co" "$cm" "$oo" "$om" "$load"
    done
  done | tee "$scratch/rounds"
  /usr/bin/python3 - "$scratch/rounds" "${builds[@]}" << 'PY'
import re, statistics, sys
rows = [re.match(r"round \d+ (\w+): closed loop ours (\d+) MuJoCo (\d+) MuJoCo/ours ([\d.]+); open-loop step ours (\d+) "
                 r"MuJoCo (\d+) MuJoCo/ours ([\d.]+); load ([\d.]+)", l).groups() for l in open(sys.argv[1])]
for side in sys.argv[2:]:
    sel = [r for r in rows if r[0] == side]
    med = lambda k: statistics.median(float(r[k]) for r in sel)
    rng = lambda k: f"[{min(float(r[k]) for r in sel):.3f}..{max(float(r[k]) for r in sel):.3f}]"
    loads = [float(r[7]) for r in sel]
    print(f"{side}: closed loop ours {med(1):.0f} ns, MuJoCo {med(2):.0f} ns, MuJoCo/ours median {med(3):.3f} {rng(3)} "
          f"(goal 2); open-loop step ours {med(4):.0f} ns, MuJoCo {med(5):.0f} ns, MuJoCo/ours median {med(6):.3f} "
          f"{rng(6)} (goal 4); load {min(loads):.2f}..{max(loads):.2f}")
PY
} | tee "$report"
[[ -z $record ]] || /usr/bin/python3 "$here/bench/record_block.py" "$record" "mujoco_compare_builds.sh${RECORD_LABEL:+ $RECORD_LABEL}" "$report" \
  bench/mujoco_compare_builds.sh
