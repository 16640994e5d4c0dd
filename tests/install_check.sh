#!/usr/bin/env bash
# The installed mrm-ftc, libmrm and mrm_ftc module work without the source or build tree:
#   tests/install_check.sh BUILD_DIR SOURCE_DIR
# 1. `cmake --install` into a fresh prefix; no installed file may contain the source or build
#    directory's path (nothing may find its data there); 2. the installed CLI finds its shipped
#    data under the prefix; 3. a program of one's own builds with find_package(mrm) and runs a
#    shipped scenario (its data named by MRM_DATA_DIR); 4. a joint module's program builds with
#    find_package(mrm COMPONENTS controllers) and reads no header beyond Eigen's and the
#    controllers' own; 5. the installed Python module imports from the prefix and finds the
#    shipped data beside it.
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
completion="$prefix/share/bash-completion/completions/mrm-ftc"
[ -s "$completion" ] || fail "no bash completion installed at $completion"
cmp -s "$completion" <("$cli" completion bash) || fail "the installed completion is not what the installed mrm-ftc generates"
"$cli" export-mjcf mrm3 | grep -q "<mujoco" || fail "the installed export-mjcf does not find the shipped model mrm3"
if /usr/bin/python3 -c "import matplotlib, numpy" 2>/dev/null; then
  /usr/bin/python3 -c "import sys; sys.path.insert(0, '$prefix/share/mrm/scripts'); import plot_figures, plot_campaign, plot_tuning, plot_benchmark" ||
    fail "the installed figure scripts do not import (is mrm_plot_style.py beside them?)"
fi
"$cli" tune no_such_tuning.yaml --out tuned > tune.out 2>&1 && fail "the installed mrm-ftc tuned a missing file"
grep -qF "no_such_tuning.yaml: an existing tuning file" tune.out ||
  { cat tune.out; fail "the installed mrm-ftc's tune does not reach mrm-ftc-tune"; }
echo "2. the installed mrm-ftc finds its study and the shipped model under the prefix; its bash completion and figure scripts are installed; its tune runs mrm-ftc-tune"

cmake -S "$source/tests/install/consumer" -B consumer -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > consumer.log ||
  { cat consumer.log; fail "find_package(mrm) failed"; }
cmake --build consumer -j2 >> consumer.log || { cat consumer.log; fail "the consumer does not build"; }
out=$(MRM_DATA_DIR="$prefix/share/mrm" consumer/consumer "$prefix/share/mrm/scenarios/paper_no_fault.yaml") ||
  fail "the consumer failed: $out"
case "$out" in "mrm3 3 "*) ;; *) fail "the consumer printed '$out'";; esac
echo "3. a program built with find_package(mrm) ran the installed paper_no_fault.yaml: $out"

# 4. A joint module's program links mrm::controllers alone: find_package finds Eigen and nothing else
# (its CMakeLists fails otherwise), and the compiler's own dependency list of main.cpp (the .o.d
# file the Makefile generator writes) names no header of yaml-cpp, urdfdom, pagmo2, Boost, fmt,
# nlohmann-json or muParser, and no mrm header outside mrm/controllers/. A build of the same
# program that includes a header above the controllers must fail this check.
controllers_deps_clean() {  # BUILD_DIR: 0 when the dependency list is clean
  local deps
  deps=$(find "$1" -name 'main.cpp.o.d' -print -quit)
  [ -n "$deps" ] || fail "no dependency file in $1"
  local bad
  bad=$(tr ' \\' '\n\n' < "$deps" | grep -E '\.(h|hpp|hh|tcc)$|/include/' |
        grep -E '/(yaml-cpp|urdf[a-z_]*|pagmo|boost|fmt|nlohmann|console_bridge)/|muParser|tinyxml|/mrm/(core|multibody|plant|simulation|io|output|campaign|tuning|study)/' || true)
  if [ -n "$bad" ]; then echo "$bad" | sed 's/^/    reads /' >&2; return 1; fi
  return 0
}
cmake -S "$source/tests/install/controllers_consumer" -B controllers -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > controllers.log 2>&1 ||
  { cat controllers.log; fail "find_package(mrm COMPONENTS controllers) failed (or found more than Eigen)"; }
cmake --build controllers -j2 >> controllers.log 2>&1 || { cat controllers.log; fail "the controllers-only consumer does not build"; }
controllers_deps_clean controllers || fail "the controllers-only consumer read headers beyond Eigen and mrm/controllers/"
err=$(controllers/controllers_consumer) || fail "the controllers-only consumer failed"
cmake -S "$source/tests/install/controllers_consumer" -B violation -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DMRM_DELIBERATE_VIOLATION=ON > violation.log 2>&1 && cmake --build violation -j2 >> violation.log 2>&1 ||
  { cat violation.log; fail "the deliberately violating consumer did not build"; }
if controllers_deps_clean violation 2> violation_deps.txt; then
  fail "the dependency check passed a consumer that includes mrm/simulation/scenario.hpp"
fi
echo "4. a joint module's program with mrm::controllers alone: Eigen only (final |e| $err rad); a deliberate include of mrm/simulation/scenario.hpp is caught ($(wc -l < violation_deps.txt) headers named)"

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
print("5. the installed mrm_ftc module from", os.path.dirname(mrm_ftc.__file__), "ran paper_no_fault.yaml (10 ms):",
      r.summary["steps"], "periods")
PY
else
  echo "5. skipped: no Python module was built (pybind11 not found)"
fi
