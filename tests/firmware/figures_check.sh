#!/usr/bin/env bash
# The figures' script of docs/embedded.md (scripts/embedded_figures.sh) in its --short form (every
# run cut to 0.2 s): every replay and PIL run it makes succeeds, and the report it writes from them
# has its tables (the CI-short version of the long run that writes the shipped page).
source "$(dirname "$0")/common.sh"
MRM_FTC=$cli bash "$source_dir/scripts/embedded_figures.sh" "$scratch/out" --short > "$scratch/log" 2>&1 ||
  { fail "embedded_figures.sh --short failed:"; tail -20 "$scratch/log"; exit 1; }
doc="$scratch/out/embedded.md"
[[ -f $doc ]] || { fail "no $doc"; exit 1; }
grep -q "This is a --short run" "$doc" || fail "the short report does not say it is one"
n=$(find "$scratch/out/replay" -name replay.json | wc -l)
[[ $n -eq 48 ]] || fail "$n replays, expected 48 (2 scenarios x 4 controllers x 3 joints x 2 targets)"
n=$(find "$scratch/out/pil" -name pil.json | wc -l)
[[ $n -eq 9 ]] || fail "$n PIL runs, expected 9"
for c in nn_itsmc pid_smc nftsmc pd_jtf; do
  grep -q "^| $c | Cortex-M4F (float) | " "$doc" || fail "no M4F instruction row for $c"
  grep -q "^| paper fault | $c | " "$doc" || fail "no replay row for $c"
done
grep -q "^| panda_fault_m4f | Cortex-M4F | 7 |" "$doc" || fail "no Panda PIL row"
[[ $status -eq 0 ]] && echo "figures_check: the --short figures and their report are complete"
exit $status
