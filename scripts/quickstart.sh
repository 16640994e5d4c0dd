#!/usr/bin/env bash
# Fresh Debian machine -> the main job: install what is missing, build, reproduce the paper's
# simulation study into out/reproduction (Table 1 and Figures 2-7). Also builds the Python module
# mrm_ftc into build/python (docs/python.md). At the end it puts `mrm-ftc` on PATH (a link in
# ~/.local/bin, when that is on PATH) or prints its exact path, and says where to look
# (scripts/quickstart_done.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
cmake --preset quickstart
cmake --build build -j"$(nproc)" --target mrm-ftc mrm_ftc_python
./build/mrm-ftc reproduce --out out/reproduction
scripts/quickstart_done.sh build out/reproduction
