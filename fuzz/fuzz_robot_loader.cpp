// libFuzzer target: a robot file (YAML text) through the robot loader. The text is labelled as
// a file in fuzz/corpus/robots/, so that the URDF seeds' `urdf: ../urdf/NAME.urdf` resolves.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "mrm/io/robot_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = mrm_fuzz::as_text(data, size);
  static const std::string label = std::string(MRM_FUZZ_CORPUS_DIR) + "/robots/fuzz_input.yaml";
  mrm_fuzz::expect_only_input_errors([&] { (void)mrm::parse_robot_yaml(text, label); });
  return 0;
}
