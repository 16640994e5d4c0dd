#!/usr/bin/env bash
# The MPI path: `mpirun -n 2 mrm-ftc campaign` writes the same episodes.csv bytes as the threaded
# run (and the same summary), rank 0 alone writing DIR.
# Usage: campaign_mpi.sh PATH/TO/mrm-ftc MPIEXEC SOURCE_DIR SCRATCH_DIR
set -euo pipefail
cli=$1 mpiexec=$2 src=$3 scratch=$4
rm -rf "$scratch" && mkdir -p "$scratch"
# The acceptance base, shortened to 0.3 s, and a campaign of every distribution kind.
sed -e "s|duration: 2.0|duration: 0.3|" -e "s|robot: robots/|robot: $src/tests/fixtures/robots/|" \
  "$src/tests/fixtures/campaign_base.yaml" > "$scratch/base.yaml"
cat > "$scratch/c.yaml" <<'YAML'
base: base.yaml
controllers: [nn_itsmc, pid_smc, nftsmc]
episodes: 16
seed: 5
vary:
  faults[0].joint: { choice: [1, 2, 3] }
  faults[0].at: { uniform: [0.05, 0.25] }
  parameters.A: { normal: [0.25, 0.05] }
  robot.modules[2].link.mass: { uniform: [0.6, 1.2] }
  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }
YAML
flags=()
if [ -n "${LSAN_OPTIONS:-}" ]; then
  # Under LeakSanitizer (scripts/test_sanitizers.sh): OpenMPI's components stay loaded and stacks
  # are unwound fully, so that its own finalize-time leaks are attributed to its libraries and
  # suppressed by name (scripts/sanitizer_suppressions/lsan.supp), and any of ours still fails.
  export OMPI_MCA_mca_base_component_disable_dlclose=1 LSAN_OPTIONS="$LSAN_OPTIONS:fast_unwind_on_malloc=0"
fi
[ "$(id -u)" -eq 0 ] && flags+=(--allow-run-as-root)
flags+=(--oversubscribe)
"$cli" campaign "$scratch/c.yaml" --out "$scratch/threads" --workers 2 --no-figures > /dev/null
"$mpiexec" "${flags[@]}" -n 2 "$cli" campaign "$scratch/c.yaml" --out "$scratch/mpi" --no-figures > "$scratch/mpi.log" 2>&1 ||
  { cat "$scratch/mpi.log"; exit 1; }
grep -q "x 2 ranks" "$scratch/mpi.log" || { echo "not run on 2 ranks:"; cat "$scratch/mpi.log"; exit 1; }
cmp "$scratch/threads/episodes.csv" "$scratch/mpi/episodes.csv"
cmp "$scratch/threads/summary.json" "$scratch/mpi/summary.json"
echo "campaign_mpi: 2 ranks give the threaded run's bytes ($(($(wc -l < "$scratch/mpi/episodes.csv") - 1)) rows)"
