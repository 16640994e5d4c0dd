#!/usr/bin/env bash
# Bad input to pil, replay and export-firmware: one clear line on stderr, exit 2, no output.
source "$(dirname "$0")/common.sh"
paper_fault 0.01 "$scratch/pf.yaml"
out="$scratch/out"
expect_refusal unknown_target 2 "a target: one of m4f (Cortex-M4F), m7 (Cortex-M7)" "$out" -- \
  "$cli" pil "$scratch/pf.yaml" --out "$out" --target m3
expect_refusal missing_image 2 "a firmware image file" "$out" -- \
  "$cli" pil "$scratch/pf.yaml" --out "$out" --firmware "$scratch/none.elf"
mkdir -p "$scratch/empty_firmware_dir"
expect_refusal not_built 2 "not built" "$out" -- \
  env MRM_FIRMWARE_DIR="$scratch/empty_firmware_dir" "$cli" pil "$scratch/pf.yaml" --out "$out"
expect_refusal too_many_joints 2 "at most 2 emulated processors" "$out" -- \
  "$cli" pil "$scratch/pf.yaml" --out "$out" --max-emulators 2
# QEMU exits at once: a file that is not an image.
echo "not an ELF" > "$scratch/garbage.elf"
expect_refusal qemu_exits_early 2 "did not start as one" "$out" -- \
  "$cli" pil "$scratch/pf.yaml" --out "$out" --firmware "$scratch/garbage.elf"
fw_dir=${MRM_FIRMWARE_DIR:-$(dirname "$cli")/share/mrm/firmware}
expect_refusal wrong_precision 2 "computes with 8-byte reals" "$out" -- \
  "$cli" pil "$scratch/pf.yaml" --out "$out" --target m4f --firmware "$fw_dir/mrm_joint_m7.elf"
expect_refusal no_firmware_form 2 "a controller with a firmware form" "$out" -- \
  "$cli" pil "$scratch/pf.yaml" --out "$out" --controller computed_torque
expect_refusal bad_delay 2 "--delay-periods" "$out" -- "$cli" pil "$scratch/pf.yaml" --out "$out" --delay-periods 2
expect_refusal bad_loss 2 "--lost-frames" "$out" -- "$cli" pil "$scratch/pf.yaml" --out "$out" --lost-frames 1.5
# A gain valid in double that float cannot hold: refused for the m4f at the gain's line.
sed 's/^  type: nn_itsmc .*/  type: nn_itsmc\n  gains: {rotor_inertia: 1.0e-50}/' "$scratch/pf.yaml" > "$scratch/tiny.yaml"
expect_refusal float_precision 2 "tiny.yaml:21: controller.gains.rotor_inertia" "$out" -- \
  "$cli" pil "$scratch/tiny.yaml" --out "$out" --target m4f
expect_refusal export_float_precision 2 "controller.gains.rotor_inertia" "$scratch/tiny.h" -- \
  "$cli" export-firmware "$scratch/tiny.yaml" --out "$scratch/tiny.h"
expect_refusal export_joint 2 "--joint: a joint of mrm3 (1 to 3; got 4)" "$scratch/j.h" -- \
  "$cli" export-firmware "$scratch/pf.yaml" --joint 4 --out "$scratch/j.h"
expect_refusal export_open_loop 2 "a controller with a firmware form" "$scratch/j.h" -- \
  "$cli" export-firmware "$scratch/pf.yaml" --controller computed_torque --out "$scratch/j.h"
sed 's/^  type: nn_itsmc .*/  type: nn_itsmc\n  gains: {alpha2: 3.0}/' "$scratch/pf.yaml" > "$scratch/alpha2.yaml"
expect_refusal export_bad_gain 2 "alpha2.yaml:21: controller.gains.alpha2: 1 < alpha2 < 2" "$scratch/j.h" -- \
  "$cli" export-firmware "$scratch/alpha2.yaml" --out "$scratch/j.h"
printf 'not a trace' > "$scratch/bad.bin"
expect_refusal replay_not_a_trace 2 "this file is not one" "$scratch/r" -- "$cli" replay "$scratch/bad.bin" --out "$scratch/r"
[[ $status -eq 0 ]] && echo "bad_input_check: every bad input refused with one line, exit 2, no output"
exit $status
