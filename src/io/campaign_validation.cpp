// The campaign's validation pass: every episode's scenario with every controller, loaded (every
// key, range and expression checked) and its controller built (its gains and options checked):
// what a run of the episode could reject, before anything runs.
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <vector>

#include "mrm/core/input_error.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/io/campaign_file.hpp"
#include "mrm/simulation/run.hpp"

namespace mrm {

int validate_campaign(const CampaignSpec& spec, int workers) {
  const long n = spec.episode_count();
  std::atomic<long> first_bad{n};  // episodes after a known bad one need no check
  std::mutex m;
  std::exception_ptr bad;
  std::vector<int> dofs(static_cast<std::size_t>(n), 0);
  parallel_for_each(workers, n, [&](long e) {
    if (e > first_bad.load()) return;
    try {
      for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
        const Scenario sc = episode_scenario(spec, e, c);
        dofs[static_cast<std::size_t>(e)] = sc.model.dof();
        make_scenario_controller(sc);  // the loader checked all else the simulator compiles
      }
    } catch (const InputError&) {
      std::lock_guard<std::mutex> lock(m);
      if (e < first_bad.load()) {
        first_bad = e;
        bad = std::current_exception();
      }
    }
  });
  if (bad) std::rethrow_exception(bad);
  for (long e = 1; e < n; ++e)
    if (dofs[static_cast<std::size_t>(e)] != dofs[0])
      throw InputError(spec.file, 0, "",
                       "the same number of joints in every episode; episode 0 has " + std::to_string(dofs[0]) +
                           ", episode " + std::to_string(e) + " has " +
                           std::to_string(dofs[static_cast<std::size_t>(e)]));
  return dofs.empty() ? 0 : dofs[0];
}

}  // namespace mrm
