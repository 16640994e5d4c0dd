#pragma once
// Robot files (YAML; a robot file may instead name a URDF, key `urdf`): see docs/file_formats.md;
// examples are models/mrm3.yaml and tests/fixtures/robots/ (mrm3_viscous.yaml there is a copy of
// the acceptance fixture).
#include <string>
#include <vector>

#include "mrm/io/overrides.hpp"
#include "mrm/multibody/model.hpp"

namespace mrm {

// Loads and checks a robot file. Unknown keys, wrong types, non-finite numbers, non-positive
// masses, non-positive-definite or triangle-inequality-violating inertias, zero axes, reversed
// limits... throw InputError naming file, line and key.
// Of `overrides`, those whose path starts with "robot." apply (without that prefix: a scenario's
// overrides are passed on as they are); see load_scenario_file.
Model load_robot_file(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});

// Parses a robot description from YAML text; `file` names it in messages.
Model parse_robot_yaml(const std::string& text, const std::string& file,
                       const std::vector<ScenarioOverride>& overrides = {});

// Directory of the models shipped with mrm-ftc (models/*.yaml), e.g. "mrm3".
std::string shipped_models_dir();

// Resolves a scenario's `robot:` value: a path relative to the scenario file's directory, or
// the name of a shipped model. Throws InputError when neither exists.
std::string resolve_robot_path(const std::string& value, const std::string& scenario_file, int line);
// The same against the directory `base_dir`; errors at `where` (the scenario's robot key).
std::string resolve_robot_path(const std::string& value, const std::string& base_dir, const SourceLocation& where);
// A robot named on the command line (`mrm-ftc export-mjcf ROBOT`): an existing file (relative to
// the working directory), or a shipped model's name, as a scenario's `robot:` may be. Throws
// InputError naming `value` when it is neither.
std::string resolve_robot_argument(const std::string& value);

}  // namespace mrm
