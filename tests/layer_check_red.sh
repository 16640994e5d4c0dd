#!/usr/bin/env bash
# The layer check (cmake/check_layers.cmake) passes on the tree and fails on each deliberate
# violation: an upward include (the plant including the simulation's scenario), a third-party
# header the layer does not link (fmt in a controller), and a file outside the layers' folders.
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
echo "layer_check_red: the tree passes; an upward include, an unlinked library and a stray file each fail"
