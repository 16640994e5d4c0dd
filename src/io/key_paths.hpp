#pragma once
// Private to the loaders: applying ScenarioOverride key paths to a parsed YAML document.
#include <vector>

#include "mrm/io/overrides.hpp"
#include "yaml_reader.hpp"

namespace mrm::io {

// Which overrides a document takes: a scenario takes every path except "robot.*"; its robot
// file takes those, without the "robot." prefix.
enum class OverrideTarget { scenario, robot_file };

// Applies each override in order to a copy of the document `top` (a map; the copy shares every node
// off the overrides' paths with it) and returns the copy with the
// overridden keys pinned to the overrides' `where` (see Pin). A missing map key on the way is
// created (the loader then checks it like any key); a list index must name an existing element;
// a path through a scalar, or a value that is not valid YAML, throws InputError at `where`.
Value apply_overrides(const Value& top, const std::vector<ScenarioOverride>& overrides, OverrideTarget target);

}  // namespace mrm::io
