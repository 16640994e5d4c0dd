#include <fmt/core.h>

#include <chrono>
#include <ctime>
#include <memory>

#include "command.hpp"
#include "mrm/campaign/campaign.hpp"
#include "mrm/multibody/batched_dynamics.hpp"
#include "mrm/tuning/job.hpp"
#include "progress.hpp"
#include "tune_options.hpp"

namespace mrm::app {
namespace {

int run_tune_command(const TuneCommand& cmd) {
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const int lanes = cmd.lanes > 0 ? cmd.lanes : lane_width();
  std::unique_ptr<Progress> progress;
  std::size_t current = 0;
  const TuningSpec* tuning_spec = nullptr;  // the job's, from on_start on
  TuningJobHooks hooks;
  hooks.on_start = [&](const TuningSpec& spec, int workers) {
    tuning_spec = &spec;
    fmt::print(
        "{}: {} controllers x {} evaluations ({} x {} generations + 1) on {} training episodes, {} worker(s){}\n",
        cmd.file, spec.controllers.size(), spec.budget, spec.algorithm.name, spec.generations(),
        spec.training_episodes(), workers,
        lanes > 1 ? fmt::format(", in lockstep batches of up to {} ({}: {} doubles per instruction)", lanes, lane_isa(),
                                lane_width())
                  : std::string());
    std::fflush(stdout);
    current = spec.controllers.size();
  };
  hooks.on_progress = [&](std::size_t c, long done) {
    if (c != current) {
      if (progress) progress->finish();
      progress =
          std::make_unique<Progress>(tuning_spec->budget, 0, "tune " + tuning_spec->controllers[c].name, "evaluations");
      current = c;
    }
    progress->set_done(done);
  };
  hooks.on_tuned = [&](const TuningSpec& spec, const TuningResult& result) {
    if (progress) progress->finish();
    for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
      const auto& t = result.controllers[c];
      std::string objective;
      for (double f : t.history[t.best].objectives)
        objective += fmt::format("{}{:.6g}", objective.empty() ? "" : ", ", f);
      fmt::print("  {}: best objective {} at evaluation {} of {}\n", spec.controllers[c].name, objective, t.best + 1,
                 t.history.size());
    }
    const double tuning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // The process's CPU time (every thread's) beside the wall time: the machine may be shared.
    const double cpu_s = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    fmt::print("  tuning took {:.1f} s ({:.1f} s CPU)\n", tuning_s, cpu_s);
    std::fflush(stdout);
  };
  hooks.on_held_out = [&](std::size_t k, const CampaignSpec& h, const CampaignResult& r) {
    fmt::print("  held out {}: {} episodes x {} controllers\n", tuning_spec->held_out[k].name, r.episodes,
               h.controllers.size());
  };
  hooks.on_held_out_front = [&](std::size_t k, const CampaignSpec& h, const CampaignResult& r) {
    fmt::print("  held out {}, front points: {} episodes x {} points\n", tuning_spec->held_out[k].name, r.episodes,
               h.controllers.size());
  };
  TuningJob job{cmd.file, cmd.out_dir, cmd.workers, !cmd.no_figures};
  job.lanes = lanes;
  const TuningJobResult r = run_tuning_job(job, hooks);
  const bool pareto = r.spec.objective.form == ObjectiveForm::pareto;
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("  wrote {}/history.csv, tuning.json, <controller>/tuned.yaml{}{}{} in {:.1f} s\n", cmd.out_dir,
             pareto ? ", <controller>/front.csv" : "",
             r.spec.held_out.empty()     ? ""
             : r.spec.held_out_front > 0 ? ", held_out/<class>/, held_out_front/<class>/"
                                         : ", held_out/<class>/",
             cmd.no_figures      ? ""
             : r.figures_written ? ", figures/"
                                 : " (no figures)",
             total_s);
  return cmd.no_figures || r.figures_written ? 0 : 1;
}

// mrm-ftc-tune's tune (mrm-ftc's execs it: tune_forward.cpp). Exit code: 0 done, 1 the figures
// could not be made (the tables are written). Bad input throws InputError before anything runs or
// is written.
class Tune final : public Command {
 public:
  CLI::App* define(CLI::App& app) override { return define_tune(app, cmd_); }
  int run() override { return run_tune_command(cmd_); }

 private:
  TuneCommand cmd_;
};

}  // namespace

std::unique_ptr<Command> tune_command() { return std::make_unique<Tune>(); }

}  // namespace mrm::app
