#!/usr/bin/env bash
# Bad input under `mpirun -n 2 mrm-ftc campaign`, as without MPI: our one message (the threaded
# run's, word for word, printed once: by rank 0), exit code 2, no DIR and no state directory.
# The ranks split the pre-check (rank r checks episode 0 and the episodes e % 2 == r), so the
# first bad episode is put on rank 1's share (rank 0 must report it), on rank 0's, and at episode
# 0 (every rank's); and an error of rank 0's after the pre-check (--resume without a journal)
# must stop the other rank, which waits for work (it hung before); and a rank other than 0 that
# cannot load the campaign (its files are not rank 0's: here it is given another path) says so
# itself, with its rank, and every rank stops (rank 0 waited in the pre-check for it: it hung).
# Usage: campaign_mpi_bad_input.sh PATH/TO/mrm-ftc MPIEXEC SOURCE_DIR SCRATCH_DIR
set -euo pipefail
cli=$1 mpiexec=$2 src=$3 scratch=$4
rm -rf "$scratch" && mkdir -p "$scratch"
sed -e "s|duration: 2.0|duration: 0.05|" -e "s|robot: robots/|robot: $src/tests/fixtures/robots/|" \
  "$src/tests/fixtures/campaign_base.yaml" > "$scratch/base.yaml"
flags=()
if [ -n "${LSAN_OPTIONS:-}" ]; then
  # Under LeakSanitizer, as in campaign_mpi.sh: OpenMPI's own finalize-time leaks are attributed
  # to its libraries and suppressed by name (scripts/sanitizer_suppressions/lsan.supp).
  export OMPI_MCA_mca_base_component_disable_dlclose=1 LSAN_OPTIONS="$LSAN_OPTIONS:fast_unwind_on_malloc=0"
fi
[ "$(id -u)" -eq 0 ] && flags+=(--allow-run-as-root)
flags+=(--oversubscribe)
fail() { echo "campaign_mpi_bad_input: $*"; exit 1; }

# A campaign whose link masses are negative (rejected) in about 30 % of the episodes.
campaign() {  # campaign SEED > FILE
  cat <<YAML
base: base.yaml
controllers: [nn_itsmc, pid_smc]
episodes: 16
seed: $1
vary:
  faults[0].at: { uniform: [0.01, 0.04] }
  robot.modules[2].link.mass: { uniform: [-0.5, 1.2] }
YAML
}

# check_bad NAME SEED PARITY: the first bad episode of seed SEED is even/odd/zero (the share it
# is on); the MPI run prints the threaded run's message once, exits 2 and writes nothing.
check_bad() {
  local name=$1 seed=$2 want=$3 file="$scratch/$1.yaml" rc=0
  campaign "$seed" > "$file"
  "$cli" campaign "$file" --out "$scratch/$name.threads" --workers 2 --no-figures > /dev/null 2> "$scratch/$name.threads.err" ||
    rc=$?
  [ "$rc" -eq 2 ] || fail "$name: the threaded run exited $rc, not 2"
  local msg first
  msg=$(cat "$scratch/$name.threads.err")
  [ "$(wc -l <<< "$msg")" -eq 1 ] || fail "$name: the threaded run printed more than one line: $msg"
  first=$(sed -n 's/.*(episode \([0-9]*\),.*/\1/p' <<< "$msg")
  case $want in
    zero) [ "$first" -eq 0 ] ;;
    even) [ "$first" -gt 0 ] && [ $((first % 2)) -eq 0 ] ;;
    odd) [ $((first % 2)) -eq 1 ] ;;
  esac || fail "$name: seed $seed's first bad episode is $first, not on the share tested ($want)"
  rc=0
  timeout 120 "$mpiexec" "${flags[@]}" -n 2 "$cli" campaign "$file" --out "$scratch/$name.mpi" --no-figures \
    > "$scratch/$name.mpi.out" 2> "$scratch/$name.mpi.err" || rc=$?
  [ "$rc" -eq 2 ] || { cat "$scratch/$name.mpi.err"; fail "$name: mpirun exited $rc, not 2"; }
  # mpirun adds its own framed notes; ours are the lines naming the campaign file.
  local ours
  ours=$(grep -F "$file" "$scratch/$name.mpi.err" "$scratch/$name.mpi.out" -h || true)
  [ "$ours" == "$msg" ] || fail "$name: under MPI the message was
$ours
not (once)
$msg"
  [ ! -e "$scratch/$name.mpi" ] && [ ! -e "$scratch/.$name.mpi.mrm-campaign" ] || fail "$name: partial output"
  echo "campaign_mpi_bad_input: $name: episode $first, one message, exit 2, no output"
}
check_bad on_rank_1 1 odd
check_bad on_rank_0 9 even
check_bad at_episode_0 5 zero

# Rank 0 fails after the pre-check passed: the other rank is told to stop (timeout: it hung).
sed 's/-0.5, 1.2/0.6, 1.2/' "$scratch/on_rank_1.yaml" > "$scratch/good.yaml"
rc=0
timeout 120 "$mpiexec" "${flags[@]}" -n 2 "$cli" campaign "$scratch/good.yaml" --out "$scratch/resume" --resume \
  --no-figures > "$scratch/resume.out" 2> "$scratch/resume.err" || rc=$?
[ "$rc" -eq 2 ] || { cat "$scratch/resume.err"; fail "--resume without a journal: mpirun exited $rc, not 2"; }
[ "$(grep -c "found no journal" "$scratch/resume.err")" -eq 1 ] || { cat "$scratch/resume.err"; fail "--resume: not one message"; }
[ ! -e "$scratch/resume" ] || fail "--resume: partial output"
echo "campaign_mpi_bad_input: --resume without a journal: one message, exit 2, no output"

# Rank 1 cannot load the campaign (an MPMD launch gives it a path that does not exist): its own
# message, once, with its rank in front; exit 2; no output (timeout: rank 0 waited for it).
rc=0
timeout 120 "$mpiexec" "${flags[@]}" -n 1 "$cli" campaign "$scratch/good.yaml" --out "$scratch/peer" --no-figures : \
  -n 1 "$cli" campaign "$scratch/nowhere.yaml" --out "$scratch/peer" --no-figures \
  > "$scratch/peer.out" 2> "$scratch/peer.err" || rc=$?
[ "$rc" -eq 2 ] || { cat "$scratch/peer.err"; fail "rank 1 without the campaign: mpirun exited $rc, not 2"; }
ours=$(grep -hF "nowhere.yaml" "$scratch/peer.err" "$scratch/peer.out" || true)
[ "$(wc -l <<< "$ours")" -eq 1 ] && [[ $ours == "rank 1 of 2 ("*"): $scratch/nowhere.yaml: "* ]] ||
  { cat "$scratch/peer.err"; fail "rank 1 without the campaign: not one message of rank 1's: $ours"; }
[ ! -e "$scratch/peer" ] || fail "rank 1 without the campaign: partial output"
echo "campaign_mpi_bad_input: a rank without the campaign: its message, exit 2, no output"
