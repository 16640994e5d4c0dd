#!/usr/bin/env bash
# Campaign wall times through the command line, variants alternating round by round (the
# machine's load changes): 1 worker, 2 workers, 2 MPI ranks (1 worker each). Efficiency of a
# variant with p cores = T(1 worker) / (p T(variant)), both from the same round and build.
# With OLD_BUILD, the same for that build's 1 worker and 2 ranks in the same rounds (before and
# after a change, alternating), and no 2-worker run. Every round prints the 1-minute load average
# at its end and each variant's CPU time (user + system of all its processes, mpirun's included).
# Usage: bench/campaign_scaling.sh BUILD_DIR CAMPAIGN.yaml [ROUNDS [OLD_BUILD [RECORD.md]]]
# With RECORD.md (OLD_BUILD may be "-" for none), the output also replaces the block between
# "<!-- begin campaign_scaling.sh -->" and "<!-- end campaign_scaling.sh -->" in that file
# (MRM_RECORD_LABEL=NAME: the block NAME), dated, with the commit, the machine and the loads.
set -euo pipefail
build=$1 file=$2 rounds=${3:-3} old=${4:--} record=${5:-}
[ "$old" = "-" ] && old=
cli="$build/mrm-ftc"
out=$(mktemp -d)
report=$(mktemp)
trap 'rm -rf "$out" "$report"' EXIT
mpi_flags=(--oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi_flags+=(--allow-run-as-root)
here=$(cd "$(dirname "$0")/.." && pwd)
run() {  # run NAME COMMAND...: prints "wall cpu" seconds; keeps NAME's episodes.csv
  local t0 t1
  t0=$(date +%s.%N)
  /usr/bin/time -o "$out/time" -f "%U %S" "$@" --out "$out/$name" --no-figures > /dev/null 2> "$out/err" ||
    { cat "$out/err" >&2; exit 1; }
  t1=$(date +%s.%N)
  awk -v a="$t0" -v b="$t1" '{ printf "%.3f %.2f\n", b - a, $1 + $2 }' "$out/time"
}
eff() { awk -v t1="$1" -v t="$2" -v p="$3" 'BEGIN { printf "%.1f", 100 * t1 / (p * t) }'; }
{
  echo "campaign_scaling.sh: $file, $rounds rounds; commit $(git -C "$here" rev-parse --short HEAD)$(git -C "$here" diff --quiet HEAD -- src app include || echo '+changes'); $($cli --version | head -1)"
  echo "machine: $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1), $(nproc) cores; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  if [ -n "$old" ]; then echo "OLD_BUILD: $old ($($old/mrm-ftc --version | head -1))"; fi
} | tee "$report"
effs=() old_effs=()
for r in $(seq 1 "$rounds"); do
  read -r t1 c1 < <(name=w1 run "$cli" campaign "$file" --workers 1)
  if [ -z "$old" ]; then
    read -r t2 c2 < <(name=w2 run "$cli" campaign "$file" --workers 2)
  fi
  read -r tm cm < <(name=mpi run mpirun "${mpi_flags[@]}" -n 2 "$cli" campaign "$file")
  cmp -s "$out/w1/episodes.csv" "$out/mpi/episodes.csv" || { echo "episodes.csv differ between the variants"; exit 1; }
  line=$(printf "round %d: 1 worker %.2f s (CPU %.2f s)" "$r" "$t1" "$c1")
  if [ -z "$old" ]; then
    cmp -s "$out/w1/episodes.csv" "$out/w2/episodes.csv" || { echo "episodes.csv differ between the variants"; exit 1; }
    line+=$(printf ", 2 workers %.2f s (efficiency %s %%)" "$t2" "$(eff "$t1" "$t2" 2)")
  fi
  line+=$(printf ", 2 ranks %.2f s (CPU %.2f s, efficiency %s %%)" "$tm" "$cm" "$(eff "$t1" "$tm" 2)")
  effs+=("$(eff "$t1" "$tm" 2)")
  if [ -n "$old" ]; then
    read -r o1 oc1 < <(name=ow1 run "$old/mrm-ftc" campaign "$file" --workers 1)
    read -r om ocm < <(name=ompi run mpirun "${mpi_flags[@]}" -n 2 "$old/mrm-ftc" campaign "$file")
    cmp -s "$out/w1/episodes.csv" "$out/ompi/episodes.csv" || { echo "episodes.csv differ between the builds"; exit 1; }
    line+=$(printf "; OLD: 1 worker %.2f s (CPU %.2f s), 2 ranks %.2f s (CPU %.2f s, efficiency %s %%)" \
      "$o1" "$oc1" "$om" "$ocm" "$(eff "$o1" "$om" 2)")
    old_effs+=("$(eff "$o1" "$om" 2)")
  fi
  echo "$line; load $(cut -d' ' -f1 /proc/loadavg)" | tee -a "$report"
done
span() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { printf "median %.1f %%, range %.1f-%.1f %%", (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2), v[1], v[NR] }'; }
{
  echo "2 ranks' efficiency: $(span "${effs[@]}")"
  if [ -n "$old" ]; then echo "OLD 2 ranks' efficiency: $(span "${old_effs[@]}")"; fi
  echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
} | tee -a "$report"
if [ -n "$record" ]; then
  label=${MRM_RECORD_LABEL:-campaign_scaling.sh}
  python3 "$here/bench/record_block.py" "$record" "$label" "$report" bench/campaign_scaling.sh
fi
