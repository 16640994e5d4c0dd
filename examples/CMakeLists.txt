# The embedding example links the controllers alone (Eigen and nothing else): what a module's own
# loop needs. The scenario example uses the whole library.
add_executable(example_embed_joint_controller embed_joint_controller.cpp)
target_link_libraries(example_embed_joint_controller PRIVATE mrm::controllers mrm_warnings)
add_executable(example_run_scenario run_scenario.cpp)
target_link_libraries(example_run_scenario PRIVATE mrm mrm_warnings)
if(MRM_BUILD_TESTS)
  add_test(NAME example_embed_joint_controller COMMAND example_embed_joint_controller)
  add_test(NAME example_run_scenario COMMAND example_run_scenario ${PROJECT_SOURCE_DIR}/tests/fixtures/open_loop_viscous.yaml)
endif()
