#!/usr/bin/env bash
# No emulator outlives a PIL run: interrupted with SIGINT, SIGTERM or killed with SIGKILL while
# it runs, mrm-ftc pil leaves no QEMU process (they die with it: PR_SET_PDEATHSIG) and no output.
# The modules run the test image that hangs after 100 updates (a firmware that no longer reads its
# link). Measured: this passes also with PR_SET_PDEATHSIG removed, because QEMU 7.2 ends by itself
# when its stdin (the link) closes with its parent, even with its firmware hung; the death
# signal's own red test is ChildProcess.DiesWithItsParentAlsoUnderSigkill (fails without it).
source "$(dirname "$0")/common.sh"
paper_fault 20.0 "$scratch/pf.yaml"
fw_dir=${MRM_FIRMWARE_DIR:-$(dirname "$cli")/share/mrm/firmware}
# Job control on: without it bash starts a background command with SIGINT ignored (and mrm-ftc,
# like nohup'd programs, keeps an inherited SIG_IGN), so the SIGINT case would test nothing.
set -m
for sig in INT TERM KILL; do
  out="$scratch/out_$sig"
  "$cli" pil "$scratch/pf.yaml" --out "$out" --target m4f --timeout 300 \
    --firmware "$fw_dir/test/mrm_joint_test_hang_m4f.elf" > /dev/null 2>&1 &
  pid=$!
  emulators=""
  for _ in $(seq 1 300); do  # until its three emulators run (at most 30 s)
    emulators=$(emulators_of "$pid")
    [[ $(echo "$emulators" | grep -c .) -eq 3 ]] && break
    sleep 0.1
  done
  [[ $(echo "$emulators" | grep -c .) -eq 3 ]] || fail "SIG$sig: the run's 3 emulators did not appear ($emulators)"
  sleep 1  # into the run
  kill -"$sig" "$pid"
  wait "$pid" 2> /dev/null
  left=""
  for _ in $(seq 1 100); do  # the kernel delivers the death signals at once; allow 10 s under load
    left=""
    for e in $emulators; do [[ -d /proc/$e ]] && ! grep -q '^State:.*Z' "/proc/$e/status" 2> /dev/null && left+=" $e"; done
    [[ -z $left ]] && break
    sleep 0.1
  done
  [[ -z $left ]] || { fail "SIG$sig: emulators outlived the run:$left"; for e in $left; do kill -9 "$e"; done; }
  [[ ! -e $out ]] || fail "SIG$sig: $out was written"
done
[[ $status -eq 0 ]] && echo "no_orphans_check: no emulator outlived SIGINT, SIGTERM or SIGKILL of mrm-ftc pil"
exit $status
