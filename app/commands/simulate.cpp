// `mrm-ftc simulate SCENARIO --out DIR [--controller TYPE] [--record-signals]`: one run,
// DIR/trajectory.csv and DIR/summary.json written as one transaction; with --record-signals also
// DIR/signals/joint_I.bin, every control period's signals and command of each joint (what the
// firmware's replay reads: docs/embedded.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "command.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/output/run_output.hpp"
#include "mrm/pil/signal_trace.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "mrm/simulation/firmware_config.hpp"
#include "mrm/simulation/run.hpp"
#include "run_scenario.hpp"

namespace mrm::app {
namespace {

std::string controller_type_list() { return fmt::format("{}", fmt::join(controller_types(), ", ")); }

class Simulate final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("simulate", "Run a scenario; write DIR/trajectory.csv and DIR/summary.json");
    auto* scenario = c->add_option("scenario", scenario_, "Scenario file (YAML)")->type_name("FILE");
    c->add_option("--out", out_dir_, "Output directory: new, empty, or written by mrm-ftc; replaced as a whole")
        ->required()
        ->type_name("DIR");
    auto* controller = c->add_option("--controller", controller_,
                                     "Run this controller type instead, with its default gains (the scenario's own "
                                     "type: its gains as the file gives them; " +
                                         controller_type_list() + ")")
                           ->type_name("TYPE");
    auto* record = c->add_flag(
        "--record-signals", record_,
        "Also write DIR/signals/joint_I.bin: each joint's signals and command every period (for mrm-ftc replay)");
    auto* from = c->add_option("--from", from_,
                               "Run again the run that this summary.json records (its provenance block: the same "
                               "files, checked by their SHA-256, and the same controller)")
                     ->type_name("SUMMARY");
    from->excludes(scenario)->excludes(controller)->excludes(record);
    c->footer(
        "Example: mrm-ftc simulate scenarios/paper_fault.yaml --out out/fault --controller nn_itsmc\n"
        "         mrm-ftc simulate --from out/fault/summary.json --out out/again   (the same run, bitwise)");
    // One of the two is required (CLI11 cannot say "this or that"): its own message, as CLI11's.
    c->callback([this] {
      if (scenario_.empty() && from_.empty()) throw CLI::RequiredError("scenario (or --from SUMMARY)");
    });
    return c;
  }

  int run() override {
    PreparedRun p;
    pil::SignalRecorder* recorder = nullptr;
    if (record_) {
      const Scenario scenario = load_scenario_file(scenario_);
      const long periods = std::lround(scenario.simulation.duration / scenario.simulation.control_period);
      p.sim = make_simulator(
          scenario, controller_, {"command line", 0, "--controller"}, [&](std::unique_ptr<ArmController> c) {
            auto r = std::make_unique<pil::SignalRecorder>(std::move(c), periods, scenario.simulation.control_period,
                                                           "", std::vector<mrm_jc_config>{});
            recorder = r.get();
            return r;
          });
      // The modules' configs, when the controller has a firmware form (in the host's precision).
      const std::string& type = p.scenario().controller.type;
      const auto firmware_types = firmware_controller_types();
      recorder->set_controller(type,
                               std::find(firmware_types.begin(), firmware_types.end(), type) != firmware_types.end()
                                   ? firmware_configs(p.scenario(), 8)
                                   : std::vector<mrm_jc_config>{});
    } else {
      p = from_.empty() ? prepare_run(scenario_, controller_) : prepare_rerun(from_);
      if (!from_.empty()) scenario_ = p.scenario().file;
    }
    OutputTransaction out(out_dir_);
    const RunSummary summary = write_run(*p.sim, out);
    if (recorder) recorder->write(out, "signals/");
    out.commit();
    fmt::print("{}: {} on {} ({} joints), {} periods of {} s, wall {:.3f} s\n", scenario_, p.scenario().controller.type,
               p.scenario().model.name, p.scenario().model.dof(), summary.steps, p.scenario().simulation.control_period,
               summary.wall_time_s);
    if (summary.has_reference)
      for (std::size_t i = 0; i < summary.joints.size(); ++i)
        fmt::print("  joint {}: rmse {:.3e} rad, max |e| {:.3e} rad, max |tau| {:.3f} N m\n", i + 1,
                   summary.joints[i].rmse, summary.joints[i].max_abs_error, summary.joints[i].max_abs_tau);
    fmt::print("  wrote {}/trajectory.csv and {}/summary.json{}\n", out_dir_, out_dir_,
               recorder ? fmt::format(" and {}/signals/joint_*.bin", out_dir_) : "");
    if (summary.diverged) {
      fmt::print(stderr, "{}: diverged at t = {} s ({})\n", scenario_, summary.diverged_at, summary.diverged_reason());
      return kExitDiverged;
    }
    return 0;
  }

 private:
  std::string scenario_, out_dir_, controller_, from_;
  bool record_ = false;
};

}  // namespace

std::unique_ptr<Command> simulate_command() { return std::make_unique<Simulate>(); }

}  // namespace mrm::app
