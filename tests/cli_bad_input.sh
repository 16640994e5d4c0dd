#!/usr/bin/env bash
# Bad input through the command line: every scenario in tests/fixtures/bad/, a few generated here
# (5 MB keys, values and expressions) and a scenario file that does not exist must make
#   mrm-ftc simulate FILE --out SCRATCH/out_X   exit with code 2, print exactly one line (under
#                                               500 characters, paths included) on stderr naming the file, and
#                                               create no SCRATCH/out_X nor any other file;
#   mrm-ftc validate FILE                       exit with code 2.
# And validate and simulate agree on the valid side too: files at the ends of the integer and
# timing ranges validate (exit 0) and simulate (exit 0, or 3 if the run diverged; never a crash).
# Usage: cli_bad_input.sh PATH/TO/mrm-ftc SCRATCH_DIR
set -u

if [[ $# -ne 2 ]]; then
  echo "usage: $0 PATH/TO/mrm-ftc SCRATCH_DIR" >&2
  exit 64
fi
cli=$1
scratch=$2
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bad_dir="$here/fixtures/bad"

if [[ ! -x "$cli" ]]; then
  echo "not an executable: $cli" >&2
  exit 64
fi
mkdir -p "$scratch" || exit 64

passed=0
failed=0
fail() {  # prints one problem; check() counts the file once
  echo "FAIL $1: $2"
  ok=0
}

# Everything in SCRATCH except the stderr captures and the generated inputs.
leftovers() { find "$scratch" -mindepth 1 -maxdepth 1 ! -name 'stderr_*' ! -name generated | sort; }

check() {  # check FILE NAME
  local file=$1 name=$2 out="$scratch/out_$2" err="$scratch/stderr_$2" rc lines chars
  rm -rf "$out"
  "$cli" simulate "$file" --out "$out" >/dev/null 2>"$err"
  rc=$?
  ok=1
  if [[ $rc -ne 2 ]]; then fail "$name" "simulate exited with $rc, expected 2"; fi
  lines=$(wc -l <"$err")
  chars=$(wc -c <"$err")
  if [[ $lines -ne 1 ]]; then
    fail "$name" "simulate printed $lines lines on stderr, expected exactly 1:"
    head -c 400 "$err" | sed 's/^/    /'
  elif [[ $chars -ge 500 ]]; then
    fail "$name" "the message has $chars characters, expected under 500: $(head -c 200 "$err")..."
  elif ! grep -qF "$(basename "$file")" "$err"; then
    fail "$name" "the message does not name $(basename "$file"): $(cat "$err")"
  fi
  if [[ -e "$out" ]]; then fail "$name" "simulate left $out behind"; fi
  if [[ -n "$(leftovers)" ]]; then
    fail "$name" "simulate left files in $scratch: $(leftovers | tr '\n' ' ')"
    leftovers | xargs rm -rf
  fi

  "$cli" validate "$file" >/dev/null 2>&1
  rc=$?
  if [[ $rc -ne 2 ]]; then fail "$name" "validate exited with $rc, expected 2"; fi

  if [[ $ok -eq 1 ]]; then
    echo "ok   $name: $(cat "$err")"
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
  fi
}

shopt -s nullglob
files=("$bad_dir"/*.yaml)
if [[ ${#files[@]} -eq 0 ]]; then
  echo "no bad scenarios in $bad_dir" >&2
  exit 1
fi
for f in "${files[@]}"; do
  name=$(basename "$f" .yaml)
  check "$f" "$name"
done
check "$bad_dir/no_such_scenario.yaml" "missing_scenario_file"

# Generated: 5 MB of text where a key, a word, a number or an expression belongs (the messages
# must stay short, and the "did you mean" search bounded).
fixture="$here/fixtures/open_loop_viscous.yaml"
gen="$scratch/generated"
rm -rf "$gen"
mkdir -p "$gen"
cp -r "$here/fixtures/robots" "$gen/robots"
big=$(head -c 5000000 /dev/zero | tr '\0' x)
generate() {  # generate NAME SED_EXPRESSION_FILE: the fixture edited by sed -f
  sed -f "$2" "$fixture" >"$gen/$1.yaml"
  check "$gen/$1.yaml" "$1"
}
printf 's/^  duration:/  ? %s\\n  : 1\\n  duration:/\n' "$big" >"$gen/key.sed"  # explicit: > 1024 chars
generate huge_unknown_key "$gen/key.sed"
printf 's/integrator: rk4/integrator: %s/\n' "$big" >"$gen/word.sed"
generate huge_word_for_a_choice "$gen/word.sed"
printf 's/every: 10 /every: 1%s /\n' "$(head -c 5000000 /dev/zero | tr '\0' 0)" >"$gen/number.sed"
generate huge_integer "$gen/number.sed"
printf 's/"0.05\\*sin(3\\*t)"/"%s"/\n' "$big" >"$gen/expr.sed"
generate huge_expression "$gen/expr.sed"
rm -rf "$gen"

# Valid files at the ends of the ranges: validate says valid, simulate runs to the end.
accept() {  # accept NAME SED_EXPRESSION
  local file="$scratch/accept_$1.yaml" out="$scratch/out_accept_$1" rc_v rc_s
  sed "$2" "$fixture" >"$file"
  cp -r "$here/fixtures/robots" "$scratch/robots"
  "$cli" validate "$file" >/dev/null 2>&1
  rc_v=$?
  "$cli" simulate "$file" --out "$out" >/dev/null 2>"$scratch/stderr_accept_$1"
  rc_s=$?
  rm -rf "$file" "$out" "$scratch/robots"
  if [[ $rc_v -eq 0 && ($rc_s -eq 0 || $rc_s -eq 3) ]]; then
    echo "ok   accept_$1: validate 0, simulate $rc_s"
    passed=$((passed + 1))
  else
    echo "FAIL accept_$1: validate exited with $rc_v (expected 0), simulate with $rc_s (expected 0 or 3)"
    failed=$((failed + 1))
  fi
}
accept every_int_max 's/every: 10 /every: 2147483647/'
accept encoder_long_max 's/^output:/sensors: {seed: 18446744073709551615, encoder_counts_per_rev: 9223372036854775807}\noutput:/'
accept substeps_many 's/substeps: 1 /substeps: 1000/; s/duration: 0.5 /duration: 0.001/'
accept shortest_period 's/control_period: 1.0e-4 /control_period: 1.0e-6/; s/duration: 0.5 /duration: 0.001/'
accept allow_long_given 's/substeps: 1 /substeps: 1\n  allow_long: true/'

echo "$passed passed, $failed failed"
[[ $failed -eq 0 ]]
