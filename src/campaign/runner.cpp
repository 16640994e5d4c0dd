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
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kPerJoint = 6;  // metric_columns: the per-joint block

// The tracking error after the earliest fault's onset, from every control instant (the
// simulator calls row() every period: output.every is set to 1 for this sink).
class AfterFaultSink final : public TrajectorySink {
 public:
  explicit AfterFaultSink(double onset, int dof) : onset_(onset), sum_sq_(static_cast<std::size_t>(dof), 0.0) {}
  void begin(const Simulator&) override {}
  void row(const Simulator& sim) override {
    if (!(sim.time() >= onset_)) return;
    for (int i = 0; i < sim.dof(); ++i) {
      const double e = sim.state().q[i] - sim.q_ref()[i];
      sum_sq_[static_cast<std::size_t>(i)] += e * e;
    }
    ++instants_;
  }
  void end(const Simulator&) override {}
  double rmse(int joint) const {
    return instants_ == 0 ? kNaN : std::sqrt(sum_sq_[static_cast<std::size_t>(joint)] / static_cast<double>(instants_));
  }

 private:
  double onset_;
  std::vector<double> sum_sq_;
  long instants_ = 0;
};

double earliest_fault(const Scenario& sc) {
  double t = std::numeric_limits<double>::infinity();
  for (const auto& f : sc.faults) t = std::min(t, f.at);
  return t;
}

std::vector<double> metrics_of(const RunSummary& s, const AfterFaultSink& after, bool has_faults) {
  std::vector<double> m;
  const int dof = static_cast<int>(s.joints.size());
  m.reserve(static_cast<std::size_t>(kPerJoint * dof + 3));
  double sum_sq = 0.0;
  for (int j = 0; j < dof; ++j) {
    const JointStats& js = s.joints[static_cast<std::size_t>(j)];
    m.insert(m.end(), {js.rmse, js.max_abs_error, js.max_abs_tau, js.saturated_fraction, js.u_total_variation,
                       has_faults ? after.rmse(j) : kNaN});
    sum_sq += js.rmse * js.rmse;
  }
  m.push_back(std::sqrt(sum_sq));
  m.push_back(s.diverged ? 1.0 : 0.0);
  m.push_back(s.diverged ? s.diverged_at : kNaN);
  return m;
}

}  // namespace

std::vector<std::string> metric_columns(int dof) {
  std::vector<std::string> c;
  for (int j = 1; j <= dof; ++j)
    for (const char* name :
         {"rmse", "max_abs_e", "max_abs_tau", "saturated_fraction", "u_total_variation", "rmse_after_fault"})
      c.push_back(name + std::to_string(j));
  c.insert(c.end(), {"rmse_total", "diverged", "diverged_at_s"});
  return c;
}

std::vector<EpisodeRow> run_episode(const CampaignSpec& spec, long episode) {
  std::vector<EpisodeRow> rows;
  rows.reserve(spec.controllers.size());
  for (std::size_t c = 0; c < spec.controllers.size(); ++c)
    rows.push_back({episode, c, run_metrics(episode_scenario(spec, episode, c))});
  return rows;
}

std::vector<double> run_metrics(Scenario sc) {
  sc.output.every = 1;  // AfterFaultSink sees every control instant
  const double onset = earliest_fault(sc);
  const std::unique_ptr<Simulator> sim = make_simulator(sc);
  AfterFaultSink after(onset, sc.model.dof());
  const RunSummary summary = sim->run(&after);
  return metrics_of(summary, after, !sc.faults.empty());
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
  const std::size_t width = metric_columns(dof).size();
  if (rows.size() != static_cast<std::size_t>(n) * nc) throw std::logic_error("campaign: rows missing or repeated");
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].episode != static_cast<long>(i / nc) || rows[i].controller != i % nc || rows[i].metrics.size() != width)
      throw std::logic_error("campaign: rows missing or repeated");
  CampaignResult r;
  r.controllers = spec.controller_names();
  r.parameter_columns = spec.parameter_columns();
  r.dof = dof;
  r.episodes = n;
  r.rows = std::move(rows);
  return r;
}

CampaignResult run_campaign(const CampaignSpec& spec, const CampaignOptions& options) {
  const int dof =
      options.validate ? validate_campaign(spec, options.workers) : episode_scenario(spec, 0, 0).model.dof();
  const long n = spec.episode_count();
  std::vector<char> have(static_cast<std::size_t>(n), 0);
  std::vector<EpisodeRow> rows;
  rows.reserve(static_cast<std::size_t>(n) * spec.controllers.size());
  for (const auto& r : options.finished) {
    if (r.episode < 0 || r.episode >= n) throw std::logic_error("campaign: a finished row outside the campaign");
    have[static_cast<std::size_t>(r.episode)] = 1;
    rows.push_back(r);
  }
  std::vector<long> todo;
  for (long e = 0; e < n; ++e)
    if (!have[static_cast<std::size_t>(e)]) todo.push_back(e);
  std::atomic<std::size_t> next{0};
  run_episodes(
      spec, options.workers,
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
