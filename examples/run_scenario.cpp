// Running a scenario from the library: load, build the run (controller and simulator), simulate,
// read the summary.
// The same as `mrm-ftc simulate`, without files written; a starting point for sweeps (each
// episode owns its Simulator, so episodes can run on separate threads).
#include <cstdio>

#include "mrm/core/input_error.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.yaml\n", argv[0]);
    return 2;
  }
  try {
    const mrm::Scenario scenario = mrm::load_scenario_file(argv[1]);
    const mrm::RunSummary summary = mrm::make_simulator(scenario)->run();
    std::printf("%s: %ld periods, diverged: %s\n", argv[1], summary.steps, summary.diverged ? "yes" : "no");
    for (std::size_t j = 0; j < summary.joints.size(); ++j) {
      if (summary.has_reference)
        std::printf("  joint %zu: rmse %.3e rad, max |tau| %.3f N m (motor side)\n", j + 1, summary.joints[j].rmse,
                    summary.joints[j].max_abs_tau);
      else
        std::printf("  joint %zu: no reference, max |tau| %.3f N m (motor side)\n", j + 1,
                    summary.joints[j].max_abs_tau);
    }
    return summary.diverged ? 3 : 0;
  } catch (const mrm::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}
