#!/usr/bin/env bash
# The layer check (cmake/check_layers.cmake) passes on the tree and fails on each deliberate
# violation: an upward include (the plant including the simulation's scenario), a third-party
# header the layer does not link (fmt in a controller), a file outside the layers' folders, and
# in the C interface's header (a .h) an upward include and a C++ header.
#   tests/layer_check_red.sh SOURCE_DIR SCRATCH_DIR
set -euo pipefail
source=$1; scratch=$2
check() { cmake -DROOT="$1" -P "$source/cmake/check_layers.cmake" > "$1.log" 2>&1; }
fail() { echo "layer_check_red: FAIL: $*" >&2; exit 1; }
rm -rf "$scratch"; mkdir -p "$scratch"
copy() { rm -rf "$scratch/$1"; mkdir -p "$scratch/$1"; cp -r "$source/include" "$source/src" "$scratch/$1/"; }
copy clean
check "$scratch/clean" || { cat "$scratch/clean.log"; fail "the tree itself does not pass"; }
copy upward
echo '#include "mrm/simulation/scenario.hpp"' >> "$scratch/upward/include/mrm/plant/plant.hpp"
check "$scratch/upward" && fail "an upward include (plant -> simulation) passed"
grep -q 'include/mrm/plant/plant.hpp' "$scratch/upward.log" || fail "the upward include was not named"
copy third_party
echo '#include <fmt/core.h>' >> "$scratch/third_party/src/controllers/pid_smc.cpp"
check "$scratch/third_party" && fail "fmt in the controllers passed"
grep -q 'does not link fmt' "$scratch/third_party.log" || fail "the third-party include was not named"
copy outside
echo '// stray' > "$scratch/outside/src/stray.cpp"
check "$scratch/outside" && fail "a source outside the layers' folders passed"
copy c_upward
sed -i 's|#include <stdint.h>|#include <stdint.h>\n#include "mrm/simulation/plant_c.h"|' "$scratch/c_upward/include/mrm/controllers/joint_controller.h"
check "$scratch/c_upward" && fail "an upward include in a C header passed"
grep -q 'joint_controller.h:.*layer controllers may include' "$scratch/c_upward.log" || fail "the C header's upward include was not named"
copy c_cpp
sed -i 's|#include <stdint.h>|#include <cstdint>|' "$scratch/c_cpp/include/mrm/controllers/joint_controller.h"
check "$scratch/c_cpp" && fail "a C++ header in a C header passed"
grep -q 'a C header includes only C headers' "$scratch/c_cpp.log" || fail "the C header's C++ include was not named"
echo "layer_check_red: the tree passes; an upward include, an unlinked library, a stray file and a C header's" \
  "upward or C++ include each fail"
