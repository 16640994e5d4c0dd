#!/usr/bin/env bash
# The MPI path: `mpirun -n 2 mrm-ftc campaign` writes the same episodes.csv bytes as the threaded
# run (and the same summary), rank 0 alone writing DIR, with the ranks' episodes in lockstep
# batches or one at a time; and resumes a killed run to the same bytes.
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
grep -q "in lockstep batches of up to" "$scratch/mpi.log" || { echo "not run in lanes by default:"; cat "$scratch/mpi.log"; exit 1; }
echo "campaign_mpi: 2 ranks give the threaded run's bytes ($(($(wc -l < "$scratch/mpi/episodes.csv") - 1)) rows)"

# Lanes under MPI: one episode at a time (--lanes 1) and batches of 3 (so that some are cut short
# by the share) give the same bytes as the threaded run.
for lanes in 1 3; do
  "$mpiexec" "${flags[@]}" -n 2 "$cli" campaign "$scratch/c.yaml" --out "$scratch/mpi_l$lanes" --no-figures \
    --lanes "$lanes" > "$scratch/mpi_l$lanes.log" 2>&1 || { cat "$scratch/mpi_l$lanes.log"; exit 1; }
  cmp "$scratch/threads/episodes.csv" "$scratch/mpi_l$lanes/episodes.csv"
  cmp "$scratch/threads/summary.json" "$scratch/mpi_l$lanes/summary.json"
done
grep -q "in lockstep" "$scratch/mpi_l1.log" && { echo "--lanes 1 ran in lockstep:"; cat "$scratch/mpi_l1.log"; exit 1; }
echo "campaign_mpi: --lanes 1 and --lanes 3 on 2 ranks give the same bytes"

# Resume under MPI: a threaded run killed (-9) part way, then resumed on 2 ranks, gives the
# uninterrupted run's bytes (rank 0 reads the journal and hands out only the unfinished episodes).
sed -e "s|duration: 0.3|duration: 1.0|" "$scratch/base.yaml" > "$scratch/base_long.yaml"
sed -e "s|base: base.yaml|base: base_long.yaml|" -e "s|episodes: 16|episodes: 24|" "$scratch/c.yaml" > "$scratch/r.yaml"
"$cli" campaign "$scratch/r.yaml" --out "$scratch/r_full" --workers 2 --no-figures > /dev/null
"$cli" campaign "$scratch/r.yaml" --out "$scratch/r_cut" --workers 1 --no-figures > /dev/null 2>&1 &
pid=$!
journal="$scratch/.r_cut.mrm-campaign/journal"
for _ in $(seq 1 6000); do
  [ -f "$journal" ] && [ "$(wc -l < "$journal")" -ge 12 ] && break
  sleep 0.01
done
kill -9 "$pid"
wait "$pid" 2> /dev/null && { echo "the run ended before it was killed; nothing was tested"; exit 1; }
[ ! -e "$scratch/r_cut/episodes.csv" ] || { echo "the killed run wrote its outputs"; exit 1; }
"$mpiexec" "${flags[@]}" -n 2 "$cli" campaign "$scratch/r.yaml" --out "$scratch/r_cut" --resume --no-figures \
  > "$scratch/resume.log" 2>&1 || { cat "$scratch/resume.log"; exit 1; }
grep -q "x 2 ranks" "$scratch/resume.log" || { echo "not resumed on 2 ranks:"; cat "$scratch/resume.log"; exit 1; }
grep -Eq "resuming, ([1-9]|1[0-9]|2[0-3]) of 24 episodes already done" "$scratch/resume.log" ||
  { echo "not resumed part way:"; cat "$scratch/resume.log"; exit 1; }
cmp "$scratch/r_full/episodes.csv" "$scratch/r_cut/episodes.csv"
cmp "$scratch/r_full/summary.json" "$scratch/r_cut/summary.json"
echo "campaign_mpi: resumed on 2 ranks after kill -9: the uninterrupted bytes ($(grep -o 'resuming, [0-9]* of 24' "$scratch/resume.log"))"
