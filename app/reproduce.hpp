#pragma once
#include <string>

namespace mrm::app {
// `mrm-ftc reproduce --out DIR [--study FILE]`: runs the study (the paper's when `study_file` is
// empty) on `jobs` threads (0 = one per core) and draws its figures (see docs/reproduction.md).
int run_reproduce(const std::string& out_dir, const std::string& study_file, int jobs);
}  // namespace mrm::app
