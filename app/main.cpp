// mrm-ftc: the command-line tool. main() only dispatches: each subcommand is one file of
// commands/ (command.hpp). Exit codes: 0 ok, 2 bad input (one message on stderr, no output
// files; also an unknown command or option, named with a suggestion), 3 the simulation diverged
// (outputs written, summary says when), 1 other errors.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <memory>
#include <utility>
#include <vector>

#include "commands/argument_check.hpp"
#include "commands/command.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/output/output_transaction.hpp"
#include "mrm/version.hpp"

int main(int argc, char** argv) {
  using namespace mrm::app;
  mrm::remove_output_staging_on_signals();  // Ctrl-C or kill leaves no staging directory beside --out
  CLI::App app{"mrm-ftc: decentralized fault-tolerant control of modular robot manipulators", "mrm-ftc"};
  app.set_version_flag("--version,-V", std::string("mrm-ftc ") + mrm::kVersion, "Print the version and exit");
  app.footer(
      "Examples:\n"
      "  mrm-ftc simulate scenarios/paper_no_fault.yaml --out out/no_fault\n"
      "  mrm-ftc simulate scenarios/paper_fault.yaml --out out/pid --controller pid_smc\n"
      "  mrm-ftc validate scenarios/paper_fault.yaml\n"
      "  mrm-ftc reproduce --out out/reproduction\n"
      "  mrm-ftc campaign tests/fixtures/campaigns/fault_robustness.yaml --out out/robustness\n"
      "  mrm-ftc tune scenarios/fair_comparison/tuning.yaml --out out/tuning\n"
      "  mrm-ftc benchmark --controller pd_jtf --suite ci --out out/bench\n"
      "  mrm-ftc export-mjcf mrm3 > mrm3.xml\n"
      "  mrm-ftc export-firmware scenarios/paper_fault.yaml --joint 1 --out joint1.h\n"
      "  mrm-ftc pil scenarios/paper_fault.yaml --out out/pil --target m4f\n"
      "  source <(mrm-ftc completion bash)\n"
      "Exit codes: 0 ok, 1 error, 2 bad input, 3 diverged.");
  app.require_subcommand(1);

  std::vector<std::pair<std::unique_ptr<Command>, CLI::App*>> commands;
  for (auto make :
       {simulate_command, validate_command, export_mjcf_command, export_firmware_command, replay_command, pil_command,
        reproduce_command, campaign_command, tune_command, benchmark_command, completion_command}) {
    std::unique_ptr<Command> c = make();
    CLI::App* sub = c->define(app);
    commands.emplace_back(std::move(c), sub);
  }

  // An unknown command or option is named (with a suggestion) before CLI11 would answer with
  // what is missing instead.
  if (const std::string unknown = unknown_argument(app, argc, argv); !unknown.empty()) {
    std::fprintf(stderr, "%s\n", unknown.c_str());
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string who = "mrm-ftc";
    for (const auto& [command, sub] : commands)
      if (*sub) who += " " + sub->get_name();
    std::fprintf(stderr, "%s: %s (see %s --help)\n", who.c_str(), e.what(), who.c_str());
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
