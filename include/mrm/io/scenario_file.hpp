#pragma once
// Scenario files (YAML): see docs/file_formats.md; an example is tests/fixtures/open_loop_viscous.yaml
// (a copy of the acceptance fixture), and the paper study's are in scenarios/.
#include <string>
#include <vector>

#include "mrm/io/overrides.hpp"
#include "mrm/scenario.hpp"

namespace mrm {

// Loads a scenario and the robot it names, and checks everything that can be checked without
// running anything: keys, types, ranges, list lengths against the robot's joint count,
// fault joints. Throws InputError (file, line, key, expected) on the first problem.
// `overrides` edit the file's keys (and, with the prefix "robot.", the robot file's) before the
// checks, in order; an overridden value is checked like the file's own and its problems are
// reported at the override's `where` (see ScenarioOverride).
Scenario load_scenario_file(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});

// The same from YAML (or JSON) text; relative paths inside resolve against base_dir; `file_label`
// names the source in messages.
Scenario load_scenario_text(const std::string& text, const std::string& file_label, const std::string& base_dir,
                            const std::vector<ScenarioOverride>& overrides = {});

}  // namespace mrm
