#pragma once
// Scenario files (YAML): see docs/file_formats.md; an example is tests/fixtures/open_loop_viscous.yaml
// (a copy of the acceptance fixture), and the paper study's are in scenarios/.
#include <string>
#include <vector>

#include "mrm/io/overrides.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm {

namespace io {
class Value;  // src/io/yaml_reader.hpp: a YAML value with its file, line and key (the loaders' own)
}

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

// The one reader of a controller block ({type, preset, torque, gains, options}): a scenario's
// `controller:` and the controller entries of study and campaign files. dof sizes the open_loop
// torque list, `params` are the constants its expressions may use; `extra_keys` are further keys
// the caller reads itself from the same map (e.g. a study entry's name and title). Throws
// InputError at the offending key: an unknown key, an unknown preset, `torque` on a controller
// other than open_loop (or missing on it), a preset on open_loop (it has no gains), a gain that
// is not a number or a list of numbers. The type and the gain names are checked when the
// controller is built (make_controller).
ControllerSpec read_controller_block(const io::Value& block, int dof, const std::vector<NamedConstant>& params,
                                     const std::vector<std::string>& extra_keys = {});

}  // namespace mrm
