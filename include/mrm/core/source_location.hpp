#pragma once
// Where a value came from (a file, its line and the key path), so that a later check (e.g. a
// controller gain) can still name it in an InputError.
#include <string>

namespace mrm {

struct SourceLocation {
  std::string file;
  int line = 0;     // 1-based; 0 when unknown
  std::string key;  // dotted path, e.g. "controller.gains.lambda"
};

}  // namespace mrm
