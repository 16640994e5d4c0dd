#pragma once
// The kinds of YAML file mrm-ftc reads, told apart by their top-level keys, so that a file given
// to the wrong loader (a campaign file to `validate`, a scenario to `campaign`) is named for what
// it is ("a campaign file: run `mrm-ftc campaign FILE --out DIR`") instead of failing at its first
// key that this loader does not know.
#include <string>

#include "yaml_reader.hpp"

namespace mrm::io {

// `top` is a parsed document (a map) that a loader of `what` ("scenario file", "campaign file",
// "tuning file", "study file", "robot file") is about to read. Throws InputError at the file when
// none of its top-level keys is one that only a `what` has, and some are ones that only one other
// kind has; otherwise returns and the loader's own checks decide.
void check_file_kind(const Value& top, const std::string& what);

}  // namespace mrm::io
