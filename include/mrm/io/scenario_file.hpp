#pragma once
// Scenario files (YAML): see docs/file_formats.md and ../shared/acceptance/open_loop_viscous.yaml.
#include <string>

#include "mrm/scenario.hpp"

namespace mrm {

// Loads a scenario and the robot it names, and checks everything that can be checked without
// running anything: keys, types, ranges, list lengths against the robot's joint count,
// fault joints. Throws InputError (file, line, key, expected) on the first problem.
Scenario load_scenario_file(const std::string& path);

}  // namespace mrm
