#!/usr/bin/env bash
# type: plugin through the command line: simulate (its provenance names the library and its
# SHA-256; simulate --from reruns it bitwise), tune with gain ranges of the plugin's schema, and bad
# plugins (missing, another ABI, a missing symbol): one line, exit 2, no output.
# Usage: plugin_cli.sh MRM_FTC SOURCE_DIR PLUGIN_DIR SCRATCH
set -uo pipefail
cli=$1 src=$2 plugins=$3 scratch=$4
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch"
cp -r "$src/tests/fixtures/tuning" "$scratch/tuning"
sed -i "s|robot: ../../../models/mrm3.yaml|robot: mrm3|" "$scratch/tuning/base.yaml"
scen() {  # scen FILE LIBRARY GAINS
  sed "s|controller: { type: nn_itsmc }|controller: { type: plugin, library: $2, name: mine, gains: $3 }|" \
    "$scratch/tuning/base.yaml" > "$1"
}

# simulate, and --from its summary
scen "$scratch/s.yaml" "$plugins/libmrm_test_plugin.so" "{ kp: 400, kd: 40 }"
"$cli" simulate "$scratch/s.yaml" --out "$scratch/run" > "$scratch/sim.log" 2>&1 || fail "simulate: $(cat "$scratch/sim.log")"
python3 - "$scratch/run/summary.json" "$plugins/libmrm_test_plugin.so" <<'PY' || exit 1
import json, sys, hashlib
s = json.load(open(sys.argv[1]))
c = s["provenance"]["controller"]
lib = sys.argv[2]
assert c["type"] == "plugin" and c["library"] == lib and c["name"] == "mine", c
assert c["library_sha256"] == hashlib.sha256(open(lib, "rb").read()).hexdigest(), c
assert c["gains"]["kp"] == [400, 400, 400] and c["gains"]["kd"] == [40, 40, 40], c
PY
"$cli" simulate --from "$scratch/run/summary.json" --out "$scratch/again" > "$scratch/from.log" 2>&1 \
  || fail "simulate --from: $(cat "$scratch/from.log")"
cmp "$scratch/run/trajectory.csv" "$scratch/again/trajectory.csv" || fail "simulate --from differs"

# tune: the plugin's kp and kd within ranges of the tuning file
cat > "$scratch/tuning/tune_plugin.yaml" <<YAML
training: { loss_of_effectiveness: train.yaml }
held_out: { loss_of_effectiveness: held.yaml }
budget: 16
seed: 3
algorithm: { name: cmaes, population: 8 }
controllers:
  - name: mine
    type: plugin
    library: $plugins/libmrm_test_plugin.so
    tune:
      kp: { range: [100, 2000], scale: log }
      kd: { range: [10, 90], scale: linear }
YAML
"$cli" tune "$scratch/tuning/tune_plugin.yaml" --out "$scratch/tuned" --workers 2 > "$scratch/tune.log" 2>&1 \
  || fail "tune: $(tail -5 "$scratch/tune.log")"
grep -q "type: plugin" "$scratch/tuned/mine/tuned.yaml" 2>/dev/null || grep -rq "type: plugin" "$scratch/tuned" \
  || fail "no tuned plugin block in the outputs"

# bad plugins: exit 2, one line naming the problem, no output directory
bad() {  # bad LIBRARY WORDS...
  local lib=$1; shift
  scen "$scratch/bad.yaml" "$lib" "{}"
  "$cli" simulate "$scratch/bad.yaml" --out "$scratch/bad_out" > "$scratch/bad.out" 2> "$scratch/bad.err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$lib: exit $rc, expected 2"
  [ ! -e "$scratch/bad_out" ] || fail "$lib: an output directory was written"
  [ "$(wc -l < "$scratch/bad.err")" -eq 1 ] || fail "$lib: not one line: $(cat "$scratch/bad.err")"
  [ ! -s "$scratch/bad.out" ] || fail "$lib: wrote to stdout"
  for w in "$@"; do grep -qF "$w" "$scratch/bad.err" || fail "$lib: '$w' not in: $(cat "$scratch/bad.err")"; done
}
bad "$scratch/libmissing.so" "bad.yaml:" "controller.library" "libmissing.so"
bad "$plugins/libmrm_test_plugin_abi2.so" "controller.library" "ABI version 1" "built for version 2"
bad "$plugins/libmrm_test_plugin_noupdate.so" "controller.library" "does not export mrm_jc_plugin_update"
echo "plugin through simulate, simulate --from, tune; bad plugins refused"
