#!/usr/bin/env bash
# The command line on the MuJoCo plant: simulate records the MJCF in the provenance; a campaign
# on 2 workers writes the same episodes.csv as on 1 (each episode's MuJoCo callback reaches its own
# episode: the thread_local pointer of src/mujoco/mujoco_plant.cpp); tune runs and writes its result.
# Usage: mujoco_cli.sh PATH/TO/mrm-ftc SCRATCH_DIR
set -u
cli=$1
scratch=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
rm -rf "$scratch" && mkdir -p "$scratch" || exit 64
failed=0
fail() { echo "FAIL: $*"; failed=1; }

"$cli" simulate "$here/tests/fixtures/mujoco/campaign_base.yaml" --out "$scratch/sim" > /dev/null || fail "simulate exited with $?"
grep -q '"path": ".*mrm3_viscous.xml"' "$scratch/sim/summary.json" || fail "summary.json does not record the MJCF"

"$cli" campaign "$here/tests/fixtures/mujoco/campaign.yaml" --out "$scratch/c1" --workers 1 > /dev/null 2>&1 || fail "campaign (1 worker) exited with $?"
"$cli" campaign "$here/tests/fixtures/mujoco/campaign.yaml" --out "$scratch/c2" --workers 2 > /dev/null 2>&1 || fail "campaign (2 workers) exited with $?"
cmp -s "$scratch/c1/episodes.csv" "$scratch/c2/episodes.csv" || fail "the campaign's episodes differ between 1 and 2 workers"
[[ $(wc -l < "$scratch/c2/episodes.csv") -eq 13 ]] || fail "expected 12 runs in episodes.csv"

"$cli" tune "$here/tests/fixtures/mujoco/tune.yaml" --out "$scratch/tune" > /dev/null 2>&1 || fail "tune exited with $?"
[[ -s "$scratch/tune/tuning.json" ]] || fail "tune wrote no tuning.json"

[[ $failed -eq 0 ]] && echo "mujoco_cli: simulate, campaign (1 and 2 workers alike), tune: all fine"
exit $failed
