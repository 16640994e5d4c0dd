#!/usr/bin/env bash
# Campaign wall times through the command line, variants alternating round by round (the
# machine's load changes): 1 worker, 2 workers, 2 MPI ranks (1 worker each). Efficiency of a
# variant with p cores = T(1 worker) / (p T(variant)), both from the same round.
# Usage: bench/campaign_scaling.sh BUILD_DIR CAMPAIGN.yaml [ROUNDS]
set -euo pipefail
build=$1 file=$2 rounds=${3:-3}
cli="$build/mrm-ftc"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpi_flags=(--oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi_flags+=(--allow-run-as-root)
wall() {  # wall seconds of a command
  local t0 t1
  t0=$(date +%s.%N)
  "$@" > /dev/null 2>&1
  t1=$(date +%s.%N)
  awk "BEGIN { print $t1 - $t0 }"
}
for r in $(seq 1 "$rounds"); do
  t1=$(wall "$cli" campaign "$file" --out "$out/w1" --workers 1 --no-figures)
  t2=$(wall "$cli" campaign "$file" --out "$out/w2" --workers 2 --no-figures)
  tm=$(wall mpirun "${mpi_flags[@]}" -n 2 "$cli" campaign "$file" --out "$out/mpi" --no-figures)
  cmp -s "$out/w1/episodes.csv" "$out/w2/episodes.csv" && cmp -s "$out/w1/episodes.csv" "$out/mpi/episodes.csv" ||
    { echo "episodes.csv differ between the variants"; exit 1; }
  printf "round %d: 1 worker %.2f s, 2 workers %.2f s (efficiency %.1f %%), 2 ranks %.2f s (efficiency %.1f %%); load %s\n" \
    "$r" "$t1" "$t2" "$(awk "BEGIN { print 100 * $t1 / (2 * $t2) }")" "$tm" "$(awk "BEGIN { print 100 * $t1 / (2 * $tm) }")" \
    "$(cut -d' ' -f1 /proc/loadavg)"
done
