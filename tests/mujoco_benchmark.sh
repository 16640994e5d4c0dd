#!/usr/bin/env bash
# The benchmark on the MuJoCo plant: a one-entry suite whose campaign runs on MuJoCo
# (tests/fixtures/mujoco/campaign.yaml, 3 episodes). Its reference rows are the bytes of
# `mrm-ftc campaign` on the same file (its first 3 episodes), and a submitted controller gets its
# scorecard with every reference controller paired on those draws.
# Usage: mujoco_benchmark.sh MRM_FTC SOURCE_DIR SCRATCH
set -uo pipefail
cli=$1 src=$2 scratch=$3
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$scratch" && mkdir -p "$scratch" && cd "$scratch" || exit 1
cat > suite.yaml <<YAML
reference: ref
entries:
  - { class: loss_of_effectiveness, arm: mrm3_mujoco, campaign: $src/tests/fixtures/mujoco/campaign.yaml, episodes: 3 }
YAML
"$cli" benchmark --reference --suite suite.yaml --out ref --workers 2 > ref.log 2>&1 || fail "reference: $(cat ref.log)"
sed 's/^episodes: 6$/episodes: 3/' "$src/tests/fixtures/mujoco/campaign.yaml" > campaign.yaml
sed -i "s|^base: campaign_base.yaml|base: $src/tests/fixtures/mujoco/campaign_base.yaml|" campaign.yaml
"$cli" campaign campaign.yaml --out camp --workers 1 --no-figures > camp.log 2>&1 || fail "campaign: $(cat camp.log)"
# The same rows (the parameters and metrics; the campaign of 3 draws the same first 3 episodes).
cmp <(tail -n +2 ref/loss_of_effectiveness_mrm3_mujoco.csv) <(tail -n +2 camp/episodes.csv) ||
  fail "the benchmark's MuJoCo reference rows are not mrm-ftc campaign's"
"$cli" benchmark --controller pd_jtf --suite suite.yaml --out card --workers 2 --no-figures > card.log 2>&1 ||
  fail "submitted: $(cat card.log)"
/usr/bin/python3 - <<'PY' || fail "scorecard"
import json
card = json.load(open("card/scorecard.json"))
e = card["entries"]
assert len(e) == 1 and e[0]["episodes"] == 3, e
assert sorted(p["b"] for p in e[0]["pairs"]) == ["nn_itsmc", "pid_smc"], e[0]["pairs"]
PY
echo "benchmark on the MuJoCo plant: reference rows = campaign rows, scorecard paired"
