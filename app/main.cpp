// mrm-ftc: the command-line tool. main() only dispatches: each subcommand is one file of
// commands/ (command.hpp). Exit codes: 0 ok, 2 bad input (one message on stderr, no output
// files), 3 the simulation diverged (outputs written, summary says when), 1 other errors.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <memory>
#include <utility>
#include <vector>

#include "commands/command.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/output/output_transaction.hpp"

int main(int argc, char** argv) {
  using namespace mrm::app;
  mrm::remove_output_staging_on_signals();  // Ctrl-C or kill leaves no staging directory beside --out
  CLI::App app{"mrm-ftc: decentralized fault-tolerant control of modular robot manipulators"};
  app.footer(
      "Examples:\n"
      "  mrm-ftc simulate scenarios/paper_no_fault.yaml --out out/no_fault\n"
      "  mrm-ftc simulate scenarios/paper_fault.yaml --out out/pid --controller pid_smc\n"
      "  mrm-ftc validate scenarios/paper_fault.yaml\n"
      "  mrm-ftc reproduce --out out/reproduction\n"
      "  mrm-ftc campaign tests/fixtures/campaigns/fault_robustness.yaml --out out/robustness\n"
      "  mrm-ftc tune scenarios/fair_comparison/tuning.yaml --out out/tuning\n"
      "  mrm-ftc export-mjcf models/mrm3.yaml > mrm3.xml\n"
      "Exit codes: 0 ok, 1 error, 2 bad input, 3 diverged.");
  app.require_subcommand(1);

  std::vector<std::pair<std::unique_ptr<Command>, CLI::App*>> commands;
  for (auto make :
       {simulate_command, validate_command, export_mjcf_command, reproduce_command, campaign_command, tune_command}) {
    std::unique_ptr<Command> c = make();
    CLI::App* sub = c->define(app);
    commands.emplace_back(std::move(c), sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "mrm-ftc: %s (see mrm-ftc --help)\n", e.what());
    return kExitBadInput;
  }

  try {
    for (auto& [command, sub] : commands)
      if (*sub) return command->run();
  } catch (const mrm::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mrm-ftc: %s\n", e.what());
    return kExitError;
  }
  return kExitError;
}
