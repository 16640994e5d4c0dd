#!/usr/bin/env bash
# The joint modules' firmware figures (docs/embedded.md), reproduced by one command:
#   scripts/embedded_figures.sh [OUT] [--short | --reduced] [--no-doc]
# into OUT (default out/embedded):
#   replay/SCENARIO/CONTROLLER/: `simulate --record-signals` of the paper's scenarios (fault and no
#     fault) for each of the four firmware controllers, then every joint's trace replayed through
#     the Cortex-M7 (double) and the Cortex-M4F (float) firmware: agreement with the host and
#     instructions per update (QEMU's instruction count);
#   pil/NAME/: processor-in-the-loop runs (`mrm-ftc pil`): both paper scenarios on both targets,
#     the fault scenario with a computation delay and with lost frames, the 7-joint Panda;
#   sizes/: arm-none-eabi-size of both images; env.txt: the machine's load and the tools' versions.
# then writes docs/embedded.md from OUT (scripts/embedded_report.py; not with --no-doc).
# --short cuts every run to 0.2 s (the same steps, for CI's check of this script: tests/firmware/
# figures_check.sh); a short run never writes docs/embedded.md. --reduced (for a loaded machine):
# the replays of the fault scenario only, the PIL runs of the fault scenario (both targets, the
# delay, 10 % lost frames) and the Panda cut to 2 s; the page says so.
# Uses build/mrm-ftc unless $MRM_FTC names another binary, and its firmware (BUILD/share/mrm/firmware
# unless $MRM_FIRMWARE_DIR). Runs one job at a time (the machine is shared).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=out/embedded
short=0
reduced=0
doc=1
while [[ $# -gt 0 ]]; do
  case $1 in
    --short) short=1; doc=0; shift ;;
    --reduced) reduced=1; shift ;;
    --no-doc) doc=0; shift ;;
    -*) echo "usage: $0 [OUT] [--short | --reduced] [--no-doc]" >&2; exit 64 ;;
    *) out=$1; shift ;;
  esac
done
cli=${MRM_FTC:-$here/build/mrm-ftc}
[[ -x $cli ]] || { echo "$0: no mrm-ftc at $cli (build it, or set MRM_FTC)" >&2; exit 64; }
fw_dir=${MRM_FIRMWARE_DIR:-$(dirname "$cli")/share/mrm/firmware}
[[ -f $fw_dir/mrm_joint_m4f.elf && -f $fw_dir/mrm_joint_m7.elf ]] ||
  { echo "$0: no firmware images in $fw_dir (build with the ARM toolchain: scripts/install_deps.sh)" >&2; exit 64; }
python=/usr/bin/python3
[[ -x $python ]] || python=$(command -v python3 || true)
[[ -n $python ]] || { echo "$0: no python3 found for the report" >&2; exit 64; }
rm -rf "$out"
mkdir -p "$out/scenarios" "$out/sizes"

# The scenarios as shipped, or cut to SECONDS (--short: 0.2 s).
scenario() {  # scenario NAME [SECONDS] -> OUT/scenarios/NAME.yaml
  local src="$here/scenarios/$1.yaml" dst="$out/scenarios/$1.yaml" seconds=${2:-}
  [[ $short -eq 1 ]] && seconds=0.2
  if [[ -n $seconds ]]; then sed "s/^  duration: .*/  duration: $seconds/" "$src" > "$dst"; else cp "$src" "$dst"; fi
  echo "$dst"
}
replay_scenarios="paper_fault paper_no_fault"
[[ $reduced -eq 1 ]] && replay_scenarios="paper_fault"
log() { echo "== $(date -u +%H:%M:%S) $*"; }

{
  echo "date: $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "commit: $(git -C "$here" rev-parse --short HEAD 2> /dev/null || echo unknown)$(git -C "$here" diff --quiet 2> /dev/null || echo ' (with local changes)')"
  echo "short: $short"
  echo "reduced: $reduced"
  echo "nproc: $(nproc)"
  echo "uptime_start: $(uptime)"
  echo "qemu: $(qemu-system-arm --version | head -1)"
  echo "arm_gcc: $(arm-none-eabi-gcc --version | head -1)"
  echo "host_cpu: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ //')"
} > "$out/env.txt"

for t in m4f m7; do
  cp "$fw_dir/mrm_joint_$t.elf.size" "$out/sizes/"
  arm-none-eabi-size -B "$fw_dir/mrm_joint_$t.elf" > "$out/sizes/mrm_joint_$t.berkeley.txt"
  arm-none-eabi-nm -C --size-sort -S "$fw_dir/mrm_joint_$t.elf" > "$out/sizes/mrm_joint_$t.symbols.txt"
  # the loadable bytes, without the ELF's debug paths: their digest names the images measured
  # (docs/embedded.md; ctest doc_figures fails when the build's images are others)
  arm-none-eabi-objcopy -O binary "$fw_dir/mrm_joint_$t.elf" "$out/sizes/mrm_joint_$t.bin"
done

# Replay: every controller, both paper scenarios, every joint, both targets.
for s in $replay_scenarios; do
  yaml=$(scenario "$s")
  for c in nn_itsmc pid_smc nftsmc pd_jtf; do
    d="$out/replay/$s/$c"
    mkdir -p "$out/replay/$s"
    log "simulate $s --controller $c --record-signals"
    "$cli" simulate "$yaml" --out "$d/sim" --controller "$c" --record-signals > "$d.simulate.txt"
    for j in 1 2 3; do
      for t in m7 m4f; do
        log "replay $s $c joint $j on $t"
        "$cli" replay "$d/sim/signals/joint_$j.bin" --out "$d/joint${j}_$t" --target "$t" --every 100 > /dev/null
      done
    done
  done
done

# Processor-in-the-loop.
pil() {  # pil NAME SCENARIO_FILE ARGS...
  local name=$1 yaml=$2
  shift 2
  log "pil $name"
  "$cli" pil "$yaml" --out "$out/pil/$name" "$@" > "$out/pil/$name.txt"
  echo "uptime_after_$name: $(uptime)" >> "$out/env.txt"
}
mkdir -p "$out/pil"
fault=$(scenario paper_fault)
no_fault=$(scenario paper_no_fault)
if [[ $reduced -eq 1 ]]; then panda=$(scenario panda_fault 2.0); else panda=$(scenario panda_fault); fi
pil fault_m4f "$fault" --target m4f
pil fault_m7 "$fault" --target m7
[[ $reduced -eq 1 ]] || pil no_fault_m4f "$no_fault" --target m4f
[[ $reduced -eq 1 ]] || pil no_fault_m7 "$no_fault" --target m7
pil fault_m4f_delay "$fault" --target m4f --delay-periods 1
[[ $reduced -eq 1 ]] || pil fault_m4f_lost1 "$fault" --target m4f --lost-frames 0.01 --seed 1
pil fault_m4f_lost10 "$fault" --target m4f --lost-frames 0.10 --seed 1
[[ $reduced -eq 1 ]] || pil fault_m4f_delay_lost10 "$fault" --target m4f --delay-periods 1 --lost-frames 0.10 --seed 1
pil panda_fault_m4f "$panda" --target m4f
echo "uptime_end: $(uptime)" >> "$out/env.txt"

if [[ $doc -eq 1 ]]; then
  "$python" "$here/scripts/embedded_report.py" "$out" "$here/docs/embedded.md"
  echo "wrote $here/docs/embedded.md"
else
  "$python" "$here/scripts/embedded_report.py" "$out" "$out/embedded.md"
  echo "wrote $out/embedded.md"
fi
