#include "mrm/output/figure_script.hpp"

#include <fmt/core.h>
#include <sys/wait.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "mrm/core/data_dirs.hpp"

namespace mrm {

namespace {
std::string find_python(const std::string& modules) {
  std::vector<std::string> candidates;
  if (const char* p = std::getenv("MRM_PYTHON"); p && *p) candidates.emplace_back(p);
  candidates.emplace_back("/usr/bin/python3");
  candidates.emplace_back("python3");
  for (const auto& c : candidates) {
    const std::string cmd = c + " -c 'import " + modules + "' > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return c;
  }
  return "";
}
}  // namespace

bool run_figure_script(const std::string& who, const std::string& script, const std::string& dir,
                       const std::vector<std::string>& args, const std::string& modules) {
  const std::string path = shipped_data_dir("scripts") + "/" + script;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    fmt::print(stderr, "{}: figures NOT made: {} is missing\n", who, path);
    return false;
  }
  const std::string python = find_python(modules);
  if (python.empty()) {
    fmt::print(stderr,
               "{}: figures NOT made: no python3 that can import {} was found (tried $MRM_PYTHON, "
               "/usr/bin/python3, python3 on PATH; install Debian python3-matplotlib, python3-numpy, python3-yaml)\n",
               who, modules);
    return false;
  }
  std::string cmd = python + " '" + path + "' '" + dir + "'";
  std::string shown = "DIR";
  for (const auto& a : args) {
    cmd += " '" + a + "'";
    shown += " " + a;
  }
  cmd += " > /dev/null";
  const int status = std::system(cmd.c_str());
  // Ctrl-C or a kill reaches the script too (std::system ignores SIGINT meanwhile): the user
  // stopped the command, so it ends as if the signal had reached us, with nothing committed.
  const int sig = WIFSIGNALED(status) ? WTERMSIG(status) : WIFEXITED(status) ? WEXITSTATUS(status) - 128 : 0;
  if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) std::raise(sig);
  if (status != 0) {
    fmt::print(stderr, "{}: the figure script failed: {} {} {}\n", who, python, path, shown);
    return false;
  }
  return true;
}

}  // namespace mrm
