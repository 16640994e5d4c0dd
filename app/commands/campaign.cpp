#include <fmt/core.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "campaign_mpi.hpp"
#include "command.hpp"
#include "mrm/campaign/campaign.hpp"
#include "mrm/campaign/job.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/multibody/batched_dynamics.hpp"
#include "progress.hpp"

namespace mrm::app {

namespace {

// This machine's name (for a message of a rank's own, which may run on another node).
std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("unknown host");
}

struct CampaignCommand {
  std::string file, out_dir;
  int workers = 0;  // 0: hardware threads (1 per rank under mpirun)
  bool resume = false;
  bool no_figures = false;
  bool isolate = false;
  int lanes = 0;  // episodes per lockstep batch; 0: the processor's lane width
};

int run_campaign_command(const CampaignCommand& cmd) {
  const auto start = std::chrono::steady_clock::now();
  // Under mpirun each rank's first batch runs while MPI_Init waits (MpiPrestart).
  MpiPrestart prestart(cmd.file, cmd.workers, cmd.lanes > 0 ? cmd.lanes : lane_width(), cmd.resume, cmd.isolate);
  MpiSession mpi(&prestart);
  CampaignJob job{cmd.file,   cmd.out_dir,     cmd.workers > 0 ? cmd.workers : mpi.size() > 1 ? 1 : 0,
                  cmd.resume, !cmd.no_figures, cmd.isolate};
  job.lanes = cmd.lanes > 0 ? cmd.lanes : lane_width();
  if (cmd.isolate && mpi.size() > 1)
    throw InputError(SourceLocation{"command line", 0, "--isolate"},
                     "a run without mpirun (--isolate forks from a process with one thread; MPI's are not)");
  if (mpi.rank() != 0) {
    // The ranks split the check of the drawn scenarios and agree on its answer
    // (mpi_validate_campaign); rank 0 says what is wrong, the others only stop. A rank that cannot
    // load the campaign (its files may not be rank 0's) says so itself when rank 0 could.
    CampaignSpec spec;
    try {
      spec = load_campaign_file(cmd.file);
    } catch (const std::exception& e) {
      if (mpi_load_failed(mpi) == mpi.rank())
        std::fprintf(stderr, "rank %d of %d (%s): %s\n", mpi.rank(), mpi.size(), host_name().c_str(), e.what());
      return dynamic_cast<const InputError*>(&e) ? 2 : 1;
    }
    int dof = 0;
    try {
      spec.isolate_plugins = cmd.isolate;
      dof = mpi_validate_campaign(mpi, spec, job.workers, {});
    } catch (const InputError&) {
      return 2;
    } catch (const MpiStoppedByAnotherRank&) {
      return 2;
    }
    mpi_run_episodes(mpi, spec, dof, job.workers, job.lanes, {}, {}, &prestart);
    return 0;
  }

  std::unique_ptr<Progress> progress, check_progress;
  CampaignJobHooks hooks;
  // A long pre-check shows its progress (a line every few seconds, a bar on a terminal).
  hooks.on_check = [&](long checked, long total) {
    if (!check_progress)
      check_progress = std::make_unique<Progress>(total, 0, "campaign pre-check", "episodes checked");
    check_progress->set_done(checked);
  };
  hooks.on_start = [&](const CampaignSpec& spec, long episodes, long already) {
    if (check_progress && check_progress->elapsed() > 5.0) check_progress->finish();
    if (cmd.resume) fmt::print(stderr, "campaign: resuming, {} of {} episodes already done\n", already, episodes);
    (void)spec;
    progress = std::make_unique<Progress>(episodes, already);
  };
  hooks.on_episode = [&](const std::vector<EpisodeRow>&) { progress->episode_done(); };
  // Under MPI: between a passed pre-check and the hand-out the other ranks wait for work; an
  // error of rank 0's there (--resume without a journal, DIR unusable) must tell them to stop.
  bool ranks_waiting = false, ranks_agreed = false;
  if (mpi.size() > 1) {
    hooks.validator = [&](const CampaignSpec& spec, int workers, const CheckProgress& progress) {
      ranks_agreed = true;
      const int dof = mpi_validate_campaign(mpi, spec, workers, progress);
      ranks_waiting = true;
      return dof;
    };
    hooks.distributor = [&](const CampaignSpec& spec, int dof, int workers, const std::vector<long>& todo,
                            const std::function<void(std::vector<EpisodeRow> &&)>& done) {
      ranks_waiting = false;
      mpi_run_episodes(mpi, spec, dof, workers, job.lanes, todo, done, &prestart);
    };
  }
  CampaignJobResult r;
  try {
    r = run_campaign_job(job, hooks);
  } catch (const MpiStoppedByAnotherRank&) {
    return 2;  // the rank that could not load the campaign said why
  } catch (...) {
    if (ranks_waiting) mpi_stop_ranks(mpi);
    // Failed before the pre-check (loading the campaign): the other ranks wait in it.
    if (mpi.size() > 1 && !ranks_agreed) mpi_load_failed(mpi);
    if (mpi.size() > 1) {
      // Said here, as main() would, not after MPI_Finalize (MpiSession's destructor), which waits
      // for the other ranks: mpirun ends the job when one of them exits first with its code 2.
      try {
        throw;
      } catch (const InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return kExitBadInput;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "mrm-ftc: %s\n", e.what());
        return kExitError;
      }
    }
    throw;
  }
  if (progress) progress->finish();

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{}: {} episodes x {} controllers ({} runs, {} diverged) on {} worker(s){}{} in {:.2f} s\n", cmd.file,
             r.result.episodes, r.spec.controllers.size(), r.result.rows.size(), r.diverged_runs, r.workers,
             mpi.size() > 1 ? fmt::format(" x {} ranks", mpi.size()) : std::string(),
             job.lanes > 1 ? fmt::format(", in lockstep batches of up to {} ({}: {} doubles per instruction)",
                                         job.lanes, lane_isa(), lane_width())
                           : std::string(),
             wall);
  fmt::print("  wrote {0}/episodes.csv, {0}/summary.json, {0}/summary.md{1}\n", cmd.out_dir,
             cmd.no_figures      ? ""
             : r.figures_written ? fmt::format(", {}/figures/", cmd.out_dir)
                                 : " (no figures)");
  return cmd.no_figures || r.figures_written ? 0 : 1;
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
    c->add_option("file", cmd_.file, "Campaign file (YAML, docs/campaigns.md)")->required()->type_name("FILE");
    c->add_option("--out", cmd_.out_dir, "Output directory (replaced as a whole when the campaign ends)")
        ->required()
        ->type_name("DIR");
    c->add_option("--workers", cmd_.workers,
                  "Threads, 1 to 1024 (default: the hardware threads; 1 per rank under mpirun)")
        ->check(worker_count());
    c->add_option("--lanes", cmd_.lanes,
                  "Episodes stepped together per thread, 1 to " + std::to_string(mrm::kMaxLanes) +
                      " (default: the processor's SIMD width in doubles, 8 with AVX-512, 4 with AVX2, 2 otherwise; "
                      "under mpirun rank 0's sets the batches; 1 is one at a time; docs/performance.md, \"Episodes in "
                      "lockstep\")")
        ->check(lane_count());
    c->add_flag("--resume", cmd_.resume,
                "Continue an interrupted run into the same DIR: only unfinished episodes run again");
    c->add_flag("--no-figures", cmd_.no_figures, "Skip DIR/figures/ (everything else is the same)");
    c->add_flag("--isolate", cmd_.isolate,
                "Run each plugin controller's episode in a child process: a plugin that crashes ends its "
                "own row (diverged, controller_crashed), not the campaign (one worker; not under MPI)");
    c->footer(
        "Example: mrm-ftc campaign tests/fixtures/campaigns/fault_robustness.yaml --out out/robustness --workers 2\n"
        "Under MPI: mpirun -n 4 mrm-ftc campaign FILE --out DIR (rank 0 writes DIR; as root OpenMPI also wants\n"
        "--allow-run-as-root, and --oversubscribe for more ranks than cores)");
    return c;
  }
  int run() override { return run_campaign_command(cmd_); }

 private:
  CampaignCommand cmd_;
};

}  // namespace

std::unique_ptr<Command> campaign_command() { return std::make_unique<Campaign>(); }

}  // namespace mrm::app
