// libFuzzer target: a scenario file (YAML text) through what every run of it goes through:
// load_scenario_text (the loader behind load_scenario_file) and make_simulator (the one way the
// CLI, studies, campaigns and the Python module build a run: the controller and the simulator,
// expressions compiled), without running it.
//
// Relative paths in the input resolve against fuzz/corpus/: the seeds' `robot: robots/NAME.yaml`
// resolves there (and those robots' `urdf: ../urdf/...`), and a shipped model name (mrm3, ur5)
// resolves as always. Nothing is written.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

#ifndef MRM_FUZZ_CORPUS_DIR
#error "MRM_FUZZ_CORPUS_DIR (fuzz/corpus) is set by fuzz/CMakeLists.txt"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = mrm_fuzz::as_text(data, size);
  mrm_fuzz::expect_only_input_errors(
      [&] { (void)mrm::make_simulator(mrm::load_scenario_text(text, "scenario.yaml", MRM_FUZZ_CORPUS_DIR)); });
  return 0;
}
