#pragma once
// One subcommand of mrm-ftc: define() adds it and its options to the command line, run() does
// the work when the user chose it. main.cpp only dispatches. Exit codes: 0 ok, 1 error, 2 bad
// input (an InputError: one message, no output), 3 the simulation diverged (outputs written).
#include <CLI/CLI.hpp>
#include <memory>

namespace mrm::app {

inline constexpr int kExitError = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitDiverged = 3;

class Command {
 public:
  virtual ~Command() = default;
  virtual CLI::App* define(CLI::App& app) = 0;
  virtual int run() = 0;
};

// In the order `mrm-ftc --help` lists them.
std::unique_ptr<Command> simulate_command();
std::unique_ptr<Command> validate_command();
std::unique_ptr<Command> export_mjcf_command();
std::unique_ptr<Command> reproduce_command();
std::unique_ptr<Command> campaign_command();
std::unique_ptr<Command> tune_command();

}  // namespace mrm::app
