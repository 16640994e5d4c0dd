#!/usr/bin/env bash
# A plugin that crashes must not lose the campaign: the test plugin aborts the process in its 3rd
# episode (MRM_TEST_PLUGIN_CRASH_AT=3, one worker), the journal keeps the 2 finished episodes, no
# output directory appears, and `--resume` runs only the rest and gives the bytes of an
# uninterrupted run.
# Usage: plugin_crash_resume.sh MRM_FTC SOURCE_DIR PLUGIN SCRATCH
set -uo pipefail
cli=$1 src=$2 lib=$3 scratch=$4
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch"
sed "s|robot: robots/|robot: $src/tests/fixtures/robots/|; s|duration: 2.0|duration: 0.3|" \
  "$src/tests/fixtures/campaign_base.yaml" > "$scratch/base.yaml"
cat > "$scratch/campaign.yaml" <<YAML
base: base.yaml
controllers:
  - { name: mine, type: plugin, library: $lib, gains: { kp: 400, kd: 40 } }
episodes: 5
seed: 3
vary:
  faults[0].at: { uniform: [0.05, 0.25] }
  faults[0].fraction: { uniform: [0.2, 0.8] }
YAML
journal="$scratch/.out.mrm-campaign/journal"

MRM_TEST_PLUGIN_CRASH_AT=3 "$cli" campaign "$scratch/campaign.yaml" --out "$scratch/out" --workers 1 --no-figures \
  > "$scratch/crash.log" 2>&1
rc=$?
[ "$rc" -ne 0 ] || fail "the crashing run exited 0"
[ ! -e "$scratch/out" ] || fail "the crashed run left an output directory"
[ -f "$journal" ] || fail "no journal after the crash"
kept=$(grep -c '^[0-9]' "$journal")  # episode rows (the header, program and file lines start otherwise)
[ "$kept" -eq 2 ] || fail "the journal holds $kept episode rows after the crash, expected 2"

"$cli" campaign "$scratch/campaign.yaml" --out "$scratch/out" --workers 1 --no-figures --resume \
  > "$scratch/resume.log" 2>&1 || fail "--resume failed: $(cat "$scratch/resume.log")"
grep -q "resuming, 2 of 5 episodes already done" "$scratch/resume.log" || \
  fail "the resumed run does not say it reused episodes: $(cat "$scratch/resume.log")"
"$cli" campaign "$scratch/campaign.yaml" --out "$scratch/fresh" --workers 1 --no-figures > "$scratch/fresh.log" 2>&1 \
  || fail "the uninterrupted run failed"
cmp "$scratch/out/episodes.csv" "$scratch/fresh/episodes.csv" || fail "resumed episodes.csv differs from a fresh run"
rows=$(($(wc -l < "$scratch/out/episodes.csv") - 1))
[ "$rows" -eq 5 ] || fail "$rows rows, expected 5"
echo "crash after 2 episodes kept in the journal; --resume gives the uninterrupted bytes"
