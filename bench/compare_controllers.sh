#!/usr/bin/env bash
# Two builds' nn_itsmc update in one sitting, alternating round by round (the machine's load
# changes): bench_controllers' one-joint update (BM_NnItsmcUpdate, defaults; *Paper, the paper's
# gains) and the 3-joint arm's (BM_NnItsmcArmUpdate*: a DecentralizedController, one period of
# mrm3's controller), CPU time, median of 5 repetitions each. Prints each round with its load and
# the medians over the rounds, new/old, and the defaults' cost over the paper gains'.
# Both builds need the same bench/bench_controllers.cpp (the arm benchmarks).
# Usage: bench/compare_controllers.sh OLD_BUILD NEW_BUILD [ROUNDS [RECORD.md]]
#   (RECORD_LABEL=TEXT: record into the block "compare_controllers.sh TEXT", beside an earlier one)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
old=$1 new=$2 rounds=${3:-3} record=${4:-}
for b in "$old" "$new"; do
  [[ -x $b/bench/bench_controllers ]] || { echo "compare_controllers.sh: $b has no bench/bench_controllers" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
names=(BM_NnItsmcUpdate BM_NnItsmcUpdatePaper BM_NnItsmcArmUpdate BM_NnItsmcArmUpdatePaper)
filter="^($(IFS='|'; echo "${names[*]}"))\$"
{
  echo "compare_controllers.sh: old $old, new $new, $rounds rounds, CPU time per update (ns), median of 5 repetitions"
  echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; this script's tree at commit $(git -C "$(dirname "$0")" rev-parse --short HEAD 2> /dev/null || echo unknown)"
  for r in $(seq 1 "$rounds"); do
    for side in old new; do
      b=${!side}
      "$b/bench/bench_controllers" --benchmark_filter="$filter" --benchmark_repetitions=5 \
        --benchmark_report_aggregates_only=true --benchmark_format=json 2> /dev/null |
        /usr/bin/python3 -c 'import json, sys
r, side, load = sys.argv[1:]
rows = {b["run_name"]: b["cpu_time"] * {"ns": 1, "us": 1e3}[b["time_unit"]]
        for b in json.load(sys.stdin)["benchmarks"] if b.get("aggregate_name") == "median"}
print(f"round {r} {side}: " + ", ".join(f"{k} {v:.1f} ns" for k, v in rows.items()) + f"; load {load}")' \
          "$r" "$side" "$(cut -d' ' -f1 /proc/loadavg)"
    done
  done | tee "$work/rounds"
  /usr/bin/python3 - "$work/rounds" << 'PY'
import re, statistics, sys
vals = {}
for line in open(sys.argv[1]):
    side = line.split()[2].rstrip(":")
    for name, v in re.findall(r"(BM_\w+) ([\d.]+) ns", line):
        vals.setdefault(name, {}).setdefault(side, []).append(float(v))
med = {n: {s: statistics.median(v) for s, v in d.items()} for n, d in vals.items()}
for n, d in med.items():
    print(f"median {n}: old {d['old']:.1f}, new {d['new']:.1f}, new/old {d['new'] / d['old']:.3f}")
for side in ("old", "new"):
    one = med["BM_NnItsmcUpdate"][side] / med["BM_NnItsmcUpdatePaper"][side]
    arm = med["BM_NnItsmcArmUpdate"][side] / med["BM_NnItsmcArmUpdatePaper"][side]
    print(f"{side}: defaults / paper gains: one joint {one:.2f}, arm of 3 {arm:.2f}")
PY
} | tee "$work/report"
label="compare_controllers.sh${RECORD_LABEL:+ $RECORD_LABEL}"
[[ -z $record ]] || /usr/bin/python3 "$here/record_block.py" "$record" "$label" "$work/report" \
  bench/compare_controllers.sh
