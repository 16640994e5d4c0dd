// `mrm-ftc pil SCENARIO --out DIR [--target m4f|m7] [--delay-periods 0|1] [--lost-frames P]
// [--seed S] [--firmware FILE] [--timeout S] [--max-emulators N] [--controller TYPE]`:
// processor-in-the-loop. The host plant in lockstep with one emulated processor per joint module
// (QEMU), each running its module's firmware on only its own signals; DIR/trajectory.csv and
// DIR/summary.json as `simulate` writes them, DIR/pil.json with the closed-loop difference from
// the host run of the same scenario (docs/embedded.md). Everything is checked before any output
// exists; a module that stops answering is an error naming it (exit 1), and no emulator outlives
// the command (they die with it, also when it is killed).
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "command.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/pil/pil_run.hpp"

namespace mrm::app {
namespace {

class Pil final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("pil", "Processor-in-the-loop: each joint's controller on its own emulated processor");
    c->add_option("scenario", scenario_, "Scenario file (YAML)")->required();
    c->add_option("--out", out_dir_, "Output directory: new, empty, or written by mrm-ftc; replaced as a whole")
        ->required();
    c->add_option("--target", options_.target,
                  "The modules' processor: m4f (Cortex-M4F, float) or m7 (Cortex-M7, double)");
    c->add_option("--delay-periods", options_.link.delay_periods,
                  "0, or 1: each command is applied one control period late (the computation's time)");
    c->add_option("--lost-frames", options_.link.lost_frames,
                  "Probability that a module's frame of a period is lost (the drive holds its last command)");
    c->add_option("--seed", options_.link.seed, "Seed of the lost frames' draws");
    c->add_option("--firmware", options_.firmware, "Firmware image instead of the shipped one of the target");
    c->add_option("--timeout", options_.emulator.timeout_s,
                  "Seconds a module may take to answer before it is an error");
    c->add_option("--max-emulators", options_.max_emulators,
                  "The most emulated processors to run (default: 4 per core)");
    c->add_option("--controller", options_.controller, "Run this controller type with its default gains instead");
    c->footer("Example: mrm-ftc pil scenarios/paper_fault.yaml --out out/pil --target m4f");
    return c;
  }

  int run() override {
    if (options_.link.delay_periods != 0 && options_.link.delay_periods != 1)
      throw InputError(SourceLocation{"command line", 0, "--delay-periods"},
                       fmt::format("0 or 1 (got {})", options_.link.delay_periods));
    if (!(options_.link.lost_frames >= 0.0 && options_.link.lost_frames < 1.0))
      throw InputError(SourceLocation{"command line", 0, "--lost-frames"},
                       fmt::format("a probability in [0, 1) (got {})", options_.link.lost_frames));
    if (!(options_.emulator.timeout_s > 0.0))
      throw InputError(SourceLocation{"command line", 0, "--timeout"},
                       fmt::format("a number of seconds > 0 (got {})", options_.emulator.timeout_s));
    options_.provenance = provenance();
    const Scenario scenario = load_scenario_file(scenario_);
    OutputTransaction out(out_dir_);
    nlohmann::json report;
    const RunSummary summary = pil::run_pil(scenario, options_, out, report);
    out.commit();
    fmt::print("{}: {} on {} emulated {} ({}), {} periods, wall {:.1f} s ({:.2f} s per simulated second)\n", scenario_,
               report["controller"].get<std::string>(), scenario.model.dof(),
               report["target"]["cpu"].get<std::string>(), report["target"]["machine"].get<std::string>(),
               summary.steps, summary.wall_time_s, report["wall_time"]["pil_per_simulated_second"].get<double>());
    for (const auto& j : report["joints"])
      fmt::print(
          "  joint {}: rmse {:.4e} rad (host {:.4e}), |q - q_host| rms {:.2e} max {:.2e} rad, {:.0f} "
          "instructions per update (max {:.0f})\n",
          j["joint"].get<int>(), j["rmse_rad"]["pil"].get<double>(), j["rmse_rad"]["host"].get<double>(),
          j["q_difference_rms_rad"].get<double>(), j["q_difference_max_abs_rad"].get<double>(),
          j["instructions_per_update"]["mean"].get<double>(), j["instructions_per_update"]["max"].get<double>());
    fmt::print("  wrote {}/trajectory.csv, {}/summary.json and {}/pil.json\n", out_dir_, out_dir_, out_dir_);
    if (summary.diverged) {
      fmt::print(stderr, "{}: diverged at t = {} s ({})\n", scenario_, summary.diverged_at, summary.diverged_reason());
      return kExitDiverged;
    }
    return 0;
  }

 private:
  std::string provenance() const {
    std::ostringstream s;
    s << "mrm-ftc pil " << scenario_ << " --out " << out_dir_ << " --target " << options_.target;
    if (options_.link.delay_periods) s << " --delay-periods " << options_.link.delay_periods;
    if (options_.link.lost_frames > 0.0)
      s << " --lost-frames " << options_.link.lost_frames << " --seed " << options_.link.seed;
    if (!options_.firmware.empty()) s << " --firmware " << options_.firmware;
    if (!options_.controller.empty()) s << " --controller " << options_.controller;
    return s.str();
  }

  std::string scenario_, out_dir_;
  pil::PilOptions options_;
};

}  // namespace

std::unique_ptr<Command> pil_command() { return std::make_unique<Pil>(); }

}  // namespace mrm::app
