#include "mrm/output/figure_script.hpp"

#include <fmt/core.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <vector>

#include "mrm/core/child_process.hpp"
#include "mrm/core/data_dirs.hpp"

namespace mrm {

namespace {

using core::ChildOptions;
using core::ChildProcess;

// What the script's Python gets of our environment: what finds the interpreter's modules and
// matplotlib's cache (PATH, HOME, PYTHONPATH, MPLCONFIGDIR, MPLBACKEND, TMPDIR), nothing else;
// LC_ALL=C (Python then reads and writes UTF-8, PEP 540).
std::vector<std::string> script_environment() {
  std::vector<std::string> env;
  for (const char* name : {"PATH", "HOME", "PYTHONPATH", "MPLCONFIGDIR", "MPLBACKEND", "TMPDIR"}) {
    const char* v = std::getenv(name);
    if (v != nullptr)
      env.push_back(std::string(name) + "=" + v);
    else if (std::string(name) == "PATH")
      env.emplace_back("PATH=/usr/local/bin:/usr/bin:/bin");
  }
  env.emplace_back("LC_ALL=C");
  return env;
}

// A script (or the interpreter's check) run to its end: its exit, or not started (false).
bool run_child(const std::vector<std::string>& argv, const std::string& name, ChildProcess::Exit& exit,
               std::string& stderr_tail, std::string& error) {
  ChildOptions options;
  options.name = name;
  options.environment = script_environment();
  try {
    ChildProcess child(argv, options);
    exit = child.finish(ChildProcess::deadline_in(7 * 24 * 3600.0));
    stderr_tail = child.stderr_tail();
    return true;
  } catch (const std::runtime_error& e) {
    error = e.what();
    return false;
  }
}

// The first of $MRM_PYTHON (one program: a path, or a name looked up on PATH; never a command
// line), /usr/bin/python3, python3 on PATH that can import `modules`.
std::string find_python(const std::string& modules) {
  std::vector<std::string> candidates;
  if (const char* p = std::getenv("MRM_PYTHON"); p && *p) candidates.emplace_back(p);
  candidates.emplace_back("/usr/bin/python3");
  candidates.emplace_back("python3");
  for (const auto& c : candidates) {
    ChildProcess::Exit e;
    std::string tail, error;
    if (run_child({c, "-c", "import " + modules}, c, e, tail, error) && e.exited && e.signal == 0 && e.code == 0)
      return c;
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
  // An argument vector (no shell): DIR and the arguments reach the script as they are.
  std::vector<std::string> argv{python, path, dir};
  std::string shown = "DIR";
  for (const auto& a : args) {
    argv.push_back(a);
    shown += " " + a;
  }
  ChildProcess::Exit e;
  std::string tail, error;
  if (!run_child(argv, script, e, tail, error)) {
    fmt::print(stderr, "{}: the figure script could not be started: {}\n", who, error);
    return false;
  }
  if (!tail.empty()) fmt::print(stderr, "{}", tail);
  // Ctrl-C or a kill that reached the script (it is in our process group) reached us too, or was
  // meant to: the user stopped the command, so it ends as if the signal had reached us, with
  // nothing committed.
  const int sig = e.signal != 0 ? e.signal : e.code > 128 ? e.code - 128 : 0;
  if (sig == SIGINT || sig == SIGTERM || sig == SIGHUP) std::raise(sig);
  if (e.signal != 0 || e.code != 0) {
    fmt::print(stderr, "{}: the figure script failed ({}): {} {} {}\n", who, ChildProcess::describe(e), python, path,
               shown);
    return false;
  }
  return true;
}

}  // namespace mrm
