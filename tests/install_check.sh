#!/usr/bin/env bash
# The installed mrm-ftc, libmrm and mrm_ftc module work without the source or build tree:
#   tests/install_check.sh BUILD_DIR SOURCE_DIR
# 1. `cmake --install` into a fresh prefix; no installed file may contain the source or build
#    directory's path (nothing may find its data there); 2. the installed CLI finds its shipped
#    data under the prefix; 3. a program of one's own builds with find_package(mrm) and runs a
#    shipped scenario (its data named by MRM_DATA_DIR); 4. the installed Python module imports
#    from the prefix and finds the shipped data beside it.
set -euo pipefail
build=$(cd "$1" && pwd -P)
source=$(cd "$2" && pwd -P)
work=$(mktemp -d /tmp/mrm_install_check.XXXXXX)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
fail() { echo "install_check: FAIL: $*" >&2; exit 1; }
# Everything the tests and the CLI read from the environment is cleared.
unset MRM_DATA_DIR MRM_MODELS_DIR MRM_SCENARIOS_DIR MRM_SCRIPTS_DIR MRM_SOURCE_DIR PYTHONPATH

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for dir in "$source" "$build"; do
  if hits=$(grep -rlaF -- "$dir" "$prefix"); then
    fail "installed files name $dir: $(echo "$hits" | tr '\n' ' ')"
  fi
done
echo "1. installed $(find "$prefix" -type f | wc -l) files; none names $source or $build"

cli="$prefix/bin/mrm-ftc"
cd "$work"
"$cli" reproduce --help | grep -qF "$prefix/share/mrm/scenarios/paper_study.yaml" ||
  fail "the installed mrm-ftc's default study is not under $prefix"
cat > short.yaml <<YAML
robot: mrm3
simulation: { duration: 0.01, control_period: 1.0e-4 }
reference:
  q: ["0.5*sin(t)", "0.5*sin(t)", "0.5*sin(t)"]
controller: { type: nn_itsmc }
YAML
"$cli" simulate short.yaml --out run > /dev/null || fail "the installed mrm-ftc cannot run a scenario on the shipped mrm3"
[ -s run/summary.json ] || fail "no summary.json"
echo "2. the installed mrm-ftc finds its study and the shipped model under the prefix"

cmake -S "$source/tests/install/consumer" -B consumer -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > consumer.log ||
  { cat consumer.log; fail "find_package(mrm) failed"; }
cmake --build consumer -j2 >> consumer.log || { cat consumer.log; fail "the consumer does not build"; }
out=$(MRM_DATA_DIR="$prefix/share/mrm" consumer/consumer "$prefix/share/mrm/scenarios/paper_no_fault.yaml") ||
  fail "the consumer failed: $out"
case "$out" in "mrm3 3 "*) ;; *) fail "the consumer printed '$out'";; esac
echo "3. a program built with find_package(mrm) ran the installed paper_no_fault.yaml: $out"

if py_files=$(find "$prefix" -name 'mrm_ftc*.so' -print -quit) && [ -n "$py_files" ]; then
  site=$(dirname "$py_files")
  PYTHONPATH="$site" /usr/bin/python3 - "$prefix" <<'PY' || fail "the installed Python module"
import os, sys
import yaml
import mrm_ftc
prefix = sys.argv[1]
assert mrm_ftc.__file__.startswith(prefix), mrm_ftc.__file__
with open(os.path.join(prefix, "share/mrm/scenarios/paper_no_fault.yaml")) as f:
    scenario = yaml.safe_load(f)
scenario["simulation"]["duration"] = 0.01  # robot: mrm3, a shipped name: found beside the module
r = mrm_ftc.simulate(scenario)
print("4. the installed mrm_ftc module from", os.path.dirname(mrm_ftc.__file__), "ran paper_no_fault.yaml (10 ms):",
      r.summary["steps"], "periods")
PY
else
  echo "4. skipped: no Python module was built (pybind11 not found)"
fi
