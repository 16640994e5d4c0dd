#include "mrm/campaign/job.hpp"

#include <filesystem>
#include <system_error>

#include "mrm/campaign/journal.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/no_follow.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/output/figure_script.hpp"
#include "mrm/output/output_transaction.hpp"
#include "mrm/output/provenance.hpp"

namespace mrm {

namespace fs = std::filesystem;

std::string campaign_state_dir(const std::string& out_dir) {
  fs::path p = fs::absolute(out_dir).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  return (p.parent_path() / ("." + p.filename().string() + ".mrm-campaign")).string();
}

CampaignJobResult run_campaign_job(const CampaignJob& job, const CampaignJobHooks& hooks) {
  CampaignJobResult out;
  // --isolate forks from the campaign's process, which is safe only while it has one thread (a
  // lock another thread holds at the fork, in malloc or elsewhere, stays locked in the child).
  if (job.isolate && job.workers > 1)
    throw InputError(SourceLocation{"command line", 0, "--isolate"},
                     "one worker (--isolate forks a child per plugin run, which is safe only from a "
                     "process with one thread); got --workers " +
                         std::to_string(job.workers));
  out.workers = job.isolate ? 1 : job.workers > 0 ? job.workers : default_workers();
  out.spec = load_campaign_file(job.file);
  bind_external_controllers(out.spec, job.external, job.external_where);
  out.spec.isolate_plugins = job.isolate;
  const CampaignSpec& spec = out.spec;
  // Every drawn scenario is checked before anything runs or is written.
  const int dof = hooks.validator ? hooks.validator(spec, out.workers, hooks.on_check)
                                  : validate_campaign(spec, out.workers, hooks.on_check);

  // DIR is checked (and its transaction opened) before the run, not after hours of it.
  // It also locks DIR (and so the state directory beside it) for this run alone.
  OutputTransaction dir(job.out_dir);
  const fs::path state = campaign_state_dir(job.out_dir);
  const std::string journal_path = (state / "journal").string();
  // Every file the run read (validate_campaign loaded every drawn scenario): the campaign file,
  // then what its base scenario's loads read, each with its SHA-256.
  std::vector<SourceDigest> files = spec.sources;
  if (spec.base_source) provenance::merge_sources(files, spec.base_source->digests());
  // A state directory left by an earlier run must be a real directory of this user's (not a
  // planted link); the journal in it is opened without following links.
  const bool state_exists = core::own_directory(state.string());
  std::vector<EpisodeRow> finished;
  if (job.resume) {
    if (!state_exists)
      throw InputError(spec.file, 0, "",
                       "a campaign to resume; found no journal at " + journal_path + " (run without --resume)");
    finished = read_journal(journal_path, spec, dof, files);
  }
  core::make_own_directory(state.string());
  CampaignJournal journal =
      job.resume ? CampaignJournal(journal_path) : CampaignJournal(journal_path, spec, dof, files);
  out.already = static_cast<long>(finished.size() / spec.controllers.size());
  if (hooks.on_start) hooks.on_start(spec, spec.episode_count(), out.already);
  auto on_episode = [&](const std::vector<EpisodeRow>& rows) {
    journal.append(rows);
    if (hooks.on_episode) hooks.on_episode(rows);
  };

  if (hooks.distributor) {
    const std::vector<long> todo = unfinished_episodes(spec, finished);
    std::vector<EpisodeRow> rows = std::move(finished);
    hooks.distributor(spec, dof, out.workers, todo, [&](std::vector<EpisodeRow>&& done) {
      on_episode(done);
      for (auto& r : done) rows.push_back(std::move(r));
    });
    out.result = assemble_result(spec, dof, std::move(rows));
  } else {
    CampaignOptions options;
    options.workers = out.workers;
    options.lanes = job.lanes;
    options.finished = std::move(finished);
    options.on_episode = on_episode;
    options.validate = false;  // done above
    out.result = run_campaign(spec, options);
  }

  dir.write_text("episodes.csv", episodes_csv(spec, out.result));
  dir.write_text("summary.json", summary_json(spec, out.result));
  dir.write_text("summary.md", summary_md(spec, out.result));
  // The script reads the tables from the staging directory and adds DIR/figures/ to it.
  out.figures_written = job.figures && run_figure_script("mrm-ftc campaign", "plot_campaign.py", dir.staging_dir());
  dir.commit();
  std::error_code ec;
  fs::remove_all(state, ec);
  for (const auto& r : out.result.rows) out.diverged_runs += r.metrics.diverged;
  return out;
}

}  // namespace mrm
