#pragma once
#include <string>

namespace mrm::app {
// `mrm-ftc reproduce --out DIR`: the paper's simulation study (see docs/reproduction.md).
int run_reproduce(const std::string& out_dir, int jobs, const char* argv0);
}  // namespace mrm::app
