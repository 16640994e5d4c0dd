// libFuzzer target: a URDF file (XML text) through urdfdom and our URDF loader. The input is
// written to a file of this process's temporary directory, which a fixed robot file names
// (`urdf: fuzz_input.urdf`, no base_link or tip_link, so the loader follows the moving branch);
// inputs of odd length take the URDF's <dynamics> and <limit effort> too. Loading is the
// pre-scan (src/io/urdf_prescan.cpp), urdfdom, the tree, the chain and the lumped modules.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_support.hpp"
#include "mrm/io/robot_file.hpp"

namespace {

const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    std::filesystem::path d = std::filesystem::temp_directory_path() / ("mrm_fuzz_urdf_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path urdf = work_dir() / "fuzz_input.urdf";
  {
    std::ofstream out(urdf, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  const std::string robot = std::string(
                                "name: fuzz\n"
                                "urdf: fuzz_input.urdf\n"
                                "motor: { rotor_inertia: 1.0e-5, gear_ratio: 50") +
                            (size % 2 == 1 ? " }\nuse_urdf_dynamics: true\nuse_urdf_effort: true\n"
                                           : ", torque_limits: [-1, 1] }\nfriction: { viscous: 1.0e-4 }\n");
  static const std::string label = (work_dir() / "robot.yaml").string();
  mrm_fuzz::expect_only_input_errors([&] { (void)mrm::parse_robot_yaml(robot, label); });
  return 0;
}
