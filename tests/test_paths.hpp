#pragma once
// Where the tests find the source tree, the fixtures and the command-line tool. ctest passes the
// source tree in the environment (tests/CMakeLists.txt) rather than as a compiled-in string, so that a test's
// object file is the same in every checkout. Force-included into every test (-include).
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace mrm_test {
inline std::string env_path(const char* name, const char* suffix = "") {
  const char* v = std::getenv(name);
  if (v == nullptr) {
    // Test discovery runs the executables without the environment; a real run needs it.
    static bool warned = false;
    if (!warned) std::fprintf(stderr, "note: %s is not set (run the tests through ctest)\n", name);
    warned = true;
    return "";
  }
  return std::string(v) + suffix;
}
// The tool sits in the build directory, one level above the test executables (build/tests/).
inline std::string cli_path() {
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "mrm-ftc";
  std::string exe(buf, static_cast<std::size_t>(n));
  exe.erase(exe.rfind('/'));  // build/tests
  return exe.substr(0, exe.rfind('/')) + "/mrm-ftc";
}
}  // namespace mrm_test

#define MRM_SOURCE_DIR (::mrm_test::env_path("MRM_SOURCE_DIR"))
#define MRM_FIXTURES_DIR (::mrm_test::env_path("MRM_SOURCE_DIR", "/tests/fixtures"))
#define MRM_CLI (::mrm_test::cli_path())
