#!/usr/bin/env bash
# No child process started through a shell (issue 18, class 1).
#   no_shell.sh grep ROOT        ROOT's src/, app/ and python/src/ hold no `system(` nor `popen(`
#                                (every child is started from an argument vector:
#                                mrm/core/child_process.hpp). Tests keep their own helpers.
#   no_shell.sh grep_red ROOT    the same check on a copy of them with one planted std::system call:
#                                it must fail (the check can fail).
#   no_shell.sh inject MRM_FTC SCRATCH
#                                campaign, reproduce, tune (and Python's mrm_ftc.reproduce when
#                                PYTHONPATH finds mrm_ftc) with --out "DIR';touch PWNED;'", a study
#                                file of such a name, MRM_SCRIPTS_DIR and MRM_PYTHON holding shell
#                                metacharacters: no PWNED file may appear anywhere.
set -uo pipefail
mode=${1:?usage: no_shell.sh grep|grep_red ROOT | inject MRM_FTC SCRATCH}

shell_calls() {  # ROOT: prints each call found; status 0 when none
  local found
  found=$(grep -rnE '(^|[^A-Za-z0-9_])(system|popen)\(' "$1/src" "$1/app" "$1/python/src" \
            --include='*.cpp' --include='*.hpp' --include='*.h' --include='*.c' --include='*.cc' --include='*.py' || true)
  if [[ -n $found ]]; then
    echo "$found"
    return 1
  fi
  return 0
}

case $mode in
  grep)
    root=${2:?ROOT}
    if ! shell_calls "$root"; then
      echo "no_shell: FAIL: the calls above start a shell (use mrm/core/child_process.hpp)" >&2
      exit 1
    fi
    echo "no_shell: no system( or popen( in src/, app/, python/src/"
    ;;
  grep_red)
    root=${2:?ROOT}
    copy=$(mktemp -d /tmp/no_shell_red.XXXXXX)
    trap 'rm -rf "$copy"' EXIT
    cp -r "$root/src" "$root/app" "$copy/"
    mkdir -p "$copy/python"
    cp -r "$root/python/src" "$copy/python/"
    shell_calls "$copy" > /dev/null || { echo "no_shell_red: the unchanged copy already fails" >&2; exit 1; }
    printf '\nint planted() { return std::system("true"); }\n' >> "$copy/src/output/figure_script.cpp"
    if shell_calls "$copy" > /dev/null; then
      echo "no_shell_red: FAIL: a planted std::system( call was not found" >&2
      exit 1
    fi
    # And a popen( in the Python module.
    rm -rf "$copy/src" && cp -r "$root/src" "$copy/"
    printf '\nstatic FILE* planted() { return popen("true", "r"); }\n' >> "$copy/python/src/module.cpp"
    if shell_calls "$copy" > /dev/null; then
      echo "no_shell_red: FAIL: a planted popen( call was not found" >&2
      exit 1
    fi
    echo "no_shell_red: planted system( and popen( calls are found"
    ;;
  inject)
    cli=$(realpath "${2:?MRM_FTC}")
    scratch=${3:?SCRATCH}
    here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
    rm -rf "$scratch"
    mkdir -p "$scratch"
    scratch=$(cd "$scratch" && pwd)
    cd "$scratch" || exit 1
    fail=0
    check() {  # WHAT: no PWNED anywhere under the scratch directory nor in the working directory
      if [[ -n $(find "$scratch" -name 'PWNED*' -print -quit) ]]; then
        echo "no_shell_injection: FAIL: $1 ran an injected command" >&2
        find "$scratch" -name 'PWNED*' >&2
        fail=1
        find "$scratch" -name 'PWNED*' -exec rm -f {} +
      fi
    }
    # A tiny campaign (2 episodes of 0.05 s), a study of one short run, a tuning of budget 4.
    sed -e 's/duration: 2.0/duration: 0.05/' -e "s|robot: robots/|robot: $here/tests/fixtures/robots/|" \
      "$here/tests/fixtures/campaign_base.yaml" > base.yaml
    printf 'base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 2\nseed: 1\nvary:\n  parameters.A: { uniform: [0.1, 0.4] }\n' \
      > c.yaml
    evil="out';touch PWNED_out;'"
    evil2='out2";touch PWNED_dq;"$(touch PWNED_sub)`touch PWNED_bt`'
    # 1. --out with quotes and command separators (figures on: the figure script is started).
    "$cli" campaign c.yaml --out "$evil" > /dev/null 2> campaign.err || { echo "campaign failed:"; cat campaign.err; fail=1; }
    [[ -f "$evil/episodes.csv" && -f "$evil/figures/rmse_per_joint.png" ]] || {
      echo "no_shell_injection: campaign wrote no $evil/episodes.csv or no figures" >&2; ls -R "$evil" >&2; fail=1; }
    check "campaign --out"
    "$cli" campaign c.yaml --out "$evil2" > /dev/null 2>> campaign.err || fail=1
    check "campaign --out (double quotes, \$(...), backquotes)"
    # 2. MRM_PYTHON and MRM_SCRIPTS_DIR with metacharacters: no figures (nothing found), no command run.
    MRM_PYTHON="python3;touch PWNED_py;" "$cli" campaign c.yaml --out "py$evil" > /dev/null 2>> campaign.err || fail=1
    check "MRM_PYTHON"
    MRM_PYTHON="/usr/bin/python3 -c 'import os; open(\"PWNED_pyc\",\"w\")' #" \
      "$cli" campaign c.yaml --out "pyc$evil" > /dev/null 2>> campaign.err || fail=1
    check "MRM_PYTHON with arguments"
    mkdir -p "scripts';touch PWNED_sd;'"
    cp "$here"/scripts/*.py "scripts';touch PWNED_sd;'/"
    MRM_SCRIPTS_DIR="$scratch/scripts';touch PWNED_sd;'" "$cli" campaign c.yaml --out "sd$evil" > /dev/null 2>> campaign.err \
      || fail=1
    check "MRM_SCRIPTS_DIR"
    # 3. reproduce --study FILE and --out with metacharacters (a study of one 0.05 s run, one figure).
    study="study';touch PWNED_study;'.yaml"
    printf '%s\n' 'controllers: [{ type: pid_smc }]' 'tables: [{ name: t1, title: T }]' \
      'scenarios: [{ name: s1, file: base.yaml, title: s, table: t1 }]' \
      'figures: [{ name: f1, kind: tracking, scenario: s1, title: F, controllers: [pid_smc] }]' > "$study"
    "$cli" reproduce --study "$study" --out "r$evil" > /dev/null 2> reproduce.err || { cat reproduce.err; fail=1; }
    [[ -f "r$evil/f1.png" ]] || { echo "no_shell_injection: reproduce drew no figure" >&2; cat reproduce.err; fail=1; }
    check "reproduce --study --out"
    # 4. tune --out (the tune forwarder execs mrm-ftc-tune with the same arguments).
    mkdir -p tuning && cp "$here"/tests/fixtures/tuning/*.yaml tuning/
    sed -i 's|robot: \.\./\.\./\.\./models/\(.*\)\.yaml|robot: \1|' tuning/*.yaml
    "$cli" tune tuning/tune.yaml --out "t$evil" > /dev/null 2> tune.err || { cat tune.err; fail=1; }
    check "tune --out"
    # 5. Python's mrm_ftc.reproduce, when the module is found.
    if python3 -c 'import mrm_ftc' 2> /dev/null; then
      python3 -c "import mrm_ftc, sys; mrm_ftc.reproduce(sys.argv[1], study=sys.argv[2])" "p$evil" "$study" \
        > /dev/null 2> python.err || true
      check "mrm_ftc.reproduce"
    fi
    [[ $fail == 0 ]] || exit 1
    echo "no_shell_injection: no injected command ran"
    ;;
  *)
    echo "usage: no_shell.sh grep|grep_red ROOT | inject MRM_FTC SCRATCH" >&2
    exit 64
    ;;
esac
