// Running a campaign's episodes on a pool of threads pulling episode indices from one counter.
// Each (episode, controller) loads its scenario, runs it without trajectory output and keeps only
// its row of metrics: memory does not grow with the number of episodes beyond the table.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "mrm/campaign/campaign.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/simulator.hpp"

namespace mrm {

std::vector<EpisodeRow> run_episode(const CampaignSpec& spec, long episode) {
  std::vector<EpisodeRow> rows;
  rows.reserve(spec.controllers.size());
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    const Scenario sc = episode_scenario(spec, episode, c);
    const bool isolate = spec.isolate_plugins && sc.controller.type == "plugin";
    rows.push_back({episode, c,
                    isolate ? run_metrics_isolated(
                                  sc, "episode " + std::to_string(episode) + ", controller " + spec.controllers[c].name)
                            : run_metrics(sc)});
  }
  return rows;
}

EpisodeMetrics run_metrics(const Scenario& sc) {
  RunSummary summary = make_simulator(sc)->run();
  return summary;  // the metrics part (the simulator's record stage computed them)
}

void run_episodes(const CampaignSpec& spec, int workers, const std::function<long()>& next,
                  const std::function<void(std::vector<EpisodeRow>&&)>& done) {
  std::mutex m;
  parallel_for(workers, next, [&](long e) {
    std::vector<EpisodeRow> rows = run_episode(spec, e);
    std::lock_guard<std::mutex> lock(m);
    done(std::move(rows));
  });
}

CampaignResult assemble_result(const CampaignSpec& spec, int dof, std::vector<EpisodeRow> rows) {
  std::sort(rows.begin(), rows.end(), [](const EpisodeRow& a, const EpisodeRow& b) {
    return a.episode != b.episode ? a.episode < b.episode : a.controller < b.controller;
  });
  const long n = spec.episode_count();
  const std::size_t nc = spec.controllers.size();
  if (rows.size() != static_cast<std::size_t>(n) * nc) throw std::logic_error("campaign: rows missing or repeated");
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].episode != static_cast<long>(i / nc) || rows[i].controller != i % nc || rows[i].metrics.dof() != dof)
      throw std::logic_error("campaign: rows missing or repeated");
  CampaignResult r;
  r.controllers = spec.controller_names();
  r.parameter_columns = spec.parameter_columns();
  r.dof = dof;
  r.episodes = n;
  r.rows = std::move(rows);
  return r;
}

std::vector<long> unfinished_episodes(const CampaignSpec& spec, const std::vector<EpisodeRow>& finished) {
  const long n = spec.episode_count();
  std::vector<std::size_t> rows_of(static_cast<std::size_t>(n), 0);
  for (const auto& r : finished) {
    if (r.episode < 0 || r.episode >= n) throw std::logic_error("campaign: a finished row outside the campaign");
    ++rows_of[static_cast<std::size_t>(r.episode)];
  }
  std::vector<long> todo;
  for (long e = 0; e < n; ++e)
    if (rows_of[static_cast<std::size_t>(e)] < spec.controllers.size()) todo.push_back(e);
  return todo;
}

CampaignResult run_campaign(const CampaignSpec& spec, const CampaignOptions& options) {
  const int dof =
      options.validate ? validate_campaign(spec, options.workers) : episode_scenario(spec, 0, 0).model.dof();
  const long n = spec.episode_count();
  std::vector<EpisodeRow> rows;
  rows.reserve(static_cast<std::size_t>(n) * spec.controllers.size());
  rows.insert(rows.end(), options.finished.begin(), options.finished.end());
  const std::vector<long> todo = unfinished_episodes(spec, options.finished);
  std::atomic<std::size_t> next{0};
  // No more threads than episodes to run (the pool would start threads that find nothing to do).
  const int workers = static_cast<int>(std::max<long>(
      1, std::min<long>(options.workers > 0 ? options.workers : default_workers(), static_cast<long>(todo.size()))));
  run_episodes(
      spec, workers,
      [&]() -> long {
        const std::size_t i = next++;
        return i < todo.size() ? todo[i] : -1;
      },
      [&](std::vector<EpisodeRow>&& done) {
        if (options.on_episode) options.on_episode(done);
        for (auto& r : done) rows.push_back(std::move(r));
      });
  return assemble_result(spec, dof, std::move(rows));
}

}  // namespace mrm
