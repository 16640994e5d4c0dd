// Campaign throughput (docs/performance.md): episodes per second on 1 and 2 worker threads as
// ratios to the single-episode loop time measured in the same process, rounds alternating so
// that a changing machine load affects every variant alike; and each run's set-up (loading the
// drawn scenario, building the simulator) as a fraction of the whole.
// Usage: campaign_bench CAMPAIGN.yaml [--episodes N] [--rounds R] [--single K]
#include <fmt/core.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mrm/campaign/campaign.hpp"
#include "mrm/simulation/run.hpp"

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
// CPU seconds of this thread / of the whole process: on a machine shared with other jobs the
// wall clock measures the load as much as the code.
double cpu(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double thread_cpu() { return cpu(CLOCK_THREAD_CPUTIME_ID); }
double process_cpu() { return cpu(CLOCK_PROCESS_CPUTIME_ID); }
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    fmt::print(stderr, "usage: campaign_bench CAMPAIGN.yaml [--episodes N] [--rounds R] [--single K]\n");
    return 64;
  }
  long episodes = 40, single = 6;
  int rounds = 3;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--episodes")
      episodes = std::atol(argv[i + 1]);
    else if (a == "--rounds")
      rounds = std::atoi(argv[i + 1]);
    else if (a == "--single")
      single = std::atol(argv[i + 1]);
  }
  mrm::CampaignSpec spec = mrm::load_campaign_file(argv[1]);
  spec.episodes_per_point = std::max(1L, episodes / spec.grid_points());
  const long n = spec.episode_count();
  fmt::print("{}: {} episodes x {} controllers, {} rounds\n", argv[1], n, spec.controllers.size(), rounds);
  double sum_eff1 = 0.0, sum_eff2 = 0.0, sum_cpu_eff2 = 0.0;
  for (int r = 0; r < rounds; ++r) {
    // Single-episode loop: set-up and run timed apart, then run_episode as the runner calls it.
    // Set-up (load the drawn scenario, build the simulator) and the loop, in thread CPU time.
    double load = 0.0, build = 0.0, loop = 0.0;
    for (long e = 0; e < single; ++e)
      for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
        const double t0 = thread_cpu();
        const mrm::Scenario sc = mrm::episode_scenario(spec, e % n, c);
        const double t1 = thread_cpu();
        const auto sim = mrm::make_simulator(sc);
        const double t2 = thread_cpu();
        sim->run();
        load += t1 - t0;
        build += t2 - t1;
        loop += thread_cpu() - t2;
      }
    const auto w0 = Clock::now();
    const double c0 = thread_cpu();
    for (long e = 0; e < single; ++e) mrm::run_episode(spec, e % n);
    const double per_episode_wall = since(w0) / static_cast<double>(single);
    const double per_episode_cpu = (thread_cpu() - c0) / static_cast<double>(single);
    double wall[2], cpu_used[2];
    for (int w = 1; w <= 2; ++w) {
      mrm::CampaignOptions o;
      o.workers = w;
      o.validate = false;
      const auto t = Clock::now();
      const double c = process_cpu();
      mrm::run_campaign(spec, o);
      wall[w - 1] = since(t);
      cpu_used[w - 1] = process_cpu() - c;
    }
    const double runs = static_cast<double>(single * spec.controllers.size());
    const double eff1 = n * per_episode_wall / wall[0], eff2 = n * per_episode_wall / (2.0 * wall[1]);
    const double cpu_eff2 = n * per_episode_cpu / cpu_used[1];
    sum_eff1 += eff1;
    sum_eff2 += eff2;
    sum_cpu_eff2 += cpu_eff2;
    fmt::print(
        "round {}: run: load {:.2f} ms + build {:.2f} ms + loop {:.1f} ms CPU (set-up {:.2f} %); "
        "episode {:.3f} s wall, {:.3f} s CPU; 1 worker {:.2f} episodes/s (wall efficiency {:.1f} %), "
        "2 workers {:.2f} episodes/s (wall efficiency {:.1f} %, CPU per episode vs the loop {:.1f} %)\n",
        r + 1, 1e3 * load / runs, 1e3 * build / runs, 1e3 * loop / runs, 100.0 * (load + build) / (load + build + loop),
        per_episode_wall, per_episode_cpu, n / wall[0], 100.0 * eff1, n / wall[1], 100.0 * eff2, 100.0 * cpu_eff2);
    std::fflush(stdout);
  }
  fmt::print("mean: wall efficiency 1 worker {:.1f} %, 2 workers {:.1f} %; CPU efficiency 2 workers {:.1f} %\n",
             100.0 * sum_eff1 / rounds, 100.0 * sum_eff2 / rounds, 100.0 * sum_cpu_eff2 / rounds);
  return 0;
}
