#!/usr/bin/env bash
# Fresh Debian machine -> the whole test suite: install what is missing, build everything
# (library, CLI, tests, benchmarks), run every test, then run each benchmark once briefly
# (benchmarks report speed; nothing here asserts a time).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
echo "== the tree is formatted (.clang-format)"
scripts/format.sh --check
build=${MRM_BUILD_DIR:-build-test}
launcher=()  # ccache when the machine has it (not required)
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake --preset release -B "$build" "${launcher[@]}"
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)"

echo "== clang-tidy (.clang-tidy) over src/ and app/"
scripts/tidy.sh "$build"

echo "== the real-time tests must fail on a build with a deliberate allocation"
MRM_INJECT_BUILD_DIR="$build-inject" scripts/check_realtime_tests.sh

echo "== benchmarks, once briefly (no timing is asserted)"
shopt -s nullglob
for b in "$build"/bench/bench_*; do
  [ -x "$b" ] || continue
  echo "-- $(basename "$b")"
  "$b" --benchmark_min_time=0.001 > "$build/$(basename "$b").txt"
  tail -n 3 "$build/$(basename "$b").txt"
done
if [ -x "$build/bench/mujoco_compare" ]; then
  echo "-- mujoco_compare (also checks that both trajectories agree to 1e-9 rad)"
  "$build/bench/mujoco_compare" --reps 3
fi
if [ -x "$build/bench/mujoco_compare" ]; then
  echo "-- mujoco_compare --closed-loop (one control period of the paper scenario, briefly)"
  "$build/bench/mujoco_compare" --closed-loop scenarios/paper_no_fault.yaml --steps 1000 --reps 1
fi
