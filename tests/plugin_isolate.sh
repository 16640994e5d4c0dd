#!/usr/bin/env bash
# campaign --isolate: a plugin that crashes in one episode ends that episode's row, not the
# campaign. The test plugin segfaults in the one episode whose reference starts above 0.4 rad
# (grid parameters.Q0: [0, 0.5, 0, 0]); with --isolate the campaign finishes (exit 0), that
# row is diverged with the cause controller_crashed and one stderr line names the signal, the
# plugin's other rows and pd_jtf's rows are the bytes of an in-process run; without --isolate
# the same campaign dies (the red case: what isolation prevents).
# Usage: plugin_isolate.sh MRM_FTC SOURCE_DIR PLUGIN SCRATCH
set -uo pipefail
cli=$1 src=$2 lib=$3 scratch=$4
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch"
cat > "$scratch/base.yaml" <<YAML
robot: $src/tests/fixtures/robots/mrm3_viscous.yaml
parameters: { Q0: 0.0 }
simulation: { duration: 0.2, control_period: 1.0e-4 }
reference: { q: ["Q0 + 0.1*sin(t)", "0.1*sin(t)", "0.1*sin(t)"] }
controller: { type: pd_jtf }
YAML
cat > "$scratch/campaign.yaml" <<YAML
base: base.yaml
controllers:
  - { name: mine, type: plugin, library: $lib, gains: { kp: 400, kd: 40 } }
  - { name: pd, type: pd_jtf }
episodes: 1
grid:
  parameters.Q0: [0.0, 0.5, 0.0, 0.0]
YAML
export MRM_TEST_PLUGIN_SEGV_IF_QREF_ABOVE=0.4
# Under AddressSanitizer the child's SIGSEGV would be caught by ASan's handler, which reports and
# exits with status 1; let the signal kill the child as it does in a plain build.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}handle_segv=0"

# --isolate with more than one worker is refused (fork is safe only from a process with one thread).
"$cli" campaign "$scratch/campaign.yaml" --out "$scratch/iso" --workers 2 --no-figures --isolate \
  > /dev/null 2> "$scratch/two.err"
rc=$?
[ "$rc" -eq 2 ] && [ "$(wc -l < "$scratch/two.err")" -eq 1 ] && grep -q -- "--isolate: one worker" "$scratch/two.err" &&
  [ ! -e "$scratch/iso" ] || fail "--isolate --workers 2: expected exit 2 and one line, got $rc: $(cat "$scratch/two.err")"
"$cli" campaign "$scratch/campaign.yaml" --out "$scratch/iso" --no-figures --isolate \
  > "$scratch/iso.log" 2> "$scratch/iso.err" || fail "--isolate: the campaign did not finish: $(cat "$scratch/iso.err")"
[ "$(grep -c '^campaign --isolate:' "$scratch/iso.err")" -eq 1 ] ||
  fail "--isolate: expected one line about the crash, got: $(cat "$scratch/iso.err")"
grep -q "^campaign --isolate: episode 1, controller mine died of signal 11" "$scratch/iso.err" ||
  fail "--isolate: the line does not name the episode and SIGSEGV: $(cat "$scratch/iso.err")"
/usr/bin/python3 - "$scratch/iso/episodes.csv" <<'PY' || fail "--isolate: episodes.csv"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 8, len(rows)
bad = [r for r in rows if r["diverged"] == "1"]
assert [(r["episode"], r["controller"]) for r in bad] == [("1", "mine")], bad
assert bad[0]["diverged_cause"] == "controller_crashed", bad[0]
assert all(r["diverged"] == "0" for r in rows if r is not bad[0])
PY
# The rows that did not crash are what an in-process run gives (the episodes without the crash).
unset MRM_TEST_PLUGIN_SEGV_IF_QREF_ABOVE
"$cli" campaign "$scratch/campaign.yaml" --out "$scratch/plain" --workers 1 --no-figures > /dev/null 2>&1 ||
  fail "the campaign without the crash failed"
diff <(grep -v '^1,' "$scratch/iso/episodes.csv" | cut -d, -f1-20) <(grep -v '^1,' "$scratch/plain/episodes.csv" | cut -d, -f1-20) > /dev/null ||
  fail "--isolate changed the rows that did not crash"
cmp <(grep -v '^1,' "$scratch/iso/episodes.csv") <(grep -v '^1,' "$scratch/plain/episodes.csv") ||
  fail "--isolate changed the bytes of the rows that did not crash"
# Without --isolate the crash takes the campaign down (what isolation is for).
MRM_TEST_PLUGIN_SEGV_IF_QREF_ABOVE=0.4 "$cli" campaign "$scratch/campaign.yaml" --out "$scratch/noiso" --workers 1 \
  --no-figures > /dev/null 2>&1 && fail "without --isolate the crashing campaign exited 0"
[ ! -e "$scratch/noiso" ] || fail "without --isolate the crashed run left an output directory"
echo "one crashing episode: its row is controller_crashed with --isolate, the others unchanged"
