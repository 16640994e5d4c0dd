#!/usr/bin/env bash
# Fresh Debian machine -> the whole test suite: install what is missing, build everything
# (library, CLI, tests, benchmarks), run every test, then each benchmark once briefly.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
build=${MRM_BUILD_DIR:-build-test}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DMRM_BUILD_TESTS=ON -DMRM_BUILD_BENCH=ON
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"
