#!/usr/bin/env bash
# The plugin example in CI: examples/plugins/campaign.yaml with the example plugin as built
# (PLUGIN), run by mrm-ftc; the plugin's rows must equal the built-in pd_jtf's field for field
# (the same law on the same draws), and every row must be a finished, non-diverged episode.
# Usage: check_plugin_campaign.sh MRM_FTC SOURCE_DIR PLUGIN SCRATCH
set -euo pipefail
cli=$1 src=$2 lib=$3 scratch=$4
rm -rf "$scratch" && mkdir -p "$scratch"
cp "$src/examples/plugins/base.yaml" "$scratch/base.yaml"
sed "s|library: .*|library: $lib|" "$src/examples/plugins/campaign.yaml" > "$scratch/campaign.yaml"
"$cli" campaign "$scratch/campaign.yaml" --out "$scratch/out" --workers 2 --no-figures > "$scratch/log.txt"
csv="$scratch/out/episodes.csv"
rows=$(($(wc -l < "$csv") - 1))
[ "$rows" -eq 8 ] || { echo "expected 8 rows (4 episodes x 2 controllers), got $rows"; exit 1; }
# Each episode: the row of pd_tf with its controller column replaced equals pd_jtf's.
python3 - "$csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
by = {}
for r in rows:
    by.setdefault(r["episode"], {})[r["controller"]] = r
for e, rs in by.items():
    a, b = dict(rs["pd_jtf"]), dict(rs["pd_tf"])
    a.pop("controller"); b.pop("controller")
    if a != b:
        sys.exit(f"episode {e}: the plugin's row differs from pd_jtf's:\n{a}\n{b}")
    if a["diverged"] != "0":
        sys.exit(f"episode {e} diverged")
print(f"{len(by)} episodes: the plugin's rows equal pd_jtf's")
PY
