// mrm-ftc: the command-line tool. Exit codes: 0 ok, 2 bad input (one message on stderr, no
// output files), 3 the simulation diverged (outputs written, summary says when), 1 other errors.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fmt/format.h>
#include <iostream>
#include <string>

#include "mrm/controllers/factory.hpp"
#include "mrm/io/input_error.hpp"
#include "mrm/io/robot_file.hpp"
#include "mrm/mjcf.hpp"
#include "campaign.hpp"
#include "mrm/output_transaction.hpp"
#include "mrm/study.hpp"
#include "reproduce.hpp"
#include "run_scenario.hpp"
#include "tune.hpp"

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitDiverged = 3;

std::string controller_list() { return fmt::format("{}", fmt::join(mrm::controller_types(), ", ")); }

int run_simulate(const std::string& scenario_path, const std::string& out_dir, const std::string& controller) {
  mrm::app::PreparedRun p = mrm::app::prepare_run(scenario_path, controller);
  const mrm::RunSummary summary = mrm::app::execute_run(p, out_dir);
  fmt::print("{}: {} on {} ({} joints), {} periods of {} s, wall {:.3f} s\n", scenario_path,
             p.scenario().controller.type, p.scenario().model.name, p.scenario().model.dof(), summary.steps,
             p.scenario().simulation.control_period, summary.wall_time_s);
  if (summary.has_reference)
    for (std::size_t i = 0; i < summary.joints.size(); ++i)
      fmt::print("  joint {}: rmse {:.3e} rad, max |e| {:.3e} rad, max |tau| {:.3f} N m\n", i + 1,
                 summary.joints[i].rmse, summary.joints[i].max_abs_error, summary.joints[i].max_abs_tau);
  fmt::print("  wrote {}/trajectory.csv and {}/summary.json\n", out_dir, out_dir);
  if (summary.diverged) {
    fmt::print(stderr, "{}: diverged at t = {} s ({})\n", scenario_path, summary.diverged_at, summary.diverged_reason);
    return kExitDiverged;
  }
  return 0;
}

int run_validate(const std::string& scenario_path, const std::string& controller) {
  const mrm::app::PreparedRun p = mrm::app::prepare_run(scenario_path, controller);
  fmt::print("{}: valid ({} joints, robot {}, controller {}, {} s at {} s per period)\n", scenario_path,
             p.scenario().model.dof(), p.scenario().model.name, p.scenario().controller.type,
             p.scenario().simulation.duration, p.scenario().simulation.control_period);
  return 0;
}

int run_export_mjcf(const std::string& robot_path, double timestep, const std::string& integrator) {
  const mrm::Model model = mrm::load_robot_file(robot_path);
  std::cout << mrm::export_mjcf(model, timestep, integrator);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  mrm::remove_output_staging_on_signals();  // Ctrl-C or kill leaves no staging directory beside --out
  CLI::App app{"mrm-ftc: decentralized fault-tolerant control of modular robot manipulators"};
  app.footer(
      "Examples:\n"
      "  mrm-ftc simulate scenarios/paper_no_fault.yaml --out out/no_fault\n"
      "  mrm-ftc simulate scenarios/paper_fault.yaml --out out/pid --controller pid_smc\n"
      "  mrm-ftc validate scenarios/paper_fault.yaml\n"
      "  mrm-ftc reproduce --out out/reproduction\n"
      "  mrm-ftc campaign scenarios/campaigns/fault_robustness.yaml --out out/robustness\n"
      "  mrm-ftc tune scenarios/fair_comparison/tuning.yaml --out out/tuning\n"
      "  mrm-ftc export-mjcf models/mrm3.yaml > mrm3.xml\n"
      "Exit codes: 0 ok, 1 error, 2 bad input, 3 diverged.");
  app.require_subcommand(1);

  std::string scenario, out_dir, controller;
  auto* simulate = app.add_subcommand("simulate", "Run a scenario; write DIR/trajectory.csv and DIR/summary.json");
  simulate->add_option("scenario", scenario, "Scenario file (YAML)")->required();
  simulate->add_option("--out", out_dir, "Output directory: new, empty, or written by mrm-ftc; replaced as a whole")->required();
  simulate->add_option("--controller", controller, "Run this controller type with its default gains instead (" + controller_list() + ")");
  simulate->footer("Example: mrm-ftc simulate scenarios/paper_fault.yaml --out out/fault --controller nn_itsmc");

  std::string validate_scenario, validate_controller;
  auto* validate = app.add_subcommand("validate", "Check a scenario (and its robot and controller) without running it");
  validate->add_option("scenario", validate_scenario, "Scenario file (YAML)")->required();
  validate->add_option("--controller", validate_controller, "Check with this controller type instead");
  validate->footer("Example: mrm-ftc validate scenarios/paper_no_fault.yaml");

  std::string robot;
  double timestep = 1e-4;
  std::string integrator = "RK4";
  auto* export_mjcf = app.add_subcommand("export-mjcf", "Print a robot file as MuJoCo MJCF (armature, damping, gear)");
  export_mjcf->add_option("robot", robot, "Robot file (YAML)")->required();
  export_mjcf->add_option("--timestep", timestep, "MuJoCo timestep, s")->check(CLI::PositiveNumber);
  export_mjcf->add_option("--integrator", integrator, "MuJoCo integrator")->check(CLI::IsMember({"RK4", "Euler"}));
  export_mjcf->footer("Example: mrm-ftc export-mjcf models/mrm3.yaml --timestep 1e-4 > mrm3.xml");

  std::string reproduce_out, study_file;
  int jobs = 0;
  auto* reproduce = app.add_subcommand("reproduce", "Rerun the paper's simulation study (or another study file): Table 1 and Figures 2-7");
  reproduce->add_option("--out", reproduce_out, "Output directory: new, empty, or written by mrm-ftc; replaced as a whole")->required();
  reproduce->add_option("--study", study_file, "Study file (YAML; default: the paper's, " + mrm::default_study_file() + ")");
  reproduce->add_option("--jobs", jobs, "Parallel runs (default: the number of cores)")->check(CLI::NonNegativeNumber);
  reproduce->footer("Example: mrm-ftc reproduce --out out/reproduction");

  mrm::app::CampaignCommand campaign_cmd;
  auto* campaign = app.add_subcommand("campaign", "Run a campaign: many episodes with drawn or swept parameters, "
                                                  "each with every listed controller; write DIR/episodes.csv, "
                                                  "DIR/summary.json, DIR/summary.md and DIR/figures/");
  campaign->add_option("file", campaign_cmd.file, "Campaign file (YAML, docs/campaigns.md)")->required();
  campaign->add_option("--out", campaign_cmd.out_dir, "Output directory (replaced as a whole when the campaign ends)")
      ->required();
  campaign->add_option("--workers", campaign_cmd.workers, "Threads (default: the hardware threads; 1 per rank under mpirun)")
      ->check(CLI::PositiveNumber);
  campaign->add_flag("--resume", campaign_cmd.resume,
                     "Continue an interrupted run into the same DIR: only unfinished episodes run again");
  campaign->add_flag("--no-figures", campaign_cmd.no_figures, "Skip DIR/figures/ (everything else is the same)");
  campaign->footer("Example: mrm-ftc campaign scenarios/campaigns/fault_robustness.yaml --out out/robustness --workers 2\n"
                   "Under MPI: mpirun -n 4 mrm-ftc campaign FILE --out DIR (rank 0 writes DIR)");

  mrm::app::TuneCommand tune_cmd;
  auto* tune = app.add_subcommand("tune", "Tune controller gains with one evaluation budget for all (pagmo2) on "
                                          "campaign-drawn training episodes, then judge them on held-out campaigns; "
                                          "write DIR/history.csv, DIR/<controller>/tuned.yaml, DIR/held_out/, DIR/figures/");
  tune->add_option("file", tune_cmd.file, "Tuning file (YAML, docs/tuning.md)")->required();
  tune->add_option("--out", tune_cmd.out_dir, "Output directory (replaced as a whole at the end)")->required();
  tune->add_option("--workers", tune_cmd.workers, "Threads (default: the hardware threads)")->check(CLI::PositiveNumber);
  tune->add_flag("--no-figures", tune_cmd.no_figures, "Skip the figures (everything else is the same)");
  tune->footer("Example: mrm-ftc tune scenarios/fair_comparison/tuning.yaml --out out/tuning --workers 2");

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
    if (*simulate) return run_simulate(scenario, out_dir, controller);
    if (*validate) return run_validate(validate_scenario, validate_controller);
    if (*export_mjcf) return run_export_mjcf(robot, timestep, integrator);
    if (*reproduce) return mrm::app::run_reproduce(reproduce_out, study_file, jobs);
    if (*campaign) return mrm::app::run_campaign_command(campaign_cmd);
    if (*tune) return mrm::app::run_tune_command(tune_cmd);
  } catch (const mrm::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mrm-ftc: %s\n", e.what());
    return 1;
  }
  return 1;
}
