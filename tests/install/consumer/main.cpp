// consumer SCENARIO: loads the scenario (its robot by shipped name), runs 10 ms of it with its own
// controller and prints the robot's name and the RMSE of joint 1 (rad).
#include <cstdio>

#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  try {
    const mrm::Scenario s = mrm::load_scenario_file(argv[1], {{"simulation.duration", "0.01", {}}});
    const mrm::RunSummary r = mrm::make_simulator(s)->run();
    std::printf("%s %d %.17g\n", s.model.name.c_str(), static_cast<int>(r.joints.size()), r.joints[0].rmse);
    return r.diverged ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
