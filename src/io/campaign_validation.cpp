// The campaign's validation pass: every episode's scenario with every controller, loaded (every
// key, range and expression checked) and its controller built (its gains and options checked):
// what a run of the episode could reject, before anything runs.
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "mrm/core/input_error.hpp"
#include "mrm/core/parallel_for.hpp"
#include "mrm/io/campaign_file.hpp"
#include "mrm/simulation/run.hpp"

namespace mrm {

CampaignShareCheck check_campaign_share(const CampaignSpec& spec, int workers, long stride, long offset,
                                        const CheckProgress& progress) {
  if (stride < 1 || offset < 0 || offset >= stride)
    throw std::logic_error("check_campaign_share: a share with stride >= 1 and 0 <= offset < stride");
  const long n = spec.episode_count();
  CampaignShareCheck out;
  out.first_bad = n;
  if (n <= 0) return out;
  // Episode 0 first (its joint count is the one every other must have), then the share's others
  // on the pool. Nothing is kept per episode: memory does not grow with the episode count.
  auto check = [&](long e) {
    int dof = 0;
    for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
      const Scenario sc = episode_scenario(spec, e, c);
      dof = sc.model.dof();
      make_scenario_controller(sc);  // the loader checked all else the simulator compiles
    }
    return dof;
  };
  try {
    out.dof = check(0);
  } catch (const InputError&) {
    out.first_bad = 0;
    out.error = std::current_exception();
    return out;
  }
  const int dof0 = out.dof;
  // The share's episodes after 0: first, first + stride, ... below n.
  const long first = offset > 0 ? offset : stride;
  const long count = first < n ? (n - 1 - first) / stride + 1 : 0;
  std::atomic<long> first_bad{n};  // episodes after a known bad one need no check
  std::atomic<long> checked{1};
  std::mutex m;
  std::exception_ptr bad;
  if (progress) progress(1, 1 + count);
  parallel_for_each(workers, count, [&](long k) {
    const long e = first + k * stride;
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
      progress(done, 1 + count);
    }
  });
  out.first_bad = first_bad.load();
  out.error = bad;
  return out;
}

int validate_campaign(const CampaignSpec& spec, int workers, const CheckProgress& progress) {
  const CampaignShareCheck r = check_campaign_share(spec, workers, 1, 0, progress);
  if (r.error) std::rethrow_exception(r.error);
  return r.dof;
}

}  // namespace mrm
