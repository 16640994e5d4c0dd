#!/usr/bin/env bash
# A module whose firmware stops answering (a test image that hangs after 100 updates) is an
# error naming the joint within the timeout, never a hang; one that crashes (a test image that
# executes an undefined instruction) is an error with the emulator's exit and the firmware's
# fault message. Exit 1, no output, no emulator left.
source "$(dirname "$0")/common.sh"
paper_fault 1.0 "$scratch/pf.yaml"
fw_dir=${MRM_FIRMWARE_DIR:-$(dirname "$cli")/share/mrm/firmware}
start=$(date +%s)
expect_refusal hang 1 "joint 1's firmware stopped answering: no command within 2 s" "$scratch/out" -- \
  timeout 120 "$cli" pil "$scratch/pf.yaml" --out "$scratch/out" --target m4f --timeout 2 \
  --firmware "$fw_dir/test/mrm_joint_test_hang_m4f.elf"
took=$(($(date +%s) - start))
[[ $took -lt 60 ]] || fail "the hung firmware took $took s to be reported"
grep -q "at t = 0.01 s of the run" "$scratch/stderr_hang" || fail "the time is not named: $(cat "$scratch/stderr_hang")"
expect_refusal fault 1 "joint 1's emulator ended while waiting for its command (exit status 131: mrm firmware: fault" \
  "$scratch/out" -- timeout 120 "$cli" pil "$scratch/pf.yaml" --out "$scratch/out" --target m4f \
  --firmware "$fw_dir/test/mrm_joint_test_fault_m4f.elf"
[[ $status -eq 0 ]] && echo "timeout_check: a hung module reported in $took s, a crashed one with its fault"
exit $status
