#!/usr/bin/env bash
# Everything a campaign command costs that is not its episodes' own stepping (start-up, loading,
# the validation pass, each episode's set-up, writing), measured from outside as a user runs it:
# `mrm-ftc campaign FILE --out DIR --workers 1 --no-figures` on the campaign as it is (its base's
# duration T) and on a copy whose base runs T/100. With N runs (episodes x controllers) and C(d)
# the command's CPU time (user + system; wall beside it) at duration d, stepping costs
#   r = (C(T) - C(T/100)) / (N (T - T/100))   per simulated second of one run, and
#   overhead = (C(T) - N T r) / C(T)          of the whole command at duration T.
# Rounds alternate the two durations (the machine's load changes).
# Then, when BUILD_DIR has bench/campaign_bench, the set-up of one run in process (its rounds).
# Usage: bench/campaign_overhead.sh BUILD_DIR CAMPAIGN.yaml [ROUNDS [RECORD.md]]
# With RECORD.md, the output also replaces the block between "<!-- begin campaign_overhead.sh -->"
# and "<!-- end campaign_overhead.sh -->" in that file (docs/performance.md), with the date
# (MRM_RECORD_LABEL=NAME: the block between "<!-- begin NAME -->" and "<!-- end NAME -->").
set -euo pipefail
build=$1 file=$2 rounds=${3:-3} record=${4:-}
cli="$build/mrm-ftc"
[[ -x $cli ]] || { echo "campaign_overhead.sh: no $cli" >&2; exit 1; }
dir=$(cd "$(dirname "$file")" && pwd)
base_rel=$(sed -n 's/^base:[[:space:]]*\([^[:space:]#]*\).*/\1/p' "$file")
[[ -n $base_rel ]] || { echo "campaign_overhead.sh: $file has no 'base:' line" >&2; exit 1; }
base="$dir/$base_rel"
duration=$(sed -n 's/.*duration:[[:space:]]*\([0-9.eE+-]*\).*/\1/p' "$base" | head -1)
[[ -n $duration ]] || { echo "campaign_overhead.sh: no 'duration:' in $base" >&2; exit 1; }
short=$(awk "BEGIN { print $duration / 100 }")
# The short copy sits beside the originals so that relative paths (robot, URDF) resolve the same.
short_base="$(dirname "$base")/.overhead_base_$$.yaml"
short_file="$dir/.overhead_campaign_$$.yaml"
out=$(mktemp -d)
report=$(mktemp)
trap 'rm -rf "$out" "$short_base" "$short_file" "$report"' EXIT
sed "s/duration:[[:space:]]*$duration/duration: $short/" "$base" > "$short_base"
sed "s|^base:.*|base: $(realpath --relative-to="$dir" "$short_base")|" "$file" > "$short_file"

measure() {  # prints "cpu wall" seconds of one campaign command
  /usr/bin/time -o "$out/time" -f "%U %S %e" "$cli" campaign "$1" --out "$out/run" --workers 1 --no-figures \
    > /dev/null 2> "$out/err" || { cat "$out/err" >&2; exit 1; }
  awk '{ print $1 + $2, $3 }' "$out/time"
  rm -rf "$out/run"
}
# Runs = episodes x controllers, read from the campaign file (its one-line forms).
episodes=$(sed -n 's/^episodes:[[:space:]]*\([0-9]*\).*/\1/p' "$file")
controllers=$(sed -n 's/^controllers:[[:space:]]*\[\(.*\)\].*/\1/p' "$file" | awk -F, '{ print NF }')
[[ -n $episodes && -n $controllers ]] ||
  { echo "campaign_overhead.sh: $file needs 'episodes: N' and 'controllers: [...]' on one line each" >&2; exit 1; }
runs=$((episodes * controllers))
{
echo "campaign_overhead.sh: $file, $runs runs of $duration s and of $short s, 1 worker, $rounds rounds ($("$cli" --version 2>/dev/null || echo mrm-ftc))"
for r in $(seq 1 "$rounds"); do
  read -r c_long w_long < <(measure "$file")
  read -r c_short w_short < <(measure "$short_file")
  [[ -n ${c_long:-} && -n ${c_short:-} ]] || { echo "campaign_overhead.sh: a campaign command failed" >&2; exit 1; }
  awk -v r="$r" -v n="$runs" -v T="$duration" -v s="$short" -v cl="$c_long" -v cs="$c_short" \
      -v wl="$w_long" -v ws="$w_short" -v load="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN {
    rc = (cl - cs) / (n * (T - s)); rw = (wl - ws) / (n * (T - s))
    printf "round %d: CPU %.2f s (%.2f s short): overhead %.2f %% of the command (%.2f ms a run); wall %.2f s (%.2f s short): overhead %.2f %%; load %s\n",
      r, cl, cs, 100 * (cl - n * T * rc) / cl, 1e3 * (cl - n * T * rc) / n, wl, ws, 100 * (wl - n * T * rw) / wl, load }'
done
# Start-up alone: `mrm-ftc --help`, and mrm-ftc-tune's (it links pagmo2), 10 runs each; CPU time
# from getrusage of the children (microseconds; /usr/bin/time rounds to 10 ms).
/usr/bin/python3 - "$build" <<'PY'
import os, resource, statistics, subprocess, sys, time
for program in ("mrm-ftc", "mrm-ftc-tune"):
    path = os.path.join(sys.argv[1], program)
    if not os.access(path, os.X_OK):
        continue
    cpu, wall = [], []
    for _ in range(10):
        r0, t0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
        subprocess.run([path, "--help"], stdout=subprocess.DEVNULL, check=True)
        t1, r1 = time.perf_counter(), resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu.append(r1.ru_utime + r1.ru_stime - r0.ru_utime - r0.ru_stime)
        wall.append(t1 - t0)
    print("start-up of %s --help: median %.1f ms CPU, %.0f ms wall (10 runs)" % (program, 1e3 * statistics.median(cpu), 1e3 * statistics.median(wall)))
PY
# The same in process (bench/campaign_bench: thread CPU time of one run's set-up and loop).
if [[ -x $build/bench/campaign_bench ]]; then
  echo "in process: $build/bench/campaign_bench $file --episodes 12 --rounds 2 --single 3"
  "$build/bench/campaign_bench" "$file" --episodes 12 --rounds 2 --single 3 | grep '^round' | sed 's/; 1 worker.*//'
fi
} | tee "$report"
[[ -z $record ]] || /usr/bin/python3 "$(dirname "$0")/record_block.py" "$record" "${MRM_RECORD_LABEL:-campaign_overhead.sh}" "$report" bench/campaign_overhead.sh
