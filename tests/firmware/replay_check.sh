#!/usr/bin/env bash
# The replay agreement (docs/embedded.md): a joint's recorded signals of 1 s of the paper's fault
# scenario through its firmware in the emulator.
#  - Cortex-M7 (double): every command equal to the host's, bit for bit;
#  - Cortex-M4F (float): every command within 1e-5 N m of the same law computed in float on the
#    host (what is left is the two libms), and the float-vs-double difference reported;
#  - the image linked with an `export-firmware` header (the config compiled in) gives the same
#    commands as the config sent over the link;
#  - the instruction counts are there and plausible.
# Also: the exported header compiles as C99 and as C++20 with -Wall -Wextra -Wpedantic -Werror.
source "$(dirname "$0")/common.sh"
paper_fault 1.0 "$scratch/paper_fault_1s.yaml"
"$cli" simulate "$scratch/paper_fault_1s.yaml" --out "$scratch/sim" --record-signals > /dev/null || fail "simulate"
trace="$scratch/sim/signals/joint_2.bin"
[[ -f $trace ]] || { fail "no trace"; exit 1; }

"$cli" replay "$trace" --out "$scratch/m7" --target m7 > /dev/null || fail "replay m7"
updates=$(json "$scratch/m7/replay.json" "j['updates']")
equal=$(json "$scratch/m7/replay.json" "j['agreement']['bitwise_equal_commands']")
[[ $updates -eq 10001 ]] || fail "m7: $updates updates, expected 10001"
[[ $equal -eq $updates ]] || fail "m7: $equal of $updates commands equal to the host's, expected all"
insns=$(json "$scratch/m7/replay.json" "int(j['instructions_per_update']['mean'])")
[[ $insns -gt 200 && $insns -lt 20000 ]] || fail "m7: $insns instructions per update"

"$cli" replay "$trace" --out "$scratch/m4f" --target m4f > /dev/null || fail "replay m4f"
worst=$(json "$scratch/m4f/replay.json" "j['agreement_with_the_law_in_target_precision_here']['max_abs_difference_Nm']")
json "$scratch/m4f/replay.json" "j['agreement_with_the_law_in_target_precision_here']['max_abs_difference_Nm'] < 1e-5" |
  grep -q True || fail "m4f: the firmware differs from the host's float law by $worst N m"
json "$scratch/m4f/replay.json" "j['agreement']['max_abs_difference_Nm'] > 0" | grep -q True ||
  fail "m4f: float equal to double everywhere (not computing in float?)"

# The config compiled in from an exported header.
"$cli" export-firmware "$scratch/paper_fault_1s.yaml" --joint 2 --out "$scratch/joint2.h" > /dev/null || fail "export"
printf '#include "joint2.h"\nint main(void) { return mrm_firmware_configs[0].type; }\n' > "$scratch/use.c"
cc -std=c99 -Wall -Wextra -Wpedantic -Werror -I"$source_dir/include" -I"$scratch" -c "$scratch/use.c" -o "$scratch/use.o" ||
  fail "the exported header does not compile as C99"
cp "$scratch/use.c" "$scratch/use.cpp"
c++ -std=c++20 -Wall -Wextra -Wpedantic -Werror -I"$source_dir/include" -I"$scratch" -c "$scratch/use.cpp" -o "$scratch/use.o" ||
  fail "the exported header does not compile as C++20"
fw_dir=${MRM_FIRMWARE_DIR:-$(dirname "$cli")/share/mrm/firmware}
"$fw_dir/build_joint_image_m7.sh" "$scratch/joint2.h" "$scratch/builtin_m7.elf" || fail "linking the builtin image"
"$cli" replay "$trace" --out "$scratch/builtin" --target m7 --firmware "$scratch/builtin_m7.elf" --builtin 0 > /dev/null ||
  fail "replay with the builtin config"
cmp -s <(cut -d, -f3 "$scratch/m7/replay.csv") <(cut -d, -f3 "$scratch/builtin/replay.csv") ||
  fail "the exported config's commands differ from the link's config's"
[[ $status -eq 0 ]] && echo "replay_check: m7 bit for bit ($equal/$updates), m4f within $worst N m of the float law," \
  "the exported config the same"
exit $status
