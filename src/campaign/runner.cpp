// Running a campaign's episodes on a pool of threads pulling episode indices from one counter,
// one at a time or in lockstep batches (run_episode_batch, --lanes).
// Each (episode, controller) loads its scenario, runs it without trajectory output and keeps only
// its row of metrics: memory does not grow with the number of episodes beyond the table.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "mrm/campaign/campaign.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/simulation/external_controller.hpp"
#include "mrm/simulation/lockstep.hpp"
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

std::vector<std::vector<EpisodeRow>> run_episode_batch(const CampaignSpec& spec, const std::vector<long>& episodes,
                                                       int lanes) {
  if (lanes < 1 || lanes > kMaxLanes) throw std::invalid_argument("run_episode_batch: lanes out of range");
  std::vector<std::vector<EpisodeRow>> rows(episodes.size());
  for (auto& r : rows) r.reserve(spec.controllers.size());
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    // This controller's runs of the episodes: those in this process in lockstep (run_all groups
    // what can share a batch), isolated plugins alone.
    std::vector<std::unique_ptr<Simulator>> sims;
    std::vector<std::size_t> of;  // episode slot of each simulator
    std::vector<EpisodeMetrics> metrics(episodes.size());
    for (std::size_t k = 0; k < episodes.size(); ++k) {
      const Scenario sc = episode_scenario(spec, episodes[k], c);
      if (spec.isolate_plugins && sc.controller.type == "plugin") {
        metrics[k] = run_metrics_isolated(
            sc, "episode " + std::to_string(episodes[k]) + ", controller " + spec.controllers[c].name);
        continue;
      }
      sims.push_back(make_simulator(sc));
      of.push_back(k);
    }
    std::vector<Simulator*> ptrs;
    ptrs.reserve(sims.size());
    for (auto& s : sims) ptrs.push_back(s.get());
    std::vector<RunSummary> summaries = run_all(ptrs, lanes);
    for (std::size_t j = 0; j < summaries.size(); ++j) metrics[of[j]] = std::move(summaries[j]);
    for (std::size_t k = 0; k < episodes.size(); ++k) rows[k].push_back({episodes[k], c, std::move(metrics[k])});
  }
  return rows;
}

EpisodeMetrics run_metrics(const Scenario& sc) {
  RunSummary summary = make_simulator(sc)->run();
  return summary;  // the metrics part (the simulator's record stage computed them)
}

// Not when a controller is a plugin or a Python class (they run one at a time, issue 23), so that
// such a campaign keeps the old path whole, its journal written episode by episode (a plugin that
// crashes the process loses only the episode it was in: tests/plugin_crash_resume.sh).
bool campaign_batches(const CampaignSpec& spec) {
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    const std::string& type = episode_scenario(spec, 0, c).controller.type;
    if (type == "plugin" || type == kExternalControllerType) return false;
  }
  return true;
}

void run_episodes(const CampaignSpec& spec, int workers, const std::function<long()>& next,
                  const std::function<void(std::vector<EpisodeRow>&&)>& done, int lanes, long total) {
  std::mutex m;
  if (lanes <= 1 || !campaign_batches(spec)) {
    parallel_for(workers, next, [&](long e) {
      std::vector<EpisodeRow> rows = run_episode(spec, e);
      std::lock_guard<std::mutex> lock(m);
      done(std::move(rows));
    });
    return;
  }
  // A worker takes up to `lanes` episodes at a time: a batch, named by a number that the pool
  // hands out (its episodes kept until the worker takes them).
  std::mutex batches_m;
  std::map<long, std::vector<long>> batches;
  long next_batch = 0;
  long taken = 0;  // episodes handed out so far (lockstep_batch_at)
  auto take = [&]() -> long {
    std::lock_guard<std::mutex> lock(batches_m);
    const int want = total > 0 ? lockstep_batch_at(total, taken, workers, lanes) : lanes;
    std::vector<long> b;
    for (int i = 0; i < want; ++i) {
      const long e = next();
      if (e < 0) break;
      b.push_back(e);
    }
    if (b.empty()) return -1;
    taken += static_cast<long>(b.size());
    batches.emplace(next_batch, std::move(b));
    return next_batch++;
  };
  parallel_for(workers, take, [&](long id) {
    std::vector<long> b;
    {
      std::lock_guard<std::mutex> lock(batches_m);
      auto it = batches.find(id);
      b = std::move(it->second);
      batches.erase(it);
    }
    std::vector<std::vector<EpisodeRow>> rows = run_episode_batch(spec, b, lanes);
    std::lock_guard<std::mutex> lock(m);
    for (auto& r : rows) done(std::move(r));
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
  // Batches of the full width, the last round split evenly over the workers (lockstep_batch_at,
  // run_episodes): every width gives the slowest worker the same ceil(n / workers) episodes, in
  // ceil(n / (workers x width)) batches, fewest at the full width (test
  // Lockstep.TheFullWidthIsBestUnderTheSplit); a part-filled batch of the split runs on a narrower
  // instruction set where the processor has one (lane_width_for). The rows do not depend on it.
  const int lanes = std::max(1, options.lanes);
  run_episodes(
      spec, workers,
      [&]() -> long {
        const std::size_t i = next++;
        return i < todo.size() ? todo[i] : -1;
      },
      [&](std::vector<EpisodeRow>&& done) {
        if (options.on_episode) options.on_episode(done);
        for (auto& r : done) rows.push_back(std::move(r));
      },
      lanes, static_cast<long>(todo.size()));
  return assemble_result(spec, dof, std::move(rows));
}

}  // namespace mrm
