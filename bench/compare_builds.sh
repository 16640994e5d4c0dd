#!/usr/bin/env bash
# Two builds' speed in one sitting, alternating round by round (the machine's load changes), on
# the figures docs/performance.md keeps: one plant step (bench_plant PlantStep/mrm3_viscous, ns),
# one closed-loop period (bench_plant ClosedLoopPeriod, ns), the 20 s paper scenario through the
# command line (`simulate scenarios/paper_no_fault.yaml`: summary.json's wall_time_s and the
# command's CPU time) and campaign throughput (`campaign FILE --workers 2 --no-figures`: the
# command's CPU time per run, and its wall time). Prints each round and the medians, new/old.
# Usage: bench/compare_builds.sh OLD_BUILD NEW_BUILD [ROUNDS [CAMPAIGN.yaml [RECORD.md]]]
# With RECORD.md, the output replaces the block between "<!-- begin compare_builds.sh -->" and
# "<!-- end compare_builds.sh -->" in that file, with the date and the load.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/.."
old=$1 new=$2 rounds=${3:-3} campaign=${4:-tests/fixtures/campaigns/fault_robustness.yaml} record=${5:-}
for b in "$old" "$new"; do
  [[ -x $b/mrm-ftc && -x $b/bench/bench_plant ]] || { echo "compare_builds.sh: $b needs mrm-ftc and bench/bench_plant" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

bench_ns() {  # BUILD FILTER: median CPU time (ns) of 5 repetitions (CPU: the machine is shared)
  "$1/bench/bench_plant" --benchmark_filter="^$2\$" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_format=json 2> /dev/null |
    /usr/bin/python3 -c 'import json, sys
r = [b for b in json.load(sys.stdin)["benchmarks"] if b.get("aggregate_name") == "median"]
if not r:
    print("missing")  # this build has no such benchmark (an older tree): the row says so
    sys.exit()
scale = {"ns": 1, "us": 1e3, "ms": 1e6}[r[0]["time_unit"]]
print("%.1f" % (r[0]["cpu_time"] * scale))'
}
simulate() {  # BUILD: "wall_time_s cpu_s" of the 20 s paper scenario
  /usr/bin/time -o "$work/t" -f "%U %S" "$1/mrm-ftc" simulate scenarios/paper_no_fault.yaml --out "$work/sim" > /dev/null
  /usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["wall_time_s"], end=" ")' "$work/sim/summary.json"
  awk '{ print $1 + $2 }' "$work/t"
  rm -rf "$work/sim"
}
campaign() {  # BUILD: "wall_s cpu_s" of the campaign on 2 workers
  /usr/bin/time -o "$work/t" -f "%e %U %S" "$1/mrm-ftc" campaign "$campaign" --out "$work/camp" --workers 2 --no-figures \
    > /dev/null 2>&1
  awk '{ print $1, $2 + $3 }' "$work/t"
  rm -rf "$work/camp"
}

report="$work/report"
{
  echo "compare_builds.sh: old $old ($("$old/mrm-ftc" --version 2> /dev/null || echo "no --version")), new $new ($("$new/mrm-ftc" --version 2> /dev/null || echo "no --version")), $rounds rounds, $(nproc) cores"
  for r in $(seq 1 "$rounds"); do
    for side in old new; do
      b=${!side}
      step=$(bench_ns "$b" PlantStep/mrm3_viscous)
      period=$(bench_ns "$b" ClosedLoopPeriod)
      read -r sim_wall sim_cpu < <(simulate "$b")
      read -r camp_wall camp_cpu < <(campaign "$b")
      printf "round %d %s: PlantStep/mrm3_viscous %s ns, ClosedLoopPeriod %s ns, paper_no_fault %s s (CPU %s s), campaign wall %s s (CPU %s s); load %s\n" \
        "$r" "$side" "$step" "$period" "$sim_wall" "$sim_cpu" "$camp_wall" "$camp_cpu" "$(cut -d' ' -f1 /proc/loadavg)"
    done
  done | tee "$work/rounds"
  /usr/bin/python3 - "$work/rounds" <<'PY'
import re, statistics, sys
keys = ["PlantStep/mrm3_viscous", "ClosedLoopPeriod", "paper_no_fault", "paper_no_fault CPU", "campaign wall", "campaign CPU"]
vals = {"old": {k: [] for k in keys}, "new": {k: [] for k in keys}}
# Each figure by its own pattern, so that a benchmark one build lacks ("missing") shifts no other.
num = r"(\d+\.?\d*(?:e[-+]?\d+)?|missing)"
pattern = {"PlantStep/mrm3_viscous": r"PlantStep/mrm3_viscous " + num + " ns", "ClosedLoopPeriod": r"ClosedLoopPeriod " + num + " ns",
           "paper_no_fault": r"paper_no_fault " + num + " s", "paper_no_fault CPU": r"paper_no_fault [^(]*\(CPU " + num + " s",
           "campaign wall": r"campaign wall " + num + " s", "campaign CPU": r"campaign wall [^(]*\(CPU " + num + " s"}
for line in open(sys.argv[1]):
    side = line.split()[2].rstrip(":")
    for k in keys:
        m = re.search(pattern[k], line)
        if m and m.group(1) != "missing":
            vals[side][k].append(float(m.group(1)))
for k in keys:
    if not vals["old"][k] or not vals["new"][k]:
        print(f"median {k}: " + ", ".join(f"{s} " + (f"{statistics.median(vals[s][k]):.4g}" if vals[s][k] else "missing")
                                          for s in ("old", "new")))
        continue
    o, n = statistics.median(vals["old"][k]), statistics.median(vals["new"][k])
    print(f"median {k}: old {o:.4g}, new {n:.4g}, new/old {n / o:.3f}")
PY
} | tee "$report"
[[ -z $record ]] || /usr/bin/python3 "$here/record_block.py" "$record" compare_builds.sh "$report" bench/compare_builds.sh
