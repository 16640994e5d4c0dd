#!/usr/bin/env bash
# A guarantee is only as good as the test that would catch its violation. This builds the
# library with a deliberate heap allocation (an Eigen::VectorXd) at the start of plant_step()
# and of every controller's update() and the C interface's init/reset/update, and in the
# expressions' math memo at a miss (-DMRM_TEST_INJECT_ALLOC=ON, src/realtime_violation.hpp)
# and requires the real-time tests to FAIL: the plant-step and simulate-loop tests, and every
# controller type of the factory's list, and the math memo's first use on a fresh thread. Exit 0
# when they all fail as they must.
# Cost: a second build of the library and three test executables (build-inject/, reused).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${MRM_INJECT_BUILD_DIR:-build-inject}
launcher=()
command -v ccache > /dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
mkdir -p "$build"
cmake --preset inject-alloc -B "$build" "${launcher[@]}" > "$build/configure.log"
cmake --build "$build" -j"$(nproc)" --target test_realtime_alloc test_ctl_alloc test_math_memo_realtime > "$build/build.log"
export MRM_SOURCE_DIR="$PWD"

status=0
# expect_failures EXE FILTER: every test that FILTER selects must fail.
expect_failures() {
  local exe=$1 filter=$2 listed failed
  listed=$("$build/tests/$exe" --gtest_filter="$filter" --gtest_list_tests | grep -c '^  ' || true)
  failed=$("$build/tests/$exe" --gtest_filter="$filter" 2>&1 | grep -c '^\[  FAILED  \] .* (' || true)
  echo "$exe $filter: $failed of $listed tests fail with the injected allocation"
  if [ "$listed" -eq 0 ] || [ "$failed" -ne "$listed" ]; then
    echo "  ERROR: expected every one to fail"
    status=1
  fi
}
expect_failures test_realtime_alloc 'RealTime.PlantStep*:RealTime.SimulateLoop*:RealTime.SimulatorStep*:RealTime.CampaignEpisode*'
expect_failures test_ctl_alloc 'Factory/EveryController.*:CtlAlloc.NnItsmcVariants*:CtlAlloc.CInterface*'
expect_failures test_math_memo_realtime 'MathMemoRealTime.First*'
[ "$status" -eq 0 ] && echo "OK: the real-time tests catch a heap allocation in plant_step, in every controller's update and in the math memo"
exit "$status"
