# The embedding example links the controllers alone (Eigen and nothing else): what a module's own
# loop needs. The scenario example uses the whole library.
add_executable(example_embed_joint_controller embed_joint_controller.cpp)
target_link_libraries(example_embed_joint_controller PRIVATE mrm::controllers mrm_warnings)
# The same from C (the C interface, mrm/controllers/joint_controller.h), when there is a C compiler.
include(CheckLanguage)
check_language(C)
if(CMAKE_C_COMPILER)
  enable_language(C)
  add_executable(example_embed_joint_controller_c embed_joint_controller_c.c)
  set_target_properties(example_embed_joint_controller_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(example_embed_joint_controller_c PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(example_embed_joint_controller_c PRIVATE mrm::controllers m)
  if(MRM_BUILD_TESTS)
    add_test(NAME example_embed_joint_controller_c COMMAND example_embed_joint_controller_c)
  endif()
endif()
add_executable(example_run_scenario run_scenario.cpp)
target_link_libraries(example_run_scenario PRIVATE mrm mrm_warnings)
if(MRM_BUILD_TESTS)
  add_test(NAME example_embed_joint_controller COMMAND example_embed_joint_controller)
  add_test(NAME example_run_scenario COMMAND example_run_scenario ${PROJECT_SOURCE_DIR}/tests/fixtures/open_loop_viscous.yaml)
endif()

# A controller plugin (examples/plugins/pd_torque_feedback.c, docs/benchmark.md): the pd_jtf law in
# C against the plugin ABI of mrm/controllers/joint_controller.h, a shared library in
# build/plugins. Its ctest runs a small campaign with it beside the built-in pd_jtf and requires
# equal rows (examples/plugins/check_plugin_campaign.sh).
if(CMAKE_C_COMPILER)
  add_library(mrm_example_pd_torque_feedback MODULE plugins/pd_torque_feedback.c)
  target_include_directories(mrm_example_pd_torque_feedback PRIVATE ${PROJECT_SOURCE_DIR}/include)
  set_target_properties(mrm_example_pd_torque_feedback PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                        C_EXTENSIONS OFF LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
  target_compile_options(mrm_example_pd_torque_feedback PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(mrm_example_pd_torque_feedback PRIVATE m)
  # The plugin tests load it (tests/ is configured before examples/, so the dependency is added here).
  foreach(test test_plugin test_plugin_realtime test_ctl_alloc)
    if(TARGET ${test})
      add_dependencies(${test} mrm_example_pd_torque_feedback)
    endif()
  endforeach()
endif()
if(CMAKE_C_COMPILER AND MRM_BUILD_TESTS)
  add_test(NAME example_plugin_campaign
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugins/check_plugin_campaign.sh $<TARGET_FILE:mrm-ftc>
                   ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mrm_example_pd_torque_feedback>
                   ${CMAKE_CURRENT_BINARY_DIR}/plugin_campaign_scratch)
endif()
# mrm-ftc benchmark on the ci suite with a built-in law, this plugin and a controller file; its bad
# input (the test plugins of another ABI or a missing symbol among it). Here because the example
# plugin is defined here (tests/ is configured first).
if(CMAKE_C_COMPILER AND MRM_BUILD_TESTS AND TARGET mrm_test_plugin AND NOT MRM_ONLY_THREADED_TESTS)
  add_test(NAME benchmark_cli
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/benchmark_cli.sh $<TARGET_FILE:mrm-ftc> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR}/plugins ${CMAKE_CURRENT_BINARY_DIR}/benchmark_cli_scratch)
  set_tests_properties(benchmark_cli PROPERTIES TIMEOUT 300)
endif()
