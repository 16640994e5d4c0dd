// `mrm-ftc simulate SCENARIO --out DIR [--controller TYPE]`: one run, DIR/trajectory.csv and
// DIR/summary.json written as one transaction.
#include <fmt/format.h>

#include <string>

#include "command.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "run_scenario.hpp"

namespace mrm::app {
namespace {

std::string controller_type_list() { return fmt::format("{}", fmt::join(controller_types(), ", ")); }

class Simulate final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("simulate", "Run a scenario; write DIR/trajectory.csv and DIR/summary.json");
    c->add_option("scenario", scenario_, "Scenario file (YAML)")->required()->type_name("FILE");
    c->add_option("--out", out_dir_, "Output directory: new, empty, or written by mrm-ftc; replaced as a whole")
        ->required()
        ->type_name("DIR");
    c->add_option("--controller", controller_,
                  "Run this controller type with its default gains instead (" + controller_type_list() + ")")
        ->type_name("TYPE");
    c->footer("Example: mrm-ftc simulate scenarios/paper_fault.yaml --out out/fault --controller nn_itsmc");
    return c;
  }

  int run() override {
    PreparedRun p = prepare_run(scenario_, controller_);
    const RunSummary summary = execute_run(p, out_dir_);
    fmt::print("{}: {} on {} ({} joints), {} periods of {} s, wall {:.3f} s\n", scenario_, p.scenario().controller.type,
               p.scenario().model.name, p.scenario().model.dof(), summary.steps, p.scenario().simulation.control_period,
               summary.wall_time_s);
    if (summary.has_reference)
      for (std::size_t i = 0; i < summary.joints.size(); ++i)
        fmt::print("  joint {}: rmse {:.3e} rad, max |e| {:.3e} rad, max |tau| {:.3f} N m\n", i + 1,
                   summary.joints[i].rmse, summary.joints[i].max_abs_error, summary.joints[i].max_abs_tau);
    fmt::print("  wrote {}/trajectory.csv and {}/summary.json\n", out_dir_, out_dir_);
    if (summary.diverged) {
      fmt::print(stderr, "{}: diverged at t = {} s ({})\n", scenario_, summary.diverged_at, summary.diverged_reason());
      return kExitDiverged;
    }
    return 0;
  }

 private:
  std::string scenario_, out_dir_, controller_;
};

}  // namespace

std::unique_ptr<Command> simulate_command() { return std::make_unique<Simulate>(); }

}  // namespace mrm::app
