#!/usr/bin/env bash
# The test suite again under the sanitizers (clang-14), after scripts/test.sh; CI (.ci/run) runs both.
#  1. AddressSanitizer + UndefinedBehaviorSanitizer: every test and example (not the benchmarks),
#     and the same build's libFuzzer targets, each for MRM_FUZZ_SECONDS (default 30) seconds.
#  2. ThreadSanitizer: the tests that run threads (MRM_THREADED_TESTS in tests/CMakeLists.txt).
# Any sanitizer report fails the run (-fno-sanitize-recover=all; halt_on_error). docs/fuzzing.md.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
jobs=$(nproc)
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# CMakePresets.json's asan and tsan presets: clang-14, -O1 with line tables (readable reports at a
# fraction of a debug build's time; assertions stay on), no benchmarks, no Python module (an
# instrumented module cannot load into Debian's python3).
supp="$PWD/scripts/sanitizer_suppressions"
# (detect_stack_use_after_return is left off: it made the suite 40% slower.)
export ASAN_OPTIONS="detect_leaks=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"

asan=${MRM_ASAN_BUILD_DIR:-build-asan}
echo "== AddressSanitizer + UndefinedBehaviorSanitizer: the test suite ($asan)"
cmake --preset asan -B "$asan" "${launcher[@]}"
cmake --build "$asan" -j"$jobs"
# The full paper study (Study.ReproduceWritesTablesRunsAndFigures: every run of 20 s; 293 s
# under ASan) is left to the Release suite; StudyFile.ATwoJointStudyRunsAndTablesEveryJoint runs a
# small study through the same reproduce code here. So are the benchmark's reference-rows checks
# (benchmark_reference_ci and its red case: each regenerates the ci suite's 368 runs, about 220 s
# under ASan); benchmark_cli and mujoco_benchmark run the same benchmark code (submitted runs,
# reference rows written and read back) here.
ctest --test-dir "$asan" --output-on-failure -j"$jobs" \
  -E '^(Study\.ReproduceWritesTablesRunsAndFigures|benchmark_reference_ci|benchmark_reference_ci_red)$'
echo "== libFuzzer targets, briefly"
scripts/fuzz.sh "$asan" "${MRM_FUZZ_SECONDS:-30}"

echo "== ASan + UBSan part done after $((SECONDS / 60)) min $((SECONDS % 60)) s"

tsan=${MRM_TSAN_BUILD_DIR:-build-tsan}
echo "== ThreadSanitizer: the tests that run threads ($tsan)"
cmake --preset tsan -B "$tsan" "${launcher[@]}"
cmake --build "$tsan" -j"$jobs"
# Study's other cases run one simulator on the main thread: under TSan they would only cost time.
ctest --test-dir "$tsan" --output-on-failure -j"$jobs" \
  -E '^Study\.(NoControllerDiverges|EveryControllerTracks|UnderTheMotorSideDisturbance)'
echo "== sanitizer builds done after $((SECONDS / 60)) min $((SECONDS % 60)) s"
