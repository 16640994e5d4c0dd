// `mrm-ftc tune ...` in the program mrm-ftc: once the options have parsed (tune_options.hpp), it
// replaces itself (execv: same process, same arguments, same environment) with mrm-ftc-tune from
// its own directory, the same command line with the tuning layer linked. Why: the tuning layer
// needs pagmo2, and loading pagmo2's libraries runs static initialisers that copy their test
// problems' data, ~65 ms CPU and ~0.25 s wall at every start of any program that links them
// (docs/architecture.md); mrm-ftc would pay that for every `simulate`, `campaign` and `--help`.
// The arguments are the process's own (/proc/self/cmdline), so mrm-ftc-tune reads exactly what
// the user typed, and its messages and exit codes are the command's.
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "tune_options.hpp"

namespace mrm::app {
namespace {

class TuneForward final : public Command {
 public:
  CLI::App* define(CLI::App& app) override { return define_tune(app, cmd_); }

  int run() override {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::canonical("/proc/self/exe", ec);
    const std::string program = (self.parent_path() / "mrm-ftc-tune").string();
    std::ifstream in("/proc/self/cmdline", std::ios::binary);
    std::string cmdline{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::vector<char*> argv;  // NUL-separated, each argument ending in a NUL
    for (std::size_t i = 0; i < cmdline.size(); i = cmdline.find('\0', i) + 1) argv.push_back(&cmdline[i]);
    argv.push_back(nullptr);
    if (!ec && argv.size() > 1) execv(program.c_str(), argv.data());  // returns only on failure
    const int err = ec ? ec.value() : errno;
    std::fprintf(stderr, "mrm-ftc: tune runs the program %s, which could not be started: %s\n", program.c_str(),
                 std::strerror(err != 0 ? err : ENOENT));
    return kExitError;
  }

 private:
  TuneCommand cmd_;
};

}  // namespace

std::unique_ptr<Command> tune_command() { return std::make_unique<TuneForward>(); }

}  // namespace mrm::app
