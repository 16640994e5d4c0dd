// `mrm-ftc validate SCENARIO [--controller TYPE]`: everything `simulate` checks, nothing run.
#include <fmt/format.h>

#include <string>

#include "command.hpp"
#include "run_scenario.hpp"

namespace mrm::app {
namespace {

class Validate final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("validate", "Check a scenario (and its robot and controller) without running it");
    c->add_option("scenario", scenario_, "Scenario file (YAML)")->required()->type_name("FILE");
    c->add_option("--controller", controller_, "Check with this controller type instead")->type_name("TYPE");
    c->footer("Example: mrm-ftc validate scenarios/paper_no_fault.yaml");
    return c;
  }

  int run() override {
    const PreparedRun p = prepare_run(scenario_, controller_);
    fmt::print("{}: valid ({} joints, robot {}, controller {}, {} s at {} s per period)\n", scenario_,
               p.scenario().model.dof(), p.scenario().model.name, p.scenario().controller.type,
               p.scenario().simulation.duration, p.scenario().simulation.control_period);
    return 0;
  }

 private:
  std::string scenario_, controller_;
};

}  // namespace

std::unique_ptr<Command> validate_command() { return std::make_unique<Validate>(); }

}  // namespace mrm::app
