// The campaign's validation pass: every episode's scenario with every controller, loaded (every
// key, range and expression checked) and its controller built (its gains and options checked):
// what a run of the episode could reject, before anything runs.
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "mrm/core/input_error.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/io/campaign_file.hpp"
#include "mrm/simulation/run.hpp"

namespace mrm {

int validate_campaign(const CampaignSpec& spec, int workers, const CheckProgress& progress) {
  const long n = spec.episode_count();
  if (n <= 0) return 0;
  // Episode 0 first (its joint count is the one every other must have), then the rest on the
  // pool. Nothing is kept per episode: memory does not grow with the episode count.
  auto check = [&](long e) {
    int dof = 0;
    for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
      const Scenario sc = episode_scenario(spec, e, c);
      dof = sc.model.dof();
      make_scenario_controller(sc);  // the loader checked all else the simulator compiles
    }
    return dof;
  };
  const int dof0 = check(0);
  std::atomic<long> first_bad{n};  // episodes after a known bad one need no check
  std::atomic<long> checked{1};
  std::mutex m;
  std::exception_ptr bad;
  if (progress) progress(1, n);
  parallel_for_each(workers, n - 1, [&](long k) {
    const long e = k + 1;
    if (e > first_bad.load()) return;
    try {
      const int dof = check(e);
      if (dof != dof0)
        throw InputError(spec.file, 0, "",
                         "the same number of joints in every episode; episode 0 has " + std::to_string(dof0) +
                             ", episode " + std::to_string(e) + " has " + std::to_string(dof));
    } catch (const InputError&) {
      std::lock_guard<std::mutex> lock(m);
      if (e < first_bad.load()) {
        first_bad = e;
        bad = std::current_exception();
      }
    }
    const long done = ++checked;
    if (progress) {
      std::lock_guard<std::mutex> lock(m);
      progress(done, n);
    }
  });
  if (bad) std::rethrow_exception(bad);
  return dof0;
}

}  // namespace mrm
