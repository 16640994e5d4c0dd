#include <fmt/core.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "campaign_mpi.hpp"
#include "command.hpp"
#include "mrm/campaign/campaign.hpp"
#include "mrm/campaign/journal.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/output/figure_script.hpp"
#include "mrm/output/output_transaction.hpp"
#include "progress.hpp"

namespace mrm::app {

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

namespace {

struct CampaignCommand {
  std::string file, out_dir;
  int workers = 0;  // 0: hardware threads (1 per rank under mpirun)
  bool resume = false;
  bool no_figures = false;
};

namespace fs = std::filesystem;

// The resume state lives beside DIR (DIR itself is replaced whole by the output transaction):
// PARENT/.BASE.mrm-campaign/journal. Removed once the outputs are committed.
fs::path state_dir(const std::string& out_dir) {
  fs::path p = fs::absolute(out_dir).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  return p.parent_path() / ("." + p.filename().string() + ".mrm-campaign");
}

int run_campaign_command(const CampaignCommand& cmd) {
  const auto start = std::chrono::steady_clock::now();
  MpiSession mpi;
  CampaignSpec spec;
  int dof = 0;
  const int workers = cmd.workers > 0  ? cmd.workers
                      : mpi.size() > 1 ? 1
                                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  try {
    spec = load_campaign_file(cmd.file);
    // Every drawn scenario is checked before anything runs or is written (each rank checks all:
    // the same answer everywhere, no rank waits for another).
    dof = validate_campaign(spec, workers);
  } catch (const InputError&) {
    if (mpi.rank() != 0) return 2;  // rank 0 says it
    throw;
  }
  if (mpi.rank() != 0) {
    mpi_run_episodes(mpi, spec, dof, workers, {}, {});
    return 0;
  }

  // DIR is checked (and its transaction opened) before the run, not after hours of it.
  OutputTransaction out(cmd.out_dir);
  const fs::path state = state_dir(cmd.out_dir);
  const std::string journal_path = (state / "journal").string();
  std::vector<EpisodeRow> finished = cmd.resume ? read_journal(journal_path, spec, dof) : std::vector<EpisodeRow>{};
  fs::create_directories(state);
  CampaignJournal journal = cmd.resume ? CampaignJournal(journal_path) : CampaignJournal(journal_path, spec, dof);
  const long already = static_cast<long>(finished.size() / spec.controllers.size());
  if (cmd.resume)
    fmt::print(stderr, "campaign: resuming, {} of {} episodes already done\n", already, spec.episode_count());
  Progress progress(spec.episode_count(), already);
  auto on_episode = [&](const std::vector<EpisodeRow>& rows) {
    journal.append(rows);
    progress.episode_done();
  };

  CampaignResult result;
  if (mpi.size() > 1) {
    std::vector<char> have(static_cast<std::size_t>(spec.episode_count()), 0);
    for (const auto& r : finished) have[static_cast<std::size_t>(r.episode)] = 1;
    std::vector<long> todo;
    for (long e = 0; e < spec.episode_count(); ++e)
      if (!have[static_cast<std::size_t>(e)]) todo.push_back(e);
    std::vector<EpisodeRow> rows = std::move(finished);
    mpi_run_episodes(mpi, spec, dof, workers, todo, [&](std::vector<EpisodeRow>&& done) {
      on_episode(done);
      for (auto& r : done) rows.push_back(std::move(r));
    });
    result = assemble_result(spec, dof, std::move(rows));
  } else {
    CampaignOptions options;
    options.workers = workers;
    options.finished = std::move(finished);
    options.on_episode = on_episode;
    options.validate = false;  // done above
    result = run_campaign(spec, options);
  }
  progress.finish();

  out.write_text("episodes.csv", episodes_csv(spec, result));
  out.write_text("summary.json", summary_json(spec, result));
  out.write_text("summary.md", summary_md(spec, result));
  // The script reads the tables from the staging directory and adds DIR/figures/ to it.
  const bool figures = cmd.no_figures || run_figure_script("mrm-ftc campaign", "plot_campaign.py", out.staging_dir());
  out.commit();
  std::error_code ec;
  fs::remove_all(state, ec);

  long diverged = 0;
  for (const auto& r : result.rows) diverged += r.metrics.diverged;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{}: {} episodes x {} controllers ({} runs, {} diverged) on {} worker(s){} in {:.2f} s\n", cmd.file,
             result.episodes, spec.controllers.size(), result.rows.size(), diverged, workers,
             mpi.size() > 1 ? fmt::format(" x {} ranks", mpi.size()) : std::string(), wall);
  fmt::print("  wrote {0}/episodes.csv, {0}/summary.json, {0}/summary.md{1}\n", cmd.out_dir,
             cmd.no_figures ? ""
             : figures      ? fmt::format(", {}/figures/", cmd.out_dir)
                            : " (no figures)");
  return figures ? 0 : 1;
}

// Exit code: 0 done (diverged episodes are results), 1 the figures could not be made (the
// tables are written). Bad input throws InputError before anything is written.
class Campaign final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("campaign",
                                 "Run a campaign: many episodes with drawn or swept parameters, "
                                 "each with every listed controller; write DIR/episodes.csv, "
                                 "DIR/summary.json, DIR/summary.md and DIR/figures/");
    c->add_option("file", cmd_.file, "Campaign file (YAML, docs/campaigns.md)")->required();
    c->add_option("--out", cmd_.out_dir, "Output directory (replaced as a whole when the campaign ends)")->required();
    c->add_option("--workers", cmd_.workers, "Threads (default: the hardware threads; 1 per rank under mpirun)")
        ->check(CLI::PositiveNumber);
    c->add_flag("--resume", cmd_.resume,
                "Continue an interrupted run into the same DIR: only unfinished episodes run again");
    c->add_flag("--no-figures", cmd_.no_figures, "Skip DIR/figures/ (everything else is the same)");
    c->footer(
        "Example: mrm-ftc campaign scenarios/campaigns/fault_robustness.yaml --out out/robustness --workers 2\n"
        "Under MPI: mpirun -n 4 mrm-ftc campaign FILE --out DIR (rank 0 writes DIR)");
    return c;
  }
  int run() override { return run_campaign_command(cmd_); }

 private:
  CampaignCommand cmd_;
};

}  // namespace

std::unique_ptr<Command> campaign_command() { return std::make_unique<Campaign>(); }

}  // namespace mrm::app
