find_package(GTest REQUIRED)
include(GoogleTest)

# The tests read the source directory from the environment and find mrm-ftc beside their own
# directory (test_paths.hpp), not from compiled-in strings.
set(MRM_TEST_ENV MRM_SOURCE_DIR=${PROJECT_SOURCE_DIR})

# The tests that run threads (the trajectory writer's formatter thread, episodes on parallel
# threads, campaigns, studies and tuning on their worker pools, and through mrm-ftc: simulate's writer,
# reproduce's, campaign's and tune's pools). Under ThreadSanitizer (MRM_SANITIZE=thread) only
# these are built: the others run no second thread.
set(MRM_THREADED_TESTS test_trajectory_writer test_parallel_episodes test_simulate test_study test_study_file
                       test_campaign test_campaign_cli test_tuning test_math_memo)
set(MRM_ONLY_THREADED_TESTS OFF)
if(MRM_SANITIZE MATCHES "thread")
  set(MRM_ONLY_THREADED_TESTS ON)
endif()

# Every tests/test_*.cpp is its own executable (so a test that replaces operator new to count
# allocations cannot disturb the others).
file(GLOB MRM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${MRM_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  if(MRM_ONLY_THREADED_TESTS AND NOT name IN_LIST MRM_THREADED_TESTS)
    continue()
  endif()
  # A test that replaces the C library's malloc or pthread functions (realtime_counter.hpp) cannot
  # run under a sanitizer, whose runtime replaces the same functions: not built there.
  if(NOT MRM_SANITIZE STREQUAL "")
    file(READ ${src} test_source)
    if(test_source MATCHES "realtime_counter\\.hpp")
      continue()
    endif()
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE mrm GTest::gtest GTest::gtest_main yaml-cpp nlohmann_json::nlohmann_json mrm_warnings)
  target_compile_options(${name} PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/test_paths.hpp)
  # Tests of memory use (peak RSS, address-space caps) skip under a sanitizer: its runtime's
  # shadow memory and quarantine are not the program's.
  if(NOT MRM_SANITIZE STREQUAL "")
    target_compile_definitions(${name} PRIVATE MRM_SANITIZED_BUILD=1)
  endif()
  add_dependencies(${name} mrm-ftc)
  # LoadScale.* tests run below, on their own with a tighter TIMEOUT.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-LoadScale.*"
                       PROPERTIES TIMEOUT 600 ENVIRONMENT "${MRM_TEST_ENV}")
endforeach()

# The counting scalar of the roofline figure reads bench/flop_count*.hpp and the library's private
# headers they instantiate (the kernels' templates, PlantInternal).
if(TARGET test_flop_count)
  target_include_directories(test_flop_count PRIVATE ${PROJECT_SOURCE_DIR}/bench ${PROJECT_SOURCE_DIR}/src)
endif()
# The batched plant's lane kernels against their scalar counterparts: private headers of src/plant.
if(TARGET test_lane_kernels)
  target_include_directories(test_lane_kernels PRIVATE ${PROJECT_SOURCE_DIR}/src)
endif()

# The expressions' lanes-wide evaluator against muParser's own: a private header of src/plant.
if(TARGET test_expression_lanes)
  target_include_directories(test_expression_lanes PRIVATE ${PROJECT_SOURCE_DIR}/src)
endif()

# The expressions' math memo: its tests read the library's private header (src/plant/math_memo.hpp),
# and the real-time one dlopens the memo built into a shared object, with the library's TLS model
# (initial-exec) and, as the control, the default one (whose first access on a thread allocates).
if(TARGET test_math_memo)
  target_include_directories(test_math_memo PRIVATE ${PROJECT_SOURCE_DIR}/src)
endif()
if(TARGET test_math_memo_realtime)
  foreach(model initial-exec global-dynamic)
    string(REPLACE "-" "_" suffix ${model})
    set(module test_math_memo_module_${suffix})
    add_library(${module} MODULE math_memo_module.cpp ${PROJECT_SOURCE_DIR}/src/plant/math_memo.cpp)
    target_include_directories(${module} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_compile_definitions(${module} PRIVATE "MRM_MATH_MEMO_TLS_MODEL=\"${model}\"")
    if(MRM_TEST_INJECT_ALLOC)
      target_compile_definitions(${module} PRIVATE MRM_TEST_INJECT_ALLOC)
    endif()
    # Beside the test executable, where it looks for them.
    set_target_properties(${module} PROPERTIES CXX_VISIBILITY_PRESET hidden PREFIX ""
                          LIBRARY_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:test_math_memo_realtime>)
    target_link_libraries(${module} PRIVATE Eigen3::Eigen mrm_warnings)
    add_dependencies(test_math_memo_realtime ${module})
  endforeach()
endif()

# Loading cost: maps of 200k keys, which the quadratic loaders of the past needed minutes for. The
# 120 s TIMEOUT is the check (about 6 times what the linear loader needed on a loaded 2-core
# machine, under a third of what the quadratic one needed); no time is measured in the tests.
foreach(name test_scenario_file test_ctl_gains)
  if(NOT TARGET ${name})  # (not built under ThreadSanitizer: they run no second thread)
    continue()
  endif()
  add_test(NAME ${name}.LoadScale COMMAND ${name} --gtest_filter=LoadScale.*)
  set_tests_properties(${name}.LoadScale PROPERTIES TIMEOUT 120 ENVIRONMENT "${MRM_TEST_ENV}")
endforeach()

# MuJoCo is the independent reference simulator: tests named test_mujoco_*.cpp live in mujoco/.
if(MRM_HAVE_MUJOCO AND NOT MRM_ONLY_THREADED_TESTS)
  file(GLOB MRM_MJ_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mujoco/test_*.cpp)
  foreach(src ${MRM_MJ_TEST_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    if(NOT MRM_SANITIZE STREQUAL "")  # as above: realtime_counter.hpp and a sanitizer's runtime clash
      file(READ ${src} test_source)
      if(test_source MATCHES "realtime_counter\\.hpp")
        continue()
      endif()
    endif()
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE mrm mrm_mujoco GTest::gtest GTest::gtest_main mrm_warnings)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # mujoco_support.hpp
    target_compile_options(${name} PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/test_paths.hpp)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "${MRM_TEST_ENV}")
  endforeach()
  # The command line on the MuJoCo plant: simulate, campaign (1 and 2 workers alike), tune.
  add_test(NAME mujoco_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_cli.sh $<TARGET_FILE:mrm-ftc>
                   ${CMAKE_CURRENT_BINARY_DIR}/mujoco_cli_scratch)
  set_tests_properties(mujoco_cli PROPERTIES TIMEOUT 600)
  # The benchmark on the MuJoCo plant: a one-entry suite (tests/mujoco_benchmark.sh).
  add_test(NAME mujoco_benchmark
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_benchmark.sh $<TARGET_FILE:mrm-ftc> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/mujoco_benchmark_scratch)
endif()

# Bad input through the command line: exit code 2, one message, no output directory.
if(NOT MRM_ONLY_THREADED_TESTS)
  add_test(NAME cli_bad_input
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.sh $<TARGET_FILE:mrm-ftc>
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_bad_input_scratch)

  # The benchmark's fault-class scenarios (scenarios/faults/) validate and run.
  add_test(NAME fault_class_scenarios
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fault_class_scenarios.sh $<TARGET_FILE:mrm-ftc> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/fault_class_scenarios_scratch)

  # The command line as users expect it: --version, unknown commands and options named with a
  # suggestion, files of another kind recognised, the generated bash completion, export-mjcf of a
  # shipped model, reproduce's progress, the quickstart's last step.
  add_test(NAME cli_usage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_usage.sh $<TARGET_FILE:mrm-ftc> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/cli_usage_scratch)

  # Every output says what made it (version, revision, the files read with their SHA-256, every
  # controller as resolved), and `simulate --from SUMMARY` repeats a run bitwise.
  add_test(NAME provenance
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/provenance.sh $<TARGET_FILE:mrm-ftc> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/provenance_scratch)
  set_tests_properties(provenance PROPERTIES TIMEOUT 600)

  # The docs' example files: each block is its file's exact text, each scenario validates and
  # runs and its faults fire (docs/examples/, tests/doc_examples.sh).
  add_test(NAME doc_examples
           COMMAND bash -c "/usr/bin/python3 -c 'import yaml' 2>/dev/null || exit 77; exec bash \"$1/tests/doc_examples.sh\" \"$2\" \"$1\" \"$3\"" _
                   ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mrm-ftc> ${CMAKE_CURRENT_BINARY_DIR}/doc_examples_scratch)
  set_tests_properties(doc_examples PROPERTIES SKIP_RETURN_CODE 77)

  # Every figure the docs show and every generated number fragment of the docs is listed with the
  # command that makes it (docs/figures/sources.yaml), and the groups cheap enough for CI (the
  # paper's study, the campaign example, the arms' runs) are rerun and must give the committed
  # bytes and numbers (scripts/doc_numbers.py). Skipped (77) without a python3 that has matplotlib, numpy and yaml.
  if(MRM_SANITIZE STREQUAL "" AND NOT MRM_TEST_INJECT_ALLOC)
    add_test(NAME doc_figures
             COMMAND bash -c "/usr/bin/python3 -c 'import matplotlib, numpy, yaml' 2>/dev/null || exit 77; exec /usr/bin/python3 \"$1/scripts/doc_figures.py\" check --mrm-ftc \"$2\"" _ ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mrm-ftc>)
    set_tests_properties(doc_figures PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200)
  endif()

  # The generated text CI does not regenerate (measurement blocks, the fair comparison, the firmware
  # page, the non-ci groups' fragments) is sealed with its digest (scripts/doc_seal.py); a hand edit
  # fails doc_seals, and doc_seals_red shows each kind of edit is caught.
  add_test(NAME doc_seals COMMAND bash -c "/usr/bin/python3 -c 'import yaml' 2>/dev/null || exit 77; exec /usr/bin/python3 \"$1/scripts/doc_seal.py\" check" _ ${PROJECT_SOURCE_DIR})
  add_test(NAME doc_seals_red COMMAND bash -c "/usr/bin/python3 -c 'import yaml' 2>/dev/null || exit 77; exec bash \"$1/tests/doc_seals_red.sh\" \"$1\" \"$2\"" _
                                      ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/doc_seals_scratch)
  set_tests_properties(doc_seals doc_seals_red PROPERTIES SKIP_RETURN_CODE 77)

  # The Summary's issue-23 table of docs/performance.md is written from the page's measurement blocks
  # (bench/performance_summary.py); performance_summary fails when a block changed and the table was
  # not written again, and performance_summary_red shows a re-measured and a missing block are caught.
  add_test(NAME performance_summary COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/performance_summary.py check)
  add_test(NAME performance_summary_red COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/performance_summary_red.sh
                                                ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/performance_summary_scratch)

  # docs/fair_comparison.md names the files it was made from with their digests; doc_figures fails
  # when one changed (a range, a seed, the arm), and doc_study_red shows each such change is caught.
  add_test(NAME doc_study_red COMMAND bash -c "/usr/bin/python3 -c 'import yaml' 2>/dev/null || exit 77; exec bash \"$1/tests/doc_study_red.sh\" \"$1\" \"$2\"" _
                                      ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/doc_study_scratch)
  set_tests_properties(doc_study_red PROPERTIES SKIP_RETURN_CODE 77)

  # mrm-ftc leaves pagmo2 to mrm-ftc-tune (its start-up cost); the check must see it there.
  add_test(NAME cli_links_no_pagmo COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_links_no_pagmo.sh $<TARGET_FILE:mrm-ftc>)
  add_test(NAME cli_links_no_pagmo_red
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_links_no_pagmo.sh $<TARGET_FILE:mrm-ftc-tune>)
  set_tests_properties(cli_links_no_pagmo_red PROPERTIES PASS_REGULAR_EXPRESSION "belongs to mrm-ftc-tune")

  # The installed CLI, library (find_package(mrm)) and Python module, used from a fresh prefix:
  # no installed file names the source or build tree. Not under sanitizers (a program of one's
  # own would have to link their runtimes too) or the deliberately broken test build.
  if(MRM_SANITIZE STREQUAL "" AND NOT MRM_TEST_INJECT_ALLOC)
    add_test(NAME install_use COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
    set_tests_properties(install_use PROPERTIES TIMEOUT 600)
  endif()

  # scripts/fair_comparison.sh end to end with --short (tests/fair_comparison_short.sh).
  if(MRM_SANITIZE STREQUAL "" AND NOT MRM_TEST_INJECT_ALLOC)
    add_test(NAME fair_comparison_short
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fair_comparison_short.sh ${PROJECT_SOURCE_DIR}
                     $<TARGET_FILE:mrm-ftc> ${CMAKE_CURRENT_BINARY_DIR}/fair_comparison_short_scratch)
    set_tests_properties(fair_comparison_short PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
    # scripts/bound_scan.py: the scan planned for a gain at a bound, run by mrm-ftc tune, read back.
    add_test(NAME bound_scan
             COMMAND bash -c "/usr/bin/python3 -c 'import yaml' 2>/dev/null || exit 77; exec /usr/bin/python3 \"$1/tests/bound_scan_check.py\" \"$1\" \"$2\" \"$3\"" _
                     ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mrm-ftc> ${CMAKE_CURRENT_BINARY_DIR}/bound_scan_scratch)
    set_tests_properties(bound_scan PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  endif()

  # The fair comparison's two-objective measures (front, hypervolume, bootstrap, matched
  # smoothness: scripts/two_objective.py) on hand-computed cases; standard library only.
  add_test(NAME two_objective_check
           COMMAND bash -c "py=/usr/bin/python3; [ -x $py ] || py=$(command -v python3) || exit 77; exec $py \"$1/tests/two_objective_check.py\" \"$1/scripts\"" _
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(two_objective_check PROPERTIES SKIP_RETURN_CODE 77)

  # The campaign figure script on a small episode table (skipped without numpy/matplotlib).
  add_test(NAME plot_campaign_script
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot_campaign_check.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/plot_campaign_scratch)
  set_tests_properties(plot_campaign_script PROPERTIES SKIP_RETURN_CODE 77)

  # The campaign's MPI path on 2 local ranks: the same bytes as the threaded run.
  if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
    add_test(NAME campaign_mpi
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_mpi.sh $<TARGET_FILE:mrm-ftc> ${MPIEXEC_EXECUTABLE}
                     ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/campaign_mpi_scratch)
    set_tests_properties(campaign_mpi PROPERTIES TIMEOUT 600)
    # Bad input under MPI: one message (rank 0's), exit 2, no output; and no rank left waiting.
    add_test(NAME campaign_mpi_bad_input
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_mpi_bad_input.sh $<TARGET_FILE:mrm-ftc>
                     ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/campaign_mpi_bad_input_scratch)
    set_tests_properties(campaign_mpi_bad_input PROPERTIES TIMEOUT 600)
  endif()
endif()

# The joint modules' firmware in the emulator (tests/firmware/, docs/embedded.md): the replay's
# agreement, a 1 s processor-in-the-loop episode, bad input, no emulator outliving the run, a
# module that stops answering. Only with the firmware built and QEMU installed.
if(MRM_HAVE_FIRMWARE AND MRM_QEMU_ARM AND NOT MRM_ONLY_THREADED_TESTS)
  foreach(check replay pil bad_input no_orphans timeout figures)
    add_test(NAME firmware_${check}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/firmware/${check}_check.sh $<TARGET_FILE:mrm-ftc>
                     ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/firmware_${check}_scratch)
    set_tests_properties(firmware_${check} PROPERTIES TIMEOUT 600 ENVIRONMENT "MRM_FIRMWARE_DIR=${MRM_FIRMWARE_DIR}")
  endforeach()
endif()

# No child process through a shell (issue 18): src/, app/ and python/src/ hold no system( nor
# popen( (no_shell_grep), the check finds a planted one (no_shell_grep_red), and campaign,
# reproduce, tune and mrm_ftc.reproduce run no command injected through --out, --study,
# MRM_SCRIPTS_DIR or MRM_PYTHON (no_shell_injection).
add_test(NAME no_shell_grep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_shell.sh grep ${PROJECT_SOURCE_DIR})
add_test(NAME no_shell_grep_red COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_shell.sh grep_red ${PROJECT_SOURCE_DIR})
if(NOT MRM_ONLY_THREADED_TESTS)
  add_test(NAME no_shell_injection
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_shell.sh inject $<TARGET_FILE:mrm-ftc>
                   ${CMAKE_CURRENT_BINARY_DIR}/no_shell_scratch)
  set(no_shell_env "MPLBACKEND=Agg")
  if(TARGET mrm_ftc_python)
    list(APPEND no_shell_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
  endif()
  set_tests_properties(no_shell_injection PROPERTIES TIMEOUT 600 ENVIRONMENT "${no_shell_env}")
endif()

# Issue 18 through the command line: a planted journal link, two writers of one --out, a URDF
# edited before --resume (tests/hardening_cli.sh; an older mrm-ftc fails each).
if(NOT MRM_ONLY_THREADED_TESTS)
  add_test(NAME hardening_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hardening_cli.sh $<TARGET_FILE:mrm-ftc>
                                      ${CMAKE_CURRENT_BINARY_DIR}/hardening_cli_scratch)
  set_tests_properties(hardening_cli PROPERTIES TIMEOUT 900)
endif()

# The figure scripts write no figure through a planted link (skipped without matplotlib).
add_test(NAME no_follow_figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/no_follow_figures.sh ${PROJECT_SOURCE_DIR}
                                        ${CMAKE_CURRENT_BINARY_DIR}/no_follow_figures_scratch)
set_tests_properties(no_follow_figures PROPERTIES SKIP_RETURN_CODE 77)

# The layer check passes on the tree and fails on deliberate violations (an upward include, a
# library the layer does not link, a file outside the layers).
add_test(NAME layer_check_red COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layer_check_red.sh ${PROJECT_SOURCE_DIR}
                                      ${CMAKE_CURRENT_BINARY_DIR}/layer_check_scratch)

# The plugin tests' controller libraries (tests/plugins/test_plugin.c), in build/plugins beside
# the example plugin (examples/CMakeLists.txt): a well-formed one, one of another ABI version and
# one without mrm_jc_plugin_update (the loader must refuse both).
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  foreach(variant "mrm_test_plugin|" "mrm_test_plugin_abi2|TEST_ABI_VERSION=2" "mrm_test_plugin_noupdate|TEST_NO_UPDATE")
    string(REPLACE "|" ";" parts "${variant}")
    list(GET parts 0 name)
    list(LENGTH parts n)
    add_library(${name} MODULE plugins/test_plugin.c)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include)
    if(n GREATER 1)
      list(GET parts 1 definition)
      if(NOT definition STREQUAL "")
        target_compile_definitions(${name} PRIVATE ${definition})
      endif()
    endif()
    set_target_properties(${name} PROPERTIES C_STANDARD 99 LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
    target_link_libraries(${name} PRIVATE m)
  endforeach()
  foreach(test test_plugin test_plugin_realtime test_ctl_alloc)
    if(TARGET ${test})
      # (and the example plugin, which exists only with MRM_BUILD_EXAMPLES: examples/CMakeLists.txt)
      add_dependencies(${test} mrm_test_plugin mrm_test_plugin_abi2 mrm_test_plugin_noupdate)
    endif()
  endforeach()
endif()

# A campaign survives a plugin that crashes the process: the journal keeps the finished episodes and
# --resume gives the uninterrupted bytes (tests/plugin_crash_resume.sh).
if(TARGET mrm_test_plugin AND NOT MRM_ONLY_THREADED_TESTS)
  add_test(NAME plugin_crash_resume
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_crash_resume.sh $<TARGET_FILE:mrm-ftc> ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:mrm_test_plugin> ${CMAKE_CURRENT_BINARY_DIR}/plugin_crash_resume_scratch)
endif()
# campaign --isolate: one crashing episode is its own row (tests/plugin_isolate.sh).
if(TARGET mrm_test_plugin AND NOT MRM_ONLY_THREADED_TESTS)
  add_test(NAME plugin_isolate
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_isolate.sh $<TARGET_FILE:mrm-ftc> ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:mrm_test_plugin> ${CMAKE_CURRENT_BINARY_DIR}/plugin_isolate_scratch)
endif()
if(TARGET mrm_test_plugin AND NOT MRM_ONLY_THREADED_TESTS)
  add_test(NAME plugin_cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_cli.sh $<TARGET_FILE:mrm-ftc> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/plugins ${CMAKE_CURRENT_BINARY_DIR}/plugin_cli_scratch)
  set_tests_properties(plugin_cli PROPERTIES TIMEOUT 600)
endif()
# The benchmark's committed reference rows (benchmarks/reference/ci) are what the code makes now,
# bitwise; and the check turns red on an altered row (docs/benchmark.md, "Reference rows").
if(NOT MRM_ONLY_THREADED_TESTS)
  add_test(NAME benchmark_reference_ci
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_reference_check.sh $<TARGET_FILE:mrm-ftc> ci
                   ${PROJECT_SOURCE_DIR}/benchmarks/reference/ci ${CMAKE_CURRENT_BINARY_DIR}/benchmark_reference_scratch)
  add_test(NAME benchmark_reference_ci_red
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/benchmark_reference_red.sh $<TARGET_FILE:mrm-ftc>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/benchmark_reference_red_scratch)
  set_tests_properties(benchmark_reference_ci benchmark_reference_ci_red PROPERTIES TIMEOUT 300)
endif()
