#include <fmt/core.h>

#include <chrono>
#include <thread>

#include "command.hpp"
#include "mrm/campaign/campaign.hpp"
#include "mrm/output/figure_script.hpp"
#include "mrm/output/output_transaction.hpp"
#include "mrm/tuning/tuning.hpp"
#include "progress.hpp"

namespace mrm::app {
namespace {

struct TuneCommand {
  std::string file, out_dir;
  int workers = 0;  // 0: the hardware threads
  bool no_figures = false;
};

int run_tune_command(const TuneCommand& cmd) {
  const auto start = std::chrono::steady_clock::now();
  const TuningSpec spec = load_tuning_file(cmd.file);  // everything checked before DIR is touched
  OutputTransaction out(cmd.out_dir);
  const int workers =
      cmd.workers > 0 ? cmd.workers : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  fmt::print("{}: {} controllers x {} evaluations ({} x {} generations + 1) on {} training episodes, {} worker(s)\n",
             cmd.file, spec.controllers.size(), spec.budget, spec.algorithm.name, spec.generations(),
             spec.training_episodes(), workers);
  std::fflush(stdout);

  std::unique_ptr<Progress> progress;
  std::size_t current = spec.controllers.size();
  const TuningResult result = run_tuning(spec, workers, [&](std::size_t c, long done) {
    if (c != current) {
      if (progress) progress->finish();
      progress = std::make_unique<Progress>(spec.budget, 0, "tune " + spec.controllers[c].name, "evaluations");
      current = c;
    }
    progress->set_done(done);
  });
  if (progress) progress->finish();

  out.write_text("history.csv", history_csv(spec, result));
  out.write_text("tuning.json", tuning_json(spec, result));
  const bool pareto = spec.objective.form == ObjectiveForm::pareto;
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    const std::string& name = spec.controllers[c].name;
    out.write_text(name + "/tuned.yaml", tuned_yaml(spec, result, c));
    if (pareto) out.write_text(name + "/front.csv", front_csv(spec, result, c));
    const auto& t = result.controllers[c];
    std::string objective;
    for (double f : t.history[t.best].objectives)
      objective += fmt::format("{}{:.6g}", objective.empty() ? "" : ", ", f);
    fmt::print("  {}: best objective {} at evaluation {} of {}\n", name, objective, t.best + 1, t.history.size());
  }
  const double tuning_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("  tuning took {:.1f} s\n", tuning_s);
  std::fflush(stdout);

  bool figures = true;
  for (std::size_t k = 0; k < spec.held_out.size(); ++k) {
    const CampaignSpec h = held_out_campaign(spec, result, k);
    CampaignOptions options;
    options.workers = workers;
    const CampaignResult r = run_campaign(h, options);
    const std::string dir = "held_out/" + spec.held_out[k].name;
    out.write_text(dir + "/episodes.csv", episodes_csv(h, r));
    out.write_text(dir + "/summary.json", summary_json(h, r));
    out.write_text(dir + "/summary.md", summary_md(h, r));
    fmt::print("  held out {}: {} episodes x {} controllers\n", spec.held_out[k].name, r.episodes,
               h.controllers.size());
    if (!cmd.no_figures)
      figures = run_figure_script("mrm-ftc tune", "plot_campaign.py", out.staging_dir() + "/" + dir) && figures;
  }
  if (!cmd.no_figures) figures = run_figure_script("mrm-ftc tune", "plot_tuning.py", out.staging_dir()) && figures;
  out.commit();
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("  wrote {}/history.csv, tuning.json, <controller>/tuned.yaml{}{}{} in {:.1f} s\n", cmd.out_dir,
             pareto ? ", <controller>/front.csv" : "", spec.held_out.empty() ? "" : ", held_out/<class>/",
             cmd.no_figures ? ""
             : figures      ? ", figures/"
                            : " (no figures)",
             total_s);
  return figures ? 0 : 1;
}

// Exit code: 0 done, 1 the figures could not be made (the tables are written). Bad input throws
// InputError before anything runs or is written.
class Tune final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("tune",
                                 "Tune controller gains with one evaluation budget for all (pagmo2) on "
                                 "campaign-drawn training episodes, then judge them on held-out campaigns; "
                                 "write DIR/history.csv, DIR/<controller>/tuned.yaml, DIR/held_out/, DIR/figures/");
    c->add_option("file", cmd_.file, "Tuning file (YAML, docs/tuning.md)")->required();
    c->add_option("--out", cmd_.out_dir, "Output directory (replaced as a whole at the end)")->required();
    c->add_option("--workers", cmd_.workers, "Threads (default: the hardware threads)")->check(CLI::PositiveNumber);
    c->add_flag("--no-figures", cmd_.no_figures, "Skip the figures (everything else is the same)");
    c->footer("Example: mrm-ftc tune scenarios/fair_comparison/tuning.yaml --out out/tuning --workers 2");
    return c;
  }
  int run() override { return run_tune_command(cmd_); }

 private:
  TuneCommand cmd_;
};

}  // namespace

std::unique_ptr<Command> tune_command() { return std::make_unique<Tune>(); }

}  // namespace mrm::app
