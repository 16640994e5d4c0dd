#!/usr/bin/env bash
# Episodes in lockstep against one at a time (docs/performance.md, "Episodes in lockstep"):
# `mrm-ftc campaign FILE --workers 1 --no-figures --lanes L` for L = 1, 4 and the dispatched
# width, alternating round by round (the machine's load changes), on the robustness campaign
# fixture (mrm3, 40 episodes x 3 controllers x 2 s) and a UR5 fault campaign
# (bench/ur5_fault_campaign.yaml). Per run: the command's CPU time (user + sys; the machine is
# shared, CPU time is what one core spent), and episodes.csv compared with the --lanes 1 run's
# bytes (a difference stops the script). Prints the medians as episodes per second per core,
# the ratio to --lanes 1, and the load average before and after.
# Usage: bench/lanes_throughput.sh BUILD [ROUNDS [RECORD.md]]
# With RECORD.md, the report replaces the block "<!-- begin lanes_throughput.sh -->" ...
# "<!-- end lanes_throughput.sh -->" in that file (bench/record_block.py).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/.."
build=$1 rounds=${2:-3} record=${3:-}
exe=$build/mrm-ftc
[[ -x $exe ]] || { echo "lanes_throughput.sh: no $exe" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
campaigns=(tests/fixtures/campaigns/fault_robustness.yaml bench/ur5_fault_campaign.yaml)
width=$("$exe" campaign "${campaigns[1]}" --out "$work/probe" --workers 1 --no-figures --lanes 2 2> /dev/null |
  sed -n 's/.*(\([a-z0-9]*\): \([0-9]*\) doubles per instruction).*/\2 \1/p')
read -r w isa <<< "$width"
[[ -n ${w:-} ]] || { echo "lanes_throughput.sh: mrm-ftc did not name its lane width" >&2; exit 1; }
lane_counts=(1 4 "$w")
[[ $w == 4 ]] && lane_counts=(1 2 4)
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
declare -A cpu
for ((r = 1; r <= rounds; r++)); do
  for c in "${campaigns[@]}"; do
    for L in "${lane_counts[@]}"; do
      /usr/bin/time -o "$work/t" -f "%U %S" "$exe" campaign "$c" --out "$work/out$L" --workers 1 --no-figures \
        --lanes "$L" > /dev/null 2>&1
      cpu[$c,$L]+="$(awk '{print $1 + $2}' "$work/t") "
      if [[ $L != 1 ]] && ! cmp -s "$work/out1/episodes.csv" "$work/out$L/episodes.csv"; then
        echo "lanes_throughput.sh: $c: episodes.csv with --lanes $L differs from --lanes 1" >&2
        exit 1
      fi
    done
  done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
# The plant's share of one closed-loop period (scalar path): one RK4 step of mrm3 (rotor coupling,
# full friction) against one period of scenarios/paper_no_fault.yaml on mrm3 (nn_itsmc on every
# joint), bench_plant's median CPU times. The period also evaluates the plant at the sensor sample
# and actuates, so the step is a lower bound of the plant's part.
bench_ns() {
  "$build/bench/bench_plant" --benchmark_filter="^$1\$" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    --benchmark_format=json 2> /dev/null | /usr/bin/python3 -c 'import json, sys
r = [b for b in json.load(sys.stdin)["benchmarks"] if b.get("aggregate_name") == "median"][0]
print("%.0f" % (r["cpu_time"] * {"ns": 1, "us": 1e3, "ms": 1e6}[r["time_unit"]]))'
}
share=""
if [[ -x $build/bench/bench_plant ]]; then
  step=$(bench_ns PlantStep/mrm3) period_ms=$(bench_ns ClosedLoopPeriod)
  # ClosedLoopPeriod's iteration is 0.1 s of the scenario: 1,000 periods.
  period=$(awk -v p="$period_ms" 'BEGIN {printf "%.0f", p / 1000}')
  share="Scalar path: one RK4 plant step of mrm3 $step ns, one closed-loop period (paper scenario, nn_itsmc) $period ns: the step alone is $(awk -v a="$step" -v b="$period" 'BEGIN {printf "%.0f", 100 * a / b}') % of the period."
fi
{
  echo "mrm-ftc campaign FILE --workers 1 --no-figures --lanes L, $rounds rounds alternating; median CPU s"
  echo "(user + sys) per run; episodes.csv of every run bitwise that of --lanes 1."
  echo "Commit $(git rev-parse --short HEAD). Lane width dispatched: $w doubles ($isa)."
  echo "Load average before: $load_before, after: $load_after."
  [[ -n $share ]] && echo "$share"
  echo
  echo "An episode is one draw run with every controller of the file (40 x 3 runs of 2 s; 8 x 2 of 1 s)."
  printf '%-46s %6s %8s %14s %8s\n' campaign lanes "CPU s" "episodes/s/core" "vs 1"
  for c in "${campaigns[@]}"; do
    episodes=$(grep -o 'episodes: [0-9]*' "$c" | head -1 | awk '{print $2}')
    base=""
    for L in "${lane_counts[@]}"; do
      med=$(tr ' ' '\n' <<< "${cpu[$c,$L]}" | grep . | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
      [[ -z $base ]] && base=$med
      printf '%-46s %6s %8.2f %14.2f %7.2fx\n' "$c" "$L" "$med" "$(awk -v e="$episodes" -v s="$med" 'BEGIN {print e / s}')" \
        "$(awk -v b="$base" -v s="$med" 'BEGIN {print b / s}')"
    done
  done
} > "$work/report"
cat "$work/report"
[[ -n $record ]] && /usr/bin/python3 bench/record_block.py "$record" lanes_throughput.sh "$work/report" bench/lanes_throughput.sh
exit 0
