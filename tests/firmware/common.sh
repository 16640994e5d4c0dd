# Shared by the firmware tests (tests/firmware/*.sh): arguments, a 1 s paper scenario, checks.
#   SCRIPT MRM_FTC SOURCE_DIR SCRATCH_DIR
set -u
[[ $# -eq 3 ]] || { echo "usage: $0 MRM_FTC SOURCE_DIR SCRATCH_DIR" >&2; exit 64; }
cli=$1
source_dir=$2
scratch=$3
rm -rf "$scratch"
mkdir -p "$scratch"
status=0
fail() { echo "FAIL: $*"; status=1; }
# The paper's fault scenario cut to SECONDS (the CI case: short runs of the real scenario).
paper_fault() {  # paper_fault SECONDS OUT.yaml
  sed "s/^  duration: .*/  duration: $1/" "$source_dir/scenarios/paper_fault.yaml" > "$2"
}
json() {  # json FILE PYTHON_EXPRESSION_OF_j
  /usr/bin/python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print($2)" "$1"
}
# A command that must fail with exit code EXPECTED, one line on stderr containing TEXT, and no OUT.
expect_refusal() {  # expect_refusal NAME EXPECTED TEXT OUT -- COMMAND...
  local name=$1 expected=$2 text=$3 out=$4
  shift 5
  local err="$scratch/stderr_$name" rc lines
  rm -rf "$out"
  "$@" > /dev/null 2> "$err"
  rc=$?
  lines=$(wc -l < "$err")
  [[ $rc -eq $expected ]] || fail "$name: exit $rc, expected $expected ($(head -c 300 "$err"))"
  [[ $lines -eq 1 ]] || { fail "$name: $lines lines on stderr, expected 1:"; sed 's/^/    /' "$err" | head -5; }
  grep -qF -- "$text" "$err" || fail "$name: the message does not say \"$text\": $(cat "$err")"
  [[ ! -e $out ]] || fail "$name: $out was written"
  [[ -z $(find "$(dirname "$out")" -maxdepth 1 -name "$(basename "$out").mrm-staging-*") ]] ||
    fail "$name: a staging directory of $out was left"
}
# The QEMU processes whose parent is PID (its emulators).
emulators_of() { ps -o pid= --ppid "$1" 2> /dev/null | tr -d ' '; }
