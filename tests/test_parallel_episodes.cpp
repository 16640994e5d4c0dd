// Episodes are independent: simulators run on separate threads give, bit for bit, what they give
// one after the other (no shared mutable state in the plant, expressions or controllers).
#include <gtest/gtest.h>

#include <thread>
#include <vector>

#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/simulator.hpp"

using namespace mrm;

namespace {

RunSummary episode(const std::string& controller) {
  Scenario sc = load_scenario_file(std::string(MRM_SOURCE_DIR) + "/scenarios/paper_fault.yaml");
  sc.simulation.duration = 1.0;
  return make_simulator(sc, controller)->run();
}

}  // namespace

TEST(ParallelEpisodes, ThreadsGiveTheSameBitsAsSequentialRuns) {
  const std::vector<std::string> controllers{"nn_itsmc", "pid_smc", "nftsmc", "nn_itsmc"};
  std::vector<RunSummary> sequential, parallel(controllers.size());
  for (const auto& c : controllers) sequential.push_back(episode(c));
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < controllers.size(); ++i)
    threads.emplace_back([&, i] { parallel[i] = episode(controllers[i]); });
  for (auto& t : threads) t.join();
  for (std::size_t i = 0; i < controllers.size(); ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      EXPECT_EQ(sequential[i].joints[j].rmse, parallel[i].joints[j].rmse) << controllers[i] << " joint " << j + 1;
      EXPECT_EQ(sequential[i].joints[j].u_total_variation, parallel[i].joints[j].u_total_variation);
    }
}
