#!/usr/bin/env bash
# The parts of an MPI campaign's fixed cost on 2 ranks, before and after issue 23 item 4, rounds
# alternating (the machine's load changes; the 1-minute load average ends every line):
#   launcher   `mpirun -n 2 /bin/true`: mpirun starting and reaping two processes;
#   MPI        bench/mpi_costs under mpirun with OpenMPI's default selection of its messaging
#              layer (before) and with ob1 (after: what mrm-ftc asks for): MPI_Init_thread and
#              MPI_Finalize, the pre-check of all episodes (before: every rank) and of a rank's
#              share (after), loading the campaign file, one message's round trip.
# Usage: bench/mpi_fixed_cost.sh BUILD_DIR CAMPAIGN.yaml [ROUNDS [RECORD.md]]
# With RECORD.md, the output also replaces the block "<!-- begin mpi_fixed_cost.sh -->" ...
# "<!-- end mpi_fixed_cost.sh -->" of that file (bench/record_block.py), dated.
set -euo pipefail
build=$1 file=$2 rounds=${3:-3} record=${4:-}
probe="$build/bench/mpi_costs"
[[ -x $probe ]] || { echo "mpi_fixed_cost.sh: no $probe (cmake --build BUILD_DIR --target mpi_costs)" >&2; exit 1; }
here=$(cd "$(dirname "$0")/.." && pwd)
report=$(mktemp)
trap 'rm -f "$report"' EXIT
flags=(--oversubscribe)
[ "$(id -u)" -eq 0 ] && flags+=(--allow-run-as-root)
{
  echo "mpi_fixed_cost.sh: $file, $rounds rounds; commit $(git -C "$here" rev-parse --short HEAD); $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1), $(nproc) cores; load before $(cut -d' ' -f1 /proc/loadavg)"
  for r in $(seq 1 "$rounds"); do
    t0=$(date +%s.%N)
    mpirun "${flags[@]}" -n 2 /bin/true
    t1=$(date +%s.%N)
    echo "round $r: mpirun -n 2 /bin/true $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.3f", b - a }') s; load $(cut -d' ' -f1 /proc/loadavg)"
    for pml in default ob1; do
      if [ $pml = default ]; then
        out=$(env -u OMPI_MCA_pml mpirun "${flags[@]}" -n 2 "$probe" "$file" --messages 300)
      else
        out=$(OMPI_MCA_pml=ob1 mpirun "${flags[@]}" -n 2 "$probe" "$file" --messages 300)
      fi
      echo "  messaging layer $pml:"
      grep '^rank' <<< "$out" | sed 's/^/    /'
    done
  done
  echo "load after $(cut -d' ' -f1 /proc/loadavg)"
} | tee "$report"
if [ -n "$record" ]; then
  python3 "$here/bench/record_block.py" "$record" "${MRM_RECORD_LABEL:-mpi_fixed_cost.sh}" "$report" bench/mpi_fixed_cost.sh
fi
