#!/usr/bin/env bash
# Fresh Debian machine -> the main job: install what is missing, build, reproduce the paper's
# simulation study into out/reproduction (Table 1 and Figures 2-7). Also builds the Python module
# mrm_ftc into build/python (docs/python.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake --preset quickstart
cmake --build build -j"$(nproc)" --target mrm-ftc mrm_ftc_python
./build/mrm-ftc reproduce --out out/reproduction
