#pragma once
// One subcommand of mrm-ftc: define() adds it and its options to the command line, run() does
// the work when the user chose it. main.cpp only dispatches. Exit codes: 0 ok, 1 error, 2 bad
// input (an InputError: one message, no output), 3 the simulation diverged (outputs written).
#include <CLI/CLI.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "mrm/campaign/campaign.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/core/words.hpp"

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

// Option checks whose message says what was expected (CLI11's PositiveNumber prints its range's
// upper end, 1.8e308, in full).
inline CLI::Validator positive_number() {
  return CLI::Validator(
      [](std::string& s) {
        std::size_t used = 0;
        double x = NAN;
        try {
          x = std::stod(s, &used);
        } catch (const std::exception&) {
        }
        return used == s.size() && std::isfinite(x) && x > 0 ? std::string() : "a number > 0; got \"" + s + "\"";
      },
      "> 0");
}
// --workers: a whole number 1 .. mrm::kMaxWorkers (threads).
inline CLI::Validator worker_count() {
  return CLI::Validator(
      [](std::string& s) {
        const bool digits = !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
        const long n = digits ? std::stol(s) : 0;
        return n >= 1 && n <= mrm::kMaxWorkers
                   ? std::string()
                   : "a whole number of threads from 1 to " + std::to_string(mrm::kMaxWorkers) + "; got \"" +
                         mrm::excerpt(s, 20) + "\"";
      },
      "1.." + std::to_string(mrm::kMaxWorkers));
}
// --lanes: a whole number 1 .. mrm::kMaxLanes (episodes per lockstep batch).
inline CLI::Validator lane_count() {
  return CLI::Validator(
      [](std::string& s) {
        const bool digits = !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") == std::string::npos;
        const long n = digits ? std::stol(s) : 0;
        return n >= 1 && n <= mrm::kMaxLanes
                   ? std::string()
                   : "a whole number of episodes per batch from 1 to " + std::to_string(mrm::kMaxLanes) + "; got \"" +
                         mrm::excerpt(s, 20) + "\"";
      },
      "1.." + std::to_string(mrm::kMaxLanes));
}
inline CLI::Validator non_negative_integer() {
  return CLI::Validator(
      [](std::string& s) {
        const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
        return digits ? std::string() : "a whole number >= 0; got \"" + s + "\"";
      },
      ">= 0");
}

// In the order `mrm-ftc --help` lists them.
std::unique_ptr<Command> simulate_command();
std::unique_ptr<Command> validate_command();
std::unique_ptr<Command> export_mjcf_command();
std::unique_ptr<Command> export_firmware_command();
std::unique_ptr<Command> replay_command();
std::unique_ptr<Command> pil_command();
std::unique_ptr<Command> reproduce_command();
std::unique_ptr<Command> campaign_command();
std::unique_ptr<Command> tune_command();
std::unique_ptr<Command> benchmark_command();
std::unique_ptr<Command> completion_command();

}  // namespace mrm::app
