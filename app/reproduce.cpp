#include "reproduce.hpp"

#include <cstdio>

namespace mrm::app {
int run_reproduce(const std::string&, int, const char*) {
  std::fprintf(stderr, "mrm-ftc reproduce: not implemented yet (issue: the paper's controllers)\n");
  return 1;
}
}  // namespace mrm::app
