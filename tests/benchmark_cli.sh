#!/usr/bin/env bash
# mrm-ftc benchmark (docs/benchmark.md): bad input is one line, exit 2 and no output (an unknown
# suite, a missing controller file, a wrong-ABI or incomplete plugin, an unknown type, a gain the
# controller does not take, reference rows that are stale or whose draws differ); a built-in
# controller (pd_jtf) and the example plugin (the same law written outside the library) on the ci
# suite each write a scorecard whose episodes equal the reference rows of pd_jtf field for field
# (the same draws: the pairing), with every paired comparison against pd_jtf a tie.
# Usage: benchmark_cli.sh MRM_FTC SOURCE_DIR PLUGIN_DIR SCRATCH
set -uo pipefail
cli=$1 src=$2 plugins=$3 scratch=$4
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch"

bad() {  # bad NAME "WORDS..." -- ARGS...: exit 2, one line on stderr holding every word, nothing written
  local name=$1; shift
  local words=()
  while [ "$1" != "--" ]; do words+=("$1"); shift; done
  shift
  "$cli" benchmark "$@" --out "$scratch/bad_out" --workers 2 > "$scratch/bad.out" 2> "$scratch/bad.err"
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$name: exit $rc, expected 2 ($(cat "$scratch/bad.err"))"
  [ ! -e "$scratch/bad_out" ] || fail "$name: an output directory was written"
  [ "$(wc -l < "$scratch/bad.err")" -eq 1 ] || fail "$name: not one line: $(cat "$scratch/bad.err")"
  [ ! -s "$scratch/bad.out" ] || fail "$name: wrote to stdout: $(cat "$scratch/bad.out")"
  for w in "${words[@]}"; do grep -qF -- "$w" "$scratch/bad.err" || fail "$name: '$w' not in: $(cat "$scratch/bad.err")"; done
  ls -a "$scratch" | grep -q "mrm-staging\|mrm-lock" && fail "$name: a staging directory or lock was left"
  return 0
}

bad "unknown suite" "command line: --suite" "ci, standard" "nosuch" -- --controller pd_jtf --suite nosuch
bad "missing suite file" "command line: --suite" "missing.yaml" -- --controller pd_jtf --suite "$scratch/missing.yaml"
bad "missing controller file" "command line: --controller" "no file" -- --controller "$scratch/nope.yaml" --suite ci
bad "missing library" "command line: --controller" "libnope.so" -- --controller "$scratch/libnope.so" --suite ci
bad "unknown type" "command line: --controller" "a built-in type" "pd_jtf" -- --controller pd_jft --suite ci
bad "wrong ABI" "--controller" "ABI version 1" "built for version 2" -- \
  --controller "$plugins/libmrm_test_plugin_abi2.so" --suite ci
bad "missing symbol" "--controller" "does not export mrm_jc_plugin_update" -- \
  --controller "$plugins/libmrm_test_plugin_noupdate.so" --suite ci
bad "no controller" "--controller SPEC is required" -- --suite ci
bad "lanes 0" "--lanes" "from 1 to 256" '"0"' -- --controller pd_jtf --suite ci --lanes 0
bad "lanes 257" "--lanes" "from 1 to 256" '"257"' -- --controller pd_jtf --suite ci --lanes 257
printf 'controller:\n  type: pd_jtf\n  gains: { kp: 400, kq: 3 }\n' > "$scratch/unknown_gain.yaml"
bad "unknown gain" "unknown_gain.yaml:3:" "controller.gains.kq" -- --controller "$scratch/unknown_gain.yaml" --suite ci
printf 'controller:\n  type: pd_jtf\n  gains:\n    kp: -5\n' > "$scratch/negative_gain.yaml"
bad "gain out of range" "negative_gain.yaml:4:" "controller.gains.kp" -- \
  --controller "$scratch/negative_gain.yaml" --suite ci
printf 'controler:\n  type: pd_jtf\n' > "$scratch/misspelt.yaml"
bad "misspelt key" "misspelt.yaml:1:" "controller" -- --controller "$scratch/misspelt.yaml" --suite ci

# Stale reference rows, in a copy of the suite (MRM_BENCHMARKS_DIR): a drawn value that is not the
# campaign's, a campaign changed since the rows were made, a missing rows file.
copy() {
  rm -rf "$scratch/tree" && mkdir -p "$scratch/tree"
  cp -r "$src/benchmarks" "$scratch/tree/benchmarks"
  ln -s "$src/models" "$scratch/tree/models"
}
copy
python3 - "$scratch/tree/benchmarks/reference/ci/bias_mrm3.csv" <<'PY'
import sys
p = sys.argv[1]
lines = open(p).read().split("\n")
f = lines[3].split('"')  # the fault list is quoted; the drawn values follow it
rest = f[2].split(",")
rest[2] = rest[2][:-1] + ("1" if rest[2][-1] != "1" else "2")  # faults[0].at, its last digit changed
f[2] = ",".join(rest)
lines[3] = '"'.join(f)
open(p, "w").write("\n".join(lines))
PY
MRM_BENCHMARKS_DIR="$scratch/tree/benchmarks" bad "altered draw" "bias_mrm3.csv:4:" "drawn faults[0].at" -- \
  --controller pd_jtf --suite ci
copy
sed -i 's/uniform: \[0.2, 0.8\] }           # lost/uniform: [0.2, 0.7] }           # lost/' \
  "$scratch/tree/benchmarks/campaigns/loss_of_effectiveness/mrm3.yaml"
MRM_BENCHMARKS_DIR="$scratch/tree/benchmarks" bad "changed campaign" "reference.json" \
  "entries.loss_of_effectiveness_mrm3.inputs" "benchmark_reference.sh" -- --controller pd_jtf --suite ci
copy
rm "$scratch/tree/benchmarks/reference/ci/failure_mrm3.csv"
MRM_BENCHMARKS_DIR="$scratch/tree/benchmarks" bad "missing rows" "failure_mrm3.csv" "no such file" -- \
  --controller pd_jtf --suite ci

# A built-in controller and the example plugin: scorecards, their rows those of the reference pd_jtf.
check_run() {  # check_run DIR NAME
  local dir=$1 name=$2
  for f in scorecard.md scorecard.json; do [ -s "$dir/$f" ] || fail "$name: no $f"; done
  for c in additive loss_of_effectiveness bias incipient torque_limits failure stuck intermittent \
    sensor_torque_bias sensor_torque_dropout sensor_encoder_offset; do
    [ -s "$dir/figures/$c.png" ] || fail "$name: no figures/$c.png"
  done
  python3 - "$dir" "$name" <<'PY' || exit 1
import csv, json, sys, glob, os
d, name = sys.argv[1], sys.argv[2]
card = json.load(open(f"{d}/scorecard.json"))
assert card["submitted"]["name"] == name, card["submitted"]
assert card["provenance"]["version"], card["provenance"]
assert len(card["entries"]) == 12, len(card["entries"])
for e in card["entries"]:
    rows = list(csv.reader(open(f"{d}/episodes/{e['id']}.csv")))
    header, body = rows[0], rows[1:]
    ci = header.index("controller")
    mine = [r[:ci] + r[ci + 1:] for r in body if r[ci] == name]
    ref = [r[:ci] + r[ci + 1:] for r in body if r[ci] == "pd_jtf"]
    assert len(mine) == e["episodes"] and mine == ref, f"{e['id']}: {name}'s rows are not pd_jtf's"
    others = [r for r in body if r[ci] == "nn_itsmc"]
    assert len(others) == e["episodes"], e["id"]
    pair = [p for p in e["pairs"] if p["b"] == "pd_jtf"][0]
    assert pair["ties"] == e["episodes"] and pair["a_wins"] == 0 and pair["b_wins"] == 0, pair
    assert pair["verdict"] == "no difference shown", pair
    assert set(e["controllers"]) == {name, "nn_itsmc", "pid_smc", "nftsmc", "pd_jtf", "nn_itsmc_tuned",
                                     "pid_smc_tuned", "nftsmc_tuned", "pd_jtf_tuned"}, e["controllers"].keys()
# The provenance names every reference rows file read, with its SHA-256.
import hashlib
srcs = {os.path.basename(s["path"]): s["sha256"] for s in card["provenance"]["sources"]}
for e in card["entries"]:
    assert f"{e['id']}.csv" in srcs, f"{e['id']}.csv not in the provenance's sources"
assert "reference.json" in srcs, "reference.json not in the provenance's sources"
md = open(f"{d}/scorecard.md").read()
assert "Holm" in md and "Wilcoxon" in md and "sign test" in md, "the card does not state its tests"
PY
}
"$cli" benchmark --controller pd_jtf --suite ci --out "$scratch/builtin" --workers 2 > "$scratch/builtin.log" 2>&1 \
  || fail "pd_jtf: $(cat "$scratch/builtin.log")"
check_run "$scratch/builtin" pd_jtf_submitted
# Lockstep batches (the default, docs/performance.md "Episodes in lockstep") and one episode at a
# time (--lanes 1) write the same bytes: the episodes, the card; scorecard.json but its provenance's lanes.
grep -q ", in lockstep batches of up to " "$scratch/builtin.log" || fail "pd_jtf: the default ran no batches: $(cat "$scratch/builtin.log")"
"$cli" benchmark --controller pd_jtf --suite ci --out "$scratch/lanes1" --workers 2 --lanes 1 --no-figures \
  > "$scratch/lanes1.log" 2>&1 || fail "pd_jtf --lanes 1: $(cat "$scratch/lanes1.log")"
grep -q "lockstep" "$scratch/lanes1.log" && fail "--lanes 1 ran batches: $(cat "$scratch/lanes1.log")"
for f in scorecard.md $(cd "$scratch/lanes1" && ls episodes/*.csv); do
  cmp -s "$scratch/builtin/$f" "$scratch/lanes1/$f" || fail "--lanes 1 and the default differ: $f"
done
python3 - "$scratch/builtin/scorecard.json" "$scratch/lanes1/scorecard.json" <<'PY' || fail "scorecard.json: --lanes 1 and the default differ"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert a["provenance"].pop("lanes") > 1 and b["provenance"].pop("lanes") == 1
assert a == b
PY
"$cli" benchmark --controller "$plugins/libmrm_example_pd_torque_feedback.so" --suite ci --out "$scratch/plugin" \
  --workers 2 > "$scratch/plugin.log" 2>&1 || fail "plugin: $(cat "$scratch/plugin.log")"
check_run "$scratch/plugin" mrm_example_pd_torque_feedback
# A controller file naming the same plugin with its gains written out gives the same rows.
printf 'controller:\n  type: plugin\n  library: %s\n  name: mine\n  gains: { kp: 900, kd: 60 }\n' \
  "$plugins/libmrm_example_pd_torque_feedback.so" > "$scratch/mine.yaml"
"$cli" benchmark --controller "$scratch/mine.yaml" --suite ci --out "$scratch/file" --workers 2 --no-figures \
  > "$scratch/file.log" 2>&1 || fail "controller file: $(cat "$scratch/file.log")"
for f in "$scratch/plugin/episodes/"*.csv; do
  cmp <(sed 's/^\([0-9]*\),mrm_example_pd_torque_feedback,/\1,mine,/' "$f") "$scratch/file/episodes/$(basename "$f")" \
    || fail "the controller file's rows differ from the plugin's: $(basename "$f")"
done
echo "benchmark: bad input refused (exit 2, one line, nothing written); pd_jtf, the example plugin and a controller file on the ci suite"
