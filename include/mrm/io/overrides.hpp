#pragma once
// Key-path overrides of a scenario or robot file (campaigns: one draw = a list of overrides). An
// override replaces the value at its path in the parsed document before the loader's checks run,
// so an overridden file is validated exactly like a file written that way. Key paths:
// docs/file_formats.md "Key paths".
#include <optional>
#include <string>

#include "mrm/core/source_location.hpp"

namespace mrm {

struct ScenarioOverride {
  std::string path;      // dotted key path, 0-based list indices: "faults[0].at", "parameters.A",
                         // "controller.gains.k_switch", "sensors.noise.q"; in a scenario the prefix
                         // "robot." addresses the robot file's keys: "robot.modules[2].link.mass"
  std::string yaml;      // the new value as YAML text: "0.35", "2", "nn_itsmc", "[1, 2, 3]"
  SourceLocation where;  // where an error in this value (or in the path) is reported: file, line and
                         // key (an empty key: the path)
  // A number instead (a campaign's draw): put in the document as this double, not parsed from
  // text; `yaml` then holds its shortest round-trip text, for messages and tables.
  std::optional<double> number = std::nullopt;
};

}  // namespace mrm
