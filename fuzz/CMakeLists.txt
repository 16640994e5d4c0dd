# libFuzzer targets (clang; configured through MRM_BUILD_FUZZ, cmake/sanitizers.cmake). The
# library is instrumented for coverage so that the fuzzer is guided by the loaders' branches;
# yaml-cpp and muParser are Debian's (not instrumented). scripts/fuzz.sh runs them.
foreach(layer ${MRM_LAYER_TARGETS})
  target_compile_options(${layer} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

foreach(name fuzz_scenario_loader fuzz_robot_loader fuzz_expression fuzz_urdf)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE mrm mrm_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The seeds name robots/NAME.yaml and ../urdf/NAME.urdf, which resolve in the seed corpus.
set_source_files_properties(fuzz_scenario_loader.cpp fuzz_robot_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "MRM_FUZZ_CORPUS_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/corpus\"")
