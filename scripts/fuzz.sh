#!/usr/bin/env bash
# Runs the libFuzzer targets of a fuzz build (-DMRM_BUILD_FUZZ=ON) side by side for a while: the
# seeds in fuzz/corpus/ are read, new inputs go to BUILD/fuzz-corpus/TARGET (the source tree is
# not written), a finding goes to BUILD/fuzz-findings/TARGET/ and makes the script fail.
#   scripts/fuzz.sh BUILD [SECONDS_PER_TARGET=30] [more libFuzzer flags...]
# A finding is any crash, uncaught exception other than mrm::InputError, sanitizer report,
# input slower than 10 s (-timeout) or a process above 2 GB (-rss_limit_mb). docs/fuzzing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/fuzz.sh BUILD [SECONDS_PER_TARGET] [libFuzzer flags...]}
seconds=${2:-30}
shift $(( $# >= 2 ? 2 : 1 ))
# target:seed directories (comma-separated, in fuzz/corpus/):dictionary
targets=(fuzz_scenario_loader:scenarios:yaml_keys fuzz_robot_loader:robots:yaml_keys fuzz_expression:expressions:expression
  fuzz_urdf:urdf_files,urdf:urdf)
# MRM_FUZZ_ONLY=NAME runs that target alone (scripts/fuzz_record.sh).
if [ -n "${MRM_FUZZ_ONLY:-}" ]; then
  selected=()
  for entry in "${targets[@]}"; do [ "${entry%%:*}" = "$MRM_FUZZ_ONLY" ] && selected+=("$entry"); done
  [ ${#selected[@]} -eq 1 ] || { echo "fuzz.sh: no target $MRM_FUZZ_ONLY" >&2; exit 1; }
  targets=("${selected[@]}")
fi
declare -A pid
for entry in "${targets[@]}"; do
  IFS=: read -r name seeds dict <<<"$entry"
  exe="$build/fuzz/$name"
  [ -x "$exe" ] || { echo "fuzz.sh: $exe not built (configure with -DMRM_BUILD_FUZZ=ON)" >&2; exit 1; }
  mkdir -p "$build/fuzz-corpus/$name" "$build/fuzz-findings/$name"
  echo "-- $name: ${seconds} s (log: $build/fuzz-$name.log)"
  seed_dirs=()
  for s in ${seeds//,/ }; do seed_dirs+=("fuzz/corpus/$s"); done
  "$exe" "$build/fuzz-corpus/$name" "${seed_dirs[@]}" -dict="fuzz/dict/$dict.dict" -max_total_time="$seconds" \
    -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$build/fuzz-findings/$name/" "$@" \
    >"$build/fuzz-$name.log" 2>&1 &
  pid[$name]=$!
done
status=0
for entry in "${targets[@]}"; do
  name=${entry%%:*}
  log="$build/fuzz-$name.log"
  if wait "${pid[$name]}"; then
    echo "-- $name: no finding; $(grep -E '^#[0-9]+' "$log" | tail -n 1)"
    grep -E "^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)" "$log" | tr '\n' ' '; echo
  else
    echo "fuzz.sh: $name FOUND SOMETHING (the input is in $build/fuzz-findings/$name/):" >&2
    grep -E -A 30 "ERROR: |runtime error|terminate called|Deadly signal|ALARM|out-of-memory|fuzz: " "$log" | head -n 60 >&2 \
      || tail -n 40 "$log" >&2
    status=1
  fi
done
exit $status
