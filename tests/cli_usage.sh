#!/usr/bin/env bash
# The command line as users expect it (issue 19, item 5), through the built mrm-ftc:
#   --version and -V print the project version (CMakeLists.txt's project()); an unknown command or
#   option is named with a suggestion (exit 2, one line, nothing written); a file of another kind
#   is named for what it is and how to run it (exit 2); `completion bash` is valid bash that
#   completes every subcommand and option of `--help`; `export-mjcf` takes a shipped model's name;
#   `reproduce` shows its progress on stderr; the quickstart's last step puts mrm-ftc on PATH or
#   prints its exact path, and points at the faults that matter.
# Usage: cli_usage.sh PATH/TO/mrm-ftc SOURCE_DIR SCRATCH_DIR
set -u
[[ $# -eq 3 ]] || { echo "usage: $0 PATH/TO/mrm-ftc SOURCE_DIR SCRATCH_DIR" >&2; exit 64; }
cli=$(realpath "$1") src=$(realpath "$2") scratch=$3
[[ -x $cli ]] || { echo "not an executable: $1" >&2; exit 64; }
fx="$src/tests/fixtures"
rm -rf "$scratch" && mkdir -p "$scratch" || exit 64
scratch=$(realpath "$scratch")
mkdir -p "$scratch/work" && cd "$scratch/work" || exit 64  # commands run here; captures go beside
passed=0 failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
bad() { echo "FAIL $1"; failed=$((failed + 1)); }

# expect_error NAME EXIT_CODE NEEDLE... -- ARGS: the command exits with EXIT_CODE, prints exactly
# one line on stderr holding every NEEDLE, and writes nothing into the scratch directory.
expect_error() {
  local name=$1 code=$2; shift 2
  local needles=()
  while [[ $1 != -- ]]; do needles+=("$1"); shift; done
  shift
  local before after rc
  before=$(ls -A | sort)
  "$cli" "$@" > ../out.txt 2> ../err.txt
  rc=$?
  after=$(ls -A | sort)
  local why=""
  [[ $rc -eq $code ]] || why="exit $rc, expected $code"
  [[ -z $why && $(wc -l < ../err.txt) -ne 1 ]] && why="$(wc -l < ../err.txt) lines on stderr, expected 1"
  [[ -z $why && $(wc -c < ../err.txt) -ge 500 ]] && why="$(wc -c < ../err.txt) characters on stderr, expected under 500"
  for n in "${needles[@]}"; do
    [[ -z $why ]] && ! grep -qF -- "$n" ../err.txt && why="stderr lacks \"$n\""
  done
  [[ -z $why && $before != "$after" ]] && why="it wrote files: $(comm -13 <(echo "$before") <(echo "$after") | tr '\n' ' ')"
  if [[ -z $why ]]; then ok "$name: $(cat ../err.txt)"; else bad "$name: $why: $(head -c 300 ../err.txt)"; fi
  rm -f ../out.txt ../err.txt
}

# --- version
version=$(sed -n 's/^project(mrm_ftc VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
for flag in --version -V; do
  out=$("$cli" $flag 2>&1); rc=$?
  if [[ $rc -eq 0 && $out == "mrm-ftc $version" ]]; then ok "$flag: $out"; else bad "$flag: exit $rc, printed '$out', expected 'mrm-ftc $version'"; fi
done

# --- unknown commands and options, named with a suggestion
expect_error "a misspelt command" 2 "unknown command 'simulat'" "did you mean 'simulate'?" -- simulat x.yaml
expect_error "a flag written as a command" 2 "unknown command 'version'" "did you mean '--version'?" -- version
expect_error "an unknown root option" 2 "unknown option '-v'" "did you mean '-V'?" -- -v
expect_error "a long option that is not one" 2 "mrm-ftc simulate: unknown option '--output'" "did you mean '--out'?" \
  -- simulate "$src/scenarios/paper_fault.yaml" --output D
expect_error "a misspelt option" 2 "unknown option '--contoller'" "did you mean '--controller'?" \
  -- validate "$src/scenarios/paper_fault.yaml" --contoller pid_smc
expect_error "an option of another command" 2 "mrm-ftc validate: unknown option '--out'" \
  -- validate "$src/scenarios/paper_fault.yaml" --out D
expect_error "a command far from any" 2 "unknown command 'frobnicate'" "commands: simulate, validate" -- frobnicate
# A negative number is a value, not an option; an option's value is not checked as an option.
expect_error "a negative value is a value (and checked)" 2 "mrm-ftc export-mjcf: --timestep: a number > 0; got \"-1\"" \
  -- export-mjcf mrm3 --timestep -1
expect_error "a count that is not one" 2 "mrm-ftc campaign: --workers: a whole number of threads from 1 to 1024; got \"0\"" \
  -- campaign "$fx/campaigns/gain_grid.yaml" --out D --workers 0
expect_error "more workers than the limit" 2 "mrm-ftc campaign: --workers: a whole number of threads from 1 to 1024; got \"100000\"" \
  -- campaign "$fx/campaigns/gain_grid.yaml" --out D --workers 100000

# --- a file of another kind, named for what it is
expect_error "validate a campaign file" 2 "a campaign file, not a scenario file: run \`mrm-ftc campaign $fx/campaigns/fault_robustness.yaml --out DIR\`" \
  -- validate "$fx/campaigns/fault_robustness.yaml"
expect_error "simulate a tuning file" 2 "a tuning file, not a scenario file: run \`mrm-ftc tune" \
  -- simulate "$src/scenarios/fair_comparison/tuning.yaml" --out D
expect_error "validate a study file" 2 "a study file, not a scenario file: run \`mrm-ftc reproduce --study" \
  -- validate "$src/scenarios/paper_study.yaml"
expect_error "validate a robot file" 2 "a robot file, not a scenario file" -- validate "$src/models/mrm3.yaml"
expect_error "campaign on a scenario" 2 "a scenario file, not a campaign file: run \`mrm-ftc simulate" \
  -- campaign "$src/scenarios/paper_fault.yaml" --out D
expect_error "tune a scenario" 2 "a scenario file, not a tuning file" -- tune "$src/scenarios/paper_fault.yaml" --out D
expect_error "tune a campaign file" 2 "a campaign file, not a tuning file" -- tune "$fx/campaigns/gain_grid.yaml" --out D
expect_error "reproduce a scenario as a study" 2 "a scenario file, not a study file" \
  -- reproduce --study "$src/scenarios/paper_fault.yaml" --out D
expect_error "export a scenario as a robot" 2 "a scenario file, not a robot file" -- export-mjcf "$src/scenarios/paper_fault.yaml"
# A scenario with one wrong key is still a scenario: its own message, not another kind's.
printf 'robot: mrm3\nepisodes: 3\ncontroller: { type: nn_itsmc }\nreference: { q: ["0", "0", "0"] }\n' > typo.yaml
expect_error "a scenario with a campaign's key" 2 "typo.yaml" "episodes" -- validate typo.yaml
rm -f typo.yaml

# --- export-mjcf takes a shipped model's name, as scenarios do
if "$cli" export-mjcf mrm3 | grep -q "<mujoco"; then ok "export-mjcf mrm3"; else bad "export-mjcf mrm3 printed no MJCF"; fi
expect_error "export-mjcf of no such robot" 2 "nosuch: an existing robot file, or a shipped model name (mrm3" -- export-mjcf nosuch

# --- bash completion, generated from the command line's definition
"$cli" completion bash > completion.bash 2> err.txt || bad "completion bash failed: $(cat err.txt)"
if bash -n completion.bash; then ok "completion bash is valid bash"; else bad "completion bash does not parse"; fi
complete_words() {  # WORD...: the completions bash offers for the last word
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _mrm_ftc; printf "%s\n" "${COMPREPLY[@]}"' \
    _ "$PWD/completion.bash" "$@"
}
subs=$("$cli" --help | awk '/^Subcommands:/ {s = 1; next} s && /^  [a-z]/ {print $1} s && /^[^ ]/ {s = 0}')
[[ -n $subs ]] || bad "no subcommands found in mrm-ftc --help"
all=$(complete_words mrm-ftc "")
missing=""
for s in $subs --help --version; do grep -qx -- "$s" <<< "$all" || missing+=" $s"; done
if [[ -z $missing ]]; then ok "completion offers every subcommand: $(echo $subs)"; else bad "completion lacks:$missing"; fi
missing="" checked=0
for s in $subs; do
  opts=$("$cli" "$s" --help | grep -oE '^ +(-[A-Za-z],)?--[a-z-]+' | grep -oE -- '--[a-z-]+')
  offered=$(complete_words mrm-ftc "$s" --)
  for o in $opts; do
    checked=$((checked + 1))
    grep -qx -- "$o" <<< "$offered" || missing+=" $s $o"
  done
done
if [[ -z $missing && $checked -gt 10 ]]; then
  ok "completion offers all $checked options of the subcommands' --help"
else
  bad "completion lacks:$missing (of $checked options)"
fi
[[ $(complete_words mrm-ftc sim) == simulate ]] && ok "completes 'sim' to simulate" || bad "'sim' -> $(complete_words mrm-ftc sim)"
[[ $(complete_words mrm-ftc simulate x.yaml --o) == --out ]] && ok "completes 'simulate x.yaml --o' to --out" || bad "--o -> $(complete_words mrm-ftc simulate x.yaml --o)"
grep -qx nftsmc <<< "$(complete_words mrm-ftc simulate x.yaml --controller "")" && ok "completes --controller to controller types" || bad "--controller values"
grep -qx mrm3 <<< "$(complete_words mrm-ftc export-mjcf mr)" && ok "completes export-mjcf to shipped models" || bad "export-mjcf values"
grep -qx RK4 <<< "$(complete_words mrm-ftc export-mjcf mrm3 --integrator "")" && ok "completes a validator's choices" || bad "--integrator values"
rm -f completion.bash err.txt

# --- reproduce: progress on stderr (runs done of all, then the figures step), on a tiny study
mkdir -p study
cat > study/short.yaml <<'YAML'
robot: mrm3
simulation: { duration: 0.02, control_period: 1.0e-4 }
reference: { q: ["0.1*sin(t)", "0.1*sin(t)", "0.1*sin(t)"] }
faults: [{ type: loss_of_effectiveness, joint: 2, at: 0.01, fraction: 0.5 }]
controller: { type: nn_itsmc }
YAML
cat > study/study.yaml <<'YAML'
controllers: [pid_smc, nn_itsmc]
tables: [{ name: rmse, title: RMSE }]
scenarios: [{ name: short, file: short.yaml, title: short, table: rmse }]
figures: [{ name: inputs, kind: inputs, scenario: short, title: "inputs" }]
YAML
"$cli" reproduce --study study/study.yaml --out rep > rep_out.txt 2> rep_err.txt
rc=$?
if [[ $rc -eq 0 ]] && grep -q "reproduce: 2/2 runs" rep_err.txt && grep -q "reproduce: drawing 1 figure " rep_err.txt &&
   grep -q "reproduce: figures drawn in" rep_err.txt; then
  ok "reproduce shows its progress on stderr: $(tr '\r\n' '  ' < rep_err.txt | tr -s ' ')"
elif [[ $rc -eq 1 ]] && grep -q "figures NOT made: no python3" rep_err.txt; then
  grep -q "reproduce: 2/2 runs" rep_err.txt && ok "reproduce shows its runs' progress (no matplotlib here)" || bad "reproduce progress: $(cat rep_err.txt)"
else
  bad "reproduce progress: exit $rc, stderr: $(cat rep_err.txt)"
fi
rm -rf study rep rep_out.txt rep_err.txt

# --- the quickstart's last step
bin_dir=$(dirname "$cli")
mkdir -p "$scratch/home/.local/bin"
out=$(HOME="$scratch/home" PATH="$scratch/home/.local/bin:/usr/bin:/bin" bash "$src/scripts/quickstart_done.sh" "$bin_dir" out/reproduction)
if [[ -L $scratch/home/.local/bin/mrm-ftc && $(readlink "$scratch/home/.local/bin/mrm-ftc") -ef $cli ]] && grep -q "mrm-ftc is on your PATH" <<< "$out"; then
  ok "quickstart links mrm-ftc into ~/.local/bin when that is on PATH"
else
  bad "quickstart with ~/.local/bin on PATH: $(ls -l "$scratch/home/.local/bin") $out"
fi
out=$(HOME="$scratch/home2" PATH="/usr/bin:/bin" bash "$src/scripts/quickstart_done.sh" "$bin_dir" out/reproduction)
abs=$(cd "$bin_dir" && pwd)/mrm-ftc
if grep -qF "mrm-ftc is $abs" <<< "$out" && [[ ! -e $scratch/home2 ]]; then
  ok "quickstart prints mrm-ftc's exact path otherwise"
else
  bad "quickstart without ~/.local/bin on PATH: $out"
fi
if grep -q "paper_fault_physical" <<< "$out" && grep -q "fault_robustness" <<< "$out" && grep -q "table1.md" <<< "$out"; then
  ok "quickstart ends with where to look and the faults that matter"
else
  bad "quickstart's last words: $out"
fi

echo "cli_usage: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
