// The MuJoCo plant's step is real-time like ours: after construction, stepping (MuJoCo's mj_forward
// and mj_step with contacts, our actuation chain in its control callback) allocates, locks, throws
// and writes nothing, and a whole run (with the controller) does per step nothing that a shorter
// run does not (realtime_counter.hpp counts at malloc).
#include <gtest/gtest.h>

#include <string>

#include "../realtime_counter.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

namespace rt = mrm::test_support::rt;

namespace {
mrm::Scenario contact_scenario(const std::string& name, double duration) {
  mrm::Scenario sc = mrm::load_scenario_file(std::string(MRM_SOURCE_DIR) + "/scenarios/contact/" + name);
  sc.simulation.duration = duration;
  return sc;
}

rt::Counts counts_of_run(const std::string& name, double duration) {
  const auto sim = mrm::make_simulator(contact_scenario(name, duration));
  rt::start();
  const mrm::RunSummary s = sim->run(nullptr);
  const rt::Counts counts = rt::stop();
  EXPECT_FALSE(s.diverged);
  return counts;
}
}  // namespace

// Without command the UR5 falls onto the table (contact from the first tenths of a second).
TEST(MujocoRealTime, SteppingIntoTheTableAllocatesNothing) {
  const auto sim = mrm::make_simulator(contact_scenario("ur5_table_contact.yaml", 1.0));
  sim->reset();
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(sim->dof());
  int failures = 0;
  rt::start();
  for (int k = 0; k < 5000; ++k) failures += sim->step(u) != mrm::PlantStatus::ok;
  const rt::Counts counts = rt::stop();
  EXPECT_EQ(failures, 0);
  EXPECT_TRUE(counts.none()) << counts;
}

// The weld released at t = 5 s: stepping across the release.
TEST(MujocoRealTime, SteppingAcrossThePayloadReleaseAllocatesNothing) {
  const auto sim = mrm::make_simulator(contact_scenario("ur5_payload_release.yaml", 6.0));
  sim->reset();
  Eigen::VectorXd u = Eigen::VectorXd::Zero(sim->dof());
  int failures = 0;
  for (int k = 0; k < 49000; ++k) failures += sim->step(u) != mrm::PlantStatus::ok;
  rt::start();
  for (int k = 0; k < 2000; ++k) failures += sim->step(u) != mrm::PlantStatus::ok;
  const rt::Counts counts = rt::stop();
  EXPECT_EQ(failures, 0);
  EXPECT_TRUE(counts.none()) << counts;
}

TEST(MujocoRealTime, RunAllocationsDoNotGrowWithTheNumberOfSteps) {
  const rt::Counts short_run = counts_of_run("ur5_table_contact.yaml", 0.05);
  const rt::Counts long_run = counts_of_run("ur5_table_contact.yaml", 2.0);  // contact from 1.15 s
  std::printf("table contact: %s (500 periods); %s (20000 periods)\n", ::testing::PrintToString(short_run).c_str(),
              ::testing::PrintToString(long_run).c_str());
  EXPECT_EQ(short_run.allocations, long_run.allocations);
  EXPECT_EQ(short_run.locks, long_run.locks);
  EXPECT_EQ(short_run.writes, long_run.writes);
  EXPECT_EQ(short_run.throws, long_run.throws);
}
