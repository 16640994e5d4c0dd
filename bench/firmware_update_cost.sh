#!/usr/bin/env bash
# Instructions per mrm_jc_update of two firmware builds on the same traces (docs/performance.md,
# "The single episode against MuJoCo, from outside": the firmware's straight update path):
#   bench/firmware_update_cost.sh OLD_FIRMWARE_DIR NEW_FIRMWARE_DIR [--record DOC [--label LABEL]]
# Records `simulate --record-signals` of scenarios/paper_no_fault.yaml cut to 0.2 s (the
# `scripts/embedded_figures.sh --short` trace) once per controller with $MRM_FTC (default
# build/mrm-ftc), then replays every joint's trace through both builds' Cortex-M7 and Cortex-M4F
# images, old then new per joint (QEMU's instruction count: exact, not load-dependent; the load is
# given anyway). Prints mean and max per update over the three joints, the new/old ratio of the
# means, and whether each replay agreed with the host bit for bit (M7) or how far (M4F, float).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
old=${1:?usage: $0 OLD_FIRMWARE_DIR NEW_FIRMWARE_DIR [--record DOC]}
new=${2:?usage: $0 OLD_FIRMWARE_DIR NEW_FIRMWARE_DIR [--record DOC]}
shift 2
record=""
label=firmware_update_cost.sh  # the block's label in DOC (another one to keep two comparisons)
[[ ${1:-} == --record ]] && { record=${2:?}; shift 2; }
[[ ${1:-} == --label ]] && label="firmware_update_cost.sh ${2:?}"
cli=${MRM_FTC:-$here/build/mrm-ftc}
for d in "$old" "$new"; do
  [[ -f $d/mrm_joint_m7.elf && -f $d/mrm_joint_m4f.elf ]] || { echo "$0: no firmware images in $d" >&2; exit 64; }
done
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
sed "s/^  duration: .*/  duration: 0.2/" "$here/scenarios/paper_no_fault.yaml" > "$scratch/trace.yaml"
report="$scratch/report.txt"
{
  echo "firmware_update_cost.sh: instructions per mrm_jc_update (QEMU -icount), paper_no_fault cut to 0.2 s, 3 joints"
  echo "  old: $old ($(arm-none-eabi-objcopy -O binary "$old/mrm_joint_m7.elf" /dev/stdout | sha256sum | cut -c1-16) m7)"
  echo "  new: $new ($(arm-none-eabi-objcopy -O binary "$new/mrm_joint_m7.elf" /dev/stdout | sha256sum | cut -c1-16) m7)"
  echo "  host: $cli ($("$cli" --version | head -1)); tree at commit $(git -C "$here" rev-parse --short HEAD)"
  for c in nn_itsmc pid_smc nftsmc pd_jtf; do
    "$cli" simulate "$scratch/trace.yaml" --out "$scratch/sim_$c" --controller "$c" --record-signals > /dev/null
    for t in m7 m4f; do
      for side in old new; do
        d=${!side}
        means=() maxes=() agree=()
        for j in 1 2 3; do
          line=$(MRM_FIRMWARE_DIR=$d "$cli" replay "$scratch/sim_$c/signals/joint_$j.bin" --out "$scratch/r" \
            --target "$t" --every 100 | head -1)
          rm -rf "$scratch/r"
          means+=("$(sed -n 's/.*, \([0-9]*\) instructions per update.*/\1/p' <<< "$line")")
          maxes+=("$(sed -n 's/.*instructions per update (max \([0-9]*\)).*/\1/p' <<< "$line")")
          agree+=("$(sed -n 's/.*updates, \([0-9]*\) bitwise equal.*max |u - u_host| \([^ ]*\) N m.*/\1 bitwise, max |du| \2 N m/p' <<< "$line")")
        done
        echo "$c $t $side: mean ${means[*]} max ${maxes[*]}; ${agree[0]}; load $(cut -d' ' -f1 /proc/loadavg)"
      done
    done
  done | tee "$scratch/rows"
  /usr/bin/python3 - "$scratch/rows" << 'PY'
import re, sys
rows = {}
for l in open(sys.argv[1]):
    c, t, side, m, x = re.match(r"(\w+) (\w+) (\w+): mean ([\d ]+) max ([\d ]+);", l).groups()
    rows[(c, t, side)] = ([int(v) for v in m.split()], [int(v) for v in x.split()])
for (c, t, side), (m, x) in rows.items():
    if side != "new":
        continue
    om = rows[(c, t, "old")][0]
    mean_new, mean_old = sum(m) / len(m), sum(om) / len(om)
    print(f"{c} {t}: old mean {mean_old:.0f} (max {max(rows[(c, t, 'old')][1])}), new mean {mean_new:.0f} "
          f"(max {max(x)}), new/old {mean_new / mean_old:.3f}")
PY
} | tee "$report"
[[ -z $record ]] || /usr/bin/python3 "$here/bench/record_block.py" "$record" "$label" "$report" \
  bench/firmware_update_cost.sh
