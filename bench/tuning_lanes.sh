#!/usr/bin/env bash
# The fair comparison's tuning in lockstep against one run at a time (docs/performance.md,
# "Tuning"): `mrm-ftc tune scenarios/fair_comparison/tuning.yaml --workers 2 --no-figures`
# with --lanes 1 and with the default (the dispatched width), alternating round by round (the
# machine's load changes). BUDGET: the evaluations per controller, 40 by default (the budget of
# scripts/fair_comparison.sh --short, the same sed on the same file), or `full` for the file's
# own (1,000). The held-out campaigns are cut from the file (HELD_OUT=1 keeps them): the figure
# is the tuning's. Per run: the wall and CPU time of the tuning (the command's "tuning took"
# line), the whole command's wall and CPU time (user + sys, /usr/bin/time), and the output
# directory compared with the --lanes 1 run's bytes (a difference stops the script). Prints the
# medians, the ratios to --lanes 1, and the load average before and after.
# OLD_BUILD=DIR adds a third run each round, DIR's mrm-ftc with its default lanes (e.g. main
# before a change), whose history.csv and tuned.yaml files (the results; tuning.json also holds
# the build's revision) must be bitwise those of --lanes 1 too.
# Usage: [OLD_BUILD=DIR] bench/tuning_lanes.sh BUILD [ROUNDS [BUDGET [RECORD.md]]]
# With RECORD.md, the report replaces the block "<!-- begin tuning_lanes.sh BUDGET -->" ...
# "<!-- end tuning_lanes.sh BUDGET -->" in that file (bench/record_block.py).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
cd "$here/.."
build=$1 rounds=${2:-3} budget=${3:-40} record=${4:-}
exe=$build/mrm-ftc
[[ -x $exe ]] || { echo "tuning_lanes.sh: no $exe" >&2; exit 1; }
old=${OLD_BUILD:-}
variants=(1 default)
if [[ -n $old ]]; then
  [[ -x $old/mrm-ftc ]] || { echo "tuning_lanes.sh: OLD_BUILD: no $old/mrm-ftc" >&2; exit 1; }
  variants+=(old)
fi
[[ $budget == full || $budget =~ ^[1-9][0-9]*$ ]] || { echo "tuning_lanes.sh: BUDGET: a number or full" >&2; exit 64; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
files=$PWD/scenarios/fair_comparison
# The shipped file with the budget cut and the campaigns it names absolute (fair_comparison.sh --short).
sed_budget=()
[[ $budget != full ]] && sed_budget=(-e "s/^budget: [0-9]+/budget: $budget/")
[[ ${HELD_OUT:-0} == 1 ]] || sed_budget+=(-e '/^held_out:/,/^[a-z]/{/^held_out:/d;/^  /d}')
sed -E "${sed_budget[@]}" -e "s#: ([a-z_]+\.yaml)\$#: $files/\1#" "$files/tuning.yaml" > "$work/tuning.yaml"
evaluations=$(sed -n 's/^budget: \([0-9]*\).*/\1/p' "$work/tuning.yaml")
commit=$(git rev-parse --short HEAD)
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
started=$(date -u +%H:%M)
declare -A tuning tuning_cpu wall cpu
line=""
for ((r = 1; r <= rounds; r++)); do
  for L in "${variants[@]}"; do
    lanes=()
    [[ $L == 1 ]] && lanes=(--lanes 1)
    run=$exe
    [[ $L == old ]] && run=$old/mrm-ftc
    rm -rf "$work/out$L"
    /usr/bin/time -o "$work/t" -f "%e %U %S" "$run" tune "$work/tuning.yaml" --out "$work/out$L" --workers 2 \
      --no-figures "${lanes[@]}" > "$work/stdout$L" 2> "$work/stderr$L" || {
      tail -3 "$work/stderr$L" >&2
      exit 1
    }
    tuning[$L]+="$(sed -n 's/^  tuning took \([0-9.]*\) s (.*$/\1/p' "$work/stdout$L") "
    tuning_cpu[$L]+="$(sed -n 's/^  tuning took .* s (\([0-9.]*\) s CPU)$/\1/p' "$work/stdout$L") "
    wall[$L]+="$(awk '{print $1}' "$work/t") "
    cpu[$L]+="$(awk '{print $2 + $3}' "$work/t") "
    [[ $L == default ]] && line=$(head -1 "$work/stdout$L")
    if [[ $L == old ]]; then
      for f in $(cd "$work/out1" && find . -name history.csv -o -name tuned.yaml | sort); do
        cmp -s "$work/out1/$f" "$work/outold/$f" || {
          echo "tuning_lanes.sh: OLD_BUILD's $f differs from --lanes 1's" >&2
          exit 1
        }
      done
    elif [[ $L != 1 ]] && ! diff -r -q "$work/out1" "$work/out$L" > /dev/null; then
      echo "tuning_lanes.sh: the outputs with the default lanes differ from --lanes 1" >&2
      diff -r -q "$work/out1" "$work/out$L" >&2 || true
      exit 1
    fi
  done
done
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
median() { tr ' ' '\n' <<< "$1" | grep . | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
{
  held="without the held-out campaigns"
  [[ ${HELD_OUT:-0} == 1 ]] && held="with the held-out campaigns"
  echo "mrm-ftc tune scenarios/fair_comparison/tuning.yaml (budget: $evaluations, $held) --workers 2 --no-figures,"
  if [[ -n $old ]]; then
    echo "--lanes 1, the default and OLD_BUILD's default alternating, $rounds rounds from $started UTC; medians."
    echo "Every output file of every default run bitwise that of --lanes 1, and OLD_BUILD's results"
    echo "(history.csv, every tuned.yaml) too."
    old_src=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$old/CMakeCache.txt" 2> /dev/null)
    echo "OLD_BUILD: $old ($("$old/mrm-ftc" --version 2>/dev/null | head -1), built from commit" \
      "$(git -C "${old_src:-/nonexistent}" rev-parse --short HEAD 2> /dev/null || echo unknown))."
  else
    echo "--lanes 1 and the default alternating, $rounds rounds from $started UTC; medians. Every output file of"
    echo "every default run bitwise that of --lanes 1."
  fi
  echo "Commit $commit. The default run's first line:"
  echo "  ${line#"$work/"}"
  echo "Load average before: $load_before, after: $load_after."
  echo
  echo "tuning: the command's \"tuning took\" line (wall, and the process's CPU over both threads);"
  echo "command: /usr/bin/time of the whole tune (wall, user + sys)."
  printf '%-8s %10s %10s %9s %9s %12s %12s\n' lanes "tuning s" "vs 1" "CPU s" "vs 1" "command s" "command CPU"
  base="" base_cpu=""
  for L in "${variants[@]}"; do
    t=$(median "${tuning[$L]}") tc=$(median "${tuning_cpu[$L]}") w=$(median "${wall[$L]}") c=$(median "${cpu[$L]}")
    [[ -z $base ]] && base=$t base_cpu=$tc
    printf '%-8s %10.1f %9.2fx %9.1f %8.2fx %12.1f %12.1f\n' "$L" "$t" "$(awk -v b="$base" -v s="$t" 'BEGIN {print b / s}')" \
      "$tc" "$(awk -v b="$base_cpu" -v s="$tc" 'BEGIN {print b / s}')" "$w" "$c"
  done
  echo
  echo "Each run in order (tuning wall s / tuning CPU s):"
  for L in "${variants[@]}"; do
    read -ra tw <<< "${tuning[$L]}"
    read -ra tcpu <<< "${tuning_cpu[$L]}"
    row=""
    for i in "${!tw[@]}"; do row+=" ${tw[$i]}/${tcpu[$i]}"; done
    printf '  %-8s%s\n' "$L" "$row"
  done
} > "$work/report"
cat "$work/report"
[[ -n $record ]] && /usr/bin/python3 bench/record_block.py "$record" "tuning_lanes.sh $budget" "$work/report" \
  bench/tuning_lanes.sh
exit 0
