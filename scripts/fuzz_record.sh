#!/usr/bin/env bash
# Runs one fuzz target alone through scripts/fuzz.sh (one process, -jobs not used: the machine is
# shared) and writes what the run did into docs/fuzzing.md's block "fuzz_record.sh/TARGET":
# the command, the date, the commit, the executions, the final coverage and the findings.
#   scripts/fuzz_record.sh BUILD TARGET [SECONDS=600]
# A run with a finding is recorded too (and the script fails).
set -uo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/fuzz_record.sh BUILD TARGET [SECONDS]}
target=${2:?usage: scripts/fuzz_record.sh BUILD TARGET [SECONDS]}
seconds=${3:-600}
start=$(date -u +"%Y-%m-%d %H:%M UTC")
commit=$(git rev-parse --short HEAD)$(git diff --quiet HEAD -- src include fuzz || echo "+uncommitted changes")
MRM_FUZZ_ONLY=$target scripts/fuzz.sh "$build" "$seconds"
status=$?
log="$build/fuzz-$target.log"
stat() { grep -E "^stat::$1:" "$log" | awk '{print $2}' | tail -n 1; }
last=$(grep -E '^#[0-9]+' "$log" | tail -n 1)
findings=$(ls "$build/fuzz-findings/$target" 2>/dev/null | tr '\n' ' ')
report=$(mktemp)
{
  echo "target:     $target"
  echo "command:    MRM_FUZZ_ONLY=$target scripts/fuzz.sh $build $seconds  (one process; -timeout=10 -rss_limit_mb=2048)"
  echo "started:    $start, commit $commit"
  echo "executions: $(stat number_of_executed_units) ($(stat average_exec_per_sec) per s), peak RSS $(stat peak_rss_mb) MB"
  echo "last line:  $last"
  echo "result:     $([ $status -eq 0 ] && echo "no finding" || echo "FINDINGS: ${findings:-see $log}")"
} >"$report"
cat "$report"
python3 bench/record_block.py docs/fuzzing.md "fuzz_record.sh/$target" "$report" scripts/fuzz_record.sh
rm -f "$report"
exit $status
