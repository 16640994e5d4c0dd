// libFuzzer target: a scenario file (YAML text) through the scenario loader, then everything
// `mrm-ftc validate` builds from it (the controller and the simulator), without running it.
//
// The loader reads files, so each input is written to scenario.yaml in a per-process temporary
// directory whose `robots` and `urdf` entries link to fuzz/corpus/: the seeds' `robot:
// robots/NAME.yaml` resolves there (and those robots' `urdf: ../urdf/...`), and a shipped model
// name (mrm3, ur5) resolves as always.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fuzz_support.hpp"
#include "mrm/controllers/factory.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulator.hpp"

#ifndef MRM_FUZZ_CORPUS_DIR
#error "MRM_FUZZ_CORPUS_DIR (fuzz/corpus) is set by fuzz/CMakeLists.txt"
#endif

namespace {

namespace fs = std::filesystem;

// The temporary directory, made on first use and removed at a normal exit.
const fs::path& scratch_dir() {
  static const fs::path dir = [] {
    std::string pattern = (fs::temp_directory_path() / "mrm_fuzz_scenario_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      std::perror("fuzz_scenario_loader: mkdtemp");
      std::abort();
    }
    const fs::path d(pattern);
    for (const char* entry : {"robots", "urdf"})
      fs::create_directory_symlink(fs::path(MRM_FUZZ_CORPUS_DIR) / entry, d / entry);
    std::atexit([] { std::error_code ec; fs::remove_all(scratch_dir(), ec); });
    return d;
  }();
  return dir;
}

void validate_scenario(const std::string& path) {
  const mrm::Scenario scenario = mrm::load_scenario_file(path);
  const mrm::ControllerContext ctx{scenario.model, scenario.simulation.control_period, scenario.reference.given};
  mrm::Simulator sim(scenario, mrm::make_controller(scenario.controller, ctx));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = (scratch_dir() / "scenario.yaml").string();
  {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!f) {
      std::perror("fuzz_scenario_loader: writing the input");
      std::abort();
    }
  }
  mrm_fuzz::expect_only_input_errors([&] { validate_scenario(path); });
  return 0;
}
