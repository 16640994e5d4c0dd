// Real-time contract: after construction, the plant step allocates, locks, prints and throws
// nothing, and the simulate loop does none of these per step. Counted at the C library level
// (realtime_counter.hpp: malloc and friends, so Eigen's allocations are seen).
// scripts/check_realtime_tests.sh shows these tests fail when an allocation is added.
#include <gtest/gtest.h>

#include "mrm/campaign/campaign.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/output/run_output.hpp"
#include "mrm/plant/batched_plant.hpp"
#include "mrm/plant/plant.hpp"
#include "mrm/simulation/lockstep.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/simulator.hpp"
#include "realtime_counter.hpp"
#include "temp_dir.hpp"
#include "test_support.hpp"

namespace rt = mrm::test_support::rt;

using namespace mrm;

TEST(RealTime, PlantStepAllocatesNothingOver10000Steps) {
  for (bool coupling : {false, true}) {
    Model model = test_support::mrm3();
    model.rotor_coupling = coupling;
    const FaultSpec add{0, 0.2, AdditiveFault{.domain = FaultDomain::acceleration, .expr = "1.5*sin(theta)"}, {}};
    DisturbanceSpec dist{
        true, DisturbanceSide::motor, {"0.3*sin(t)", "0.3*sin(t)-0.2*cos(t)^2", "0.3*sin(t)^2-0.2*cos(t)"}, {}};
    PlantModel pm{model, dist, {add}};
    PlantData pd(pm);
    PlantState x{Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d::Zero()};
    const Eigen::VectorXd u = Eigen::Vector3d(0.01, 0.05, 0.02);
    for (Integrator integrator : {Integrator::rk4, Integrator::semi_implicit_euler}) {
      int failures = 0;
      rt::start();
      for (int k = 0; k < 10000; ++k)
        failures += plant_step(pm, pd, x, k * 1e-4, 1e-4, u, integrator) != PlantStatus::ok;
      const rt::Counts counts = rt::stop();
      EXPECT_EQ(failures, 0);
      EXPECT_TRUE(counts.none()) << counts << ", coupling " << coupling;
    }
  }
}

TEST(RealTime, PlantStepBatchedAllocatesNothingOver10000Steps) {
  // The batched plant (episodes in lockstep): its sensor evaluation and its step, 3 lanes.
  for (bool coupling : {false, true}) {
    Model model = test_support::mrm3();
    model.rotor_coupling = coupling;
    const FaultSpec add{0, 0.2, AdditiveFault{.domain = FaultDomain::acceleration, .expr = "1.5*sin(theta)"}, {}};
    const FaultSpec loe{1, 0.1, LossOfEffectiveness{.fraction = 0.4, .ramp = 0.0}, {}};
    DisturbanceSpec dist{
        true, DisturbanceSide::motor, {"0.3*sin(t)", "0.3*sin(t)-0.2*cos(t)^2", "0.3*sin(t)^2-0.2*cos(t)"}, {}};
    PlantModel pm{model, dist, {add, loe}};
    PlantData pd0(pm), pd1(pm), pd2(pm);
    std::vector<PlantState> x(3, PlantState{Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d::Zero()});
    const Eigen::VectorXd u = Eigen::Vector3d(0.01, 0.05, 0.02);
    BatchedPlant plant({&pm, &pm, &pm}, {&pd0, &pd1, &pd2});
    PlantState* xp[3] = {&x[0], &x[1], &x[2]};
    const Eigen::VectorXd* up[3] = {&u, &u, &u};
    const unsigned char active[3] = {1, 1, 1};
    PlantStatus st[3];
    for (Integrator integrator : {Integrator::rk4, Integrator::semi_implicit_euler}) {
      int failures = 0;
      rt::start();
      for (int k = 0; k < 10000; ++k) {
        plant.forward(k * 1e-4, xp, up, active, st);
        plant.step(xp, k * 1e-4, 1e-4, up, integrator, active, st);
        for (PlantStatus s : st) failures += s != PlantStatus::ok;
      }
      const rt::Counts counts = rt::stop();
      EXPECT_EQ(failures, 0);
      EXPECT_TRUE(counts.none()) << counts << ", coupling " << coupling;
    }
  }
}

namespace {
// What one Simulator::run of the scenario with the given duration does (construction excluded),
// writing its trajectory to /dev/null or, without a sink, writing nothing.
rt::Counts counts_of_run(double duration, bool with_writer) {
  Scenario sc = load_scenario_file(std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml");
  sc.simulation.duration = duration;
  const auto simulator = make_simulator(sc);
  Simulator& sim = *simulator;
  CsvTrajectoryWriter writer("/dev/null");
  rt::start();
  const RunSummary s = sim.run(with_writer ? &writer : nullptr);
  const rt::Counts counts = rt::stop();
  EXPECT_FALSE(s.diverged);
  return counts;
}
}  // namespace

TEST(RealTime, SimulateLoopAllocationsDoNotGrowWithTheNumberOfSteps) {
  // With the trajectory writer: its formatter thread locks and writes once per block of rows,
  // so only allocations are compared. A first run is not counted: starting the first formatter
  // thread allocates its stack's thread-local block, which later threads reuse (glibc's stack cache).
  counts_of_run(0.01, true);
  const rt::Counts short_run = counts_of_run(0.05, true);  // 500 periods
  const rt::Counts long_run = counts_of_run(1.0, true);    // 10 000 periods
  std::printf("with the writer: %s (500 periods); %s (10000 periods)\n", ::testing::PrintToString(short_run).c_str(),
              ::testing::PrintToString(long_run).c_str());
  EXPECT_EQ(short_run.allocations, long_run.allocations);
}

TEST(RealTime, SimulateLoopWithoutASinkDoesNothingPerStep) {
  const rt::Counts short_run = counts_of_run(0.05, false);
  const rt::Counts long_run = counts_of_run(1.0, false);
  std::printf("without a sink: %s (500 periods); %s (10000 periods)\n", ::testing::PrintToString(short_run).c_str(),
              ::testing::PrintToString(long_run).c_str());
  EXPECT_EQ(short_run.allocations, long_run.allocations);
  EXPECT_EQ(short_run.locks, long_run.locks);
  EXPECT_EQ(short_run.writes, long_run.writes);
  EXPECT_EQ(short_run.throws, long_run.throws);
}

TEST(RealTime, SimulatorStepNeverAllocatesLocksPrintsOrThrows) {
  Scenario sc = load_scenario_file(std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml");
  sc.sensors.q_noise_std = 1e-4;  // the noisy path too
  const auto simulator = make_simulator(sc);
  Simulator& sim = *simulator;
  const Eigen::VectorXd u = Eigen::Vector3d(0.01, 0.05, 0.02);
  int failures = 0;
  rt::start();
  sim.reset();
  for (int k = 0; k < 2000; ++k) failures += sim.step(u) != PlantStatus::ok;
  const rt::Counts counts = rt::stop();
  EXPECT_EQ(failures, 0);
  EXPECT_TRUE(counts.none()) << counts;
}

// The benchmark's fault classes (stuck, intermittent, every sensor fault) in the step loop: the
// lock, the on/off test, the readings' faults and their noise streams allocate nothing either.
// (Named SimulatorStep* so that scripts/check_realtime_tests.sh requires it to fail too.)
TEST(RealTime, SimulatorStepWithStuckIntermittentAndSensorFaultsNeverAllocates) {
  Scenario sc = load_scenario_file(std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml");
  sc.sensors.dq_noise_std = 1e-3;
  auto add = [&](FaultKind kind, int joint, double at, double period = 0.0, double duty = 1.0) {
    FaultSpec f{joint, at, std::move(kind), {}};
    f.period = period;
    f.duty = duty;
    sc.faults.push_back(f);
  };
  add(StuckActuator{}, 0, 0.05);
  add(BiasFault{.torque = 0.01}, 1, 0.02, 0.01, 0.3);
  add(ActuatorFailure{}, 2, 0.1, 0.02, 0.5);
  add(SensorBias{.signal = SensedSignal::tau_s, .value = 0.1}, 0, 0.01, 0.02, 0.5);
  add(SensorDrift{.signal = SensedSignal::tau_s, .rate = 0.5}, 1, 0.01);
  add(SensorGain{.signal = SensedSignal::tau_s, .gain = 0.8}, 2, 0.01);
  add(SensorNoise{.signal = SensedSignal::dq, .std = 0.01}, 0, 0.01);
  add(SensorDropout{.signal = SensedSignal::tau_s}, 2, 0.15);
  add(SensorQuantization{.signal = SensedSignal::q, .step = 0.001}, 1, 0.01);
  const auto simulator = make_simulator(sc);
  Simulator& sim = *simulator;
  const Eigen::VectorXd u = Eigen::Vector3d(0.01, 0.05, 0.02);
  int failures = 0;
  rt::start();
  for (int pass = 0; pass < 2; ++pass) {
    sim.reset();
    for (int k = 0; k < 2000; ++k) failures += sim.step(u) != PlantStatus::ok;
  }
  const rt::Counts counts = rt::stop();
  EXPECT_EQ(failures, 0);
  EXPECT_TRUE(counts.none()) << counts;
}

// A campaign episode (load the drawn scenario, build, run every controller with the after-fault
// statistics sink, keep the row) allocates the same for 500 as for 5000 periods a run.
TEST(RealTime, CampaignEpisodeAllocationsDoNotGrowWithTheNumberOfSteps) {
  test_support::TempDir dir("alloc_campaign");
  const std::string file = dir.write("c.yaml", "base: " + std::string(MRM_FIXTURES_DIR) +
                                                   "/campaign_base.yaml\ncontrollers: [nn_itsmc, pid_smc]\n"
                                                   "grid:\n  simulation.duration: [0.05, 0.5]\n"
                                                   "  faults[0].at: [0.01]\n");
  const CampaignSpec spec = load_campaign_file(file);
  rt::Counts used[2];
  for (long e = 0; e < 2; ++e) {
    rt::start();
    const auto rows = run_episode(spec, e);
    used[e] = rt::stop();
    ASSERT_EQ(rows.size(), 2u);
  }
  std::printf("a campaign episode: %s (500 periods); %s (5000 periods)\n", ::testing::PrintToString(used[0]).c_str(),
              ::testing::PrintToString(used[1]).c_str());
  EXPECT_EQ(used[0].allocations, used[1].allocations);
  EXPECT_EQ(used[0].locks, used[1].locks);
  EXPECT_EQ(used[0].writes, used[1].writes);
  EXPECT_EQ(used[0].throws, used[1].throws);
}

TEST(RealTime, LockstepRunDoesNothingPerPeriodWithASharedReference) {
  // Three lanes of the campaign base (its reference read by all three, shared: one evaluation per
  // period, copied), one ending early: Lockstep::run's counts do not grow with the periods.
  Scenario sc = load_scenario_file(std::string(MRM_FIXTURES_DIR) + "/campaign_base.yaml");
  rt::Counts used[2];
  for (int r = 0; r < 2; ++r) {
    sc.simulation.duration = r == 0 ? 0.05 : 0.5;
    std::vector<std::unique_ptr<Simulator>> sims;
    std::vector<Simulator*> ptrs;
    for (int l = 0; l < 3; ++l) {
      Scenario s = sc;
      if (l == 0) s.simulation.duration = 0.02;
      sims.push_back(make_simulator(s));
      ptrs.push_back(sims.back().get());
    }
    Lockstep batch(ptrs);
    ASSERT_EQ(batch.reference_classes(), 1);
    rt::start();
    const std::vector<RunSummary> out = batch.run();
    used[r] = rt::stop();
    ASSERT_EQ(out.size(), 3u);
    EXPECT_FALSE(out[1].diverged);
  }
  std::printf("a lockstep batch: %s (500 periods); %s (5000 periods)\n", ::testing::PrintToString(used[0]).c_str(),
              ::testing::PrintToString(used[1]).c_str());
  EXPECT_EQ(used[0].allocations, used[1].allocations);
  EXPECT_EQ(used[0].locks, used[1].locks);
  EXPECT_EQ(used[0].writes, used[1].writes);
  EXPECT_EQ(used[0].throws, used[1].throws);
}

TEST(RealTime, TheLockstepWindowAllocatesNothing) {
  // Between LockstepWindow's entered and leaving (what MPI_Init overlaps under mpirun) a lockstep
  // run allocates, locks, prints and throws nothing; the window applies to one run, once.
  Scenario sc = load_scenario_file(std::string(MRM_FIXTURES_DIR) + "/campaign_base.yaml");
  sc.simulation.duration = 0.05;
  std::vector<std::unique_ptr<Simulator>> sims;
  std::vector<Simulator*> ptrs;
  for (int l = 0; l < 3; ++l) {
    sims.push_back(make_simulator(sc));
    ptrs.push_back(sims.back().get());
  }
  Lockstep batch(ptrs);
  rt::Counts in_window;
  int entered = 0, left = 0;
  LockstepWindow window{[&] {
                          ++entered;
                          rt::start();
                        },
                        [&] {
                          in_window = rt::stop();
                          ++left;
                        }};
  set_lockstep_window_on_this_thread(&window);
  ASSERT_EQ(batch.run().size(), 3u);
  EXPECT_EQ(entered, 1);
  EXPECT_EQ(left, 1);
  EXPECT_TRUE(in_window.none()) << in_window;
  ASSERT_EQ(batch.run().size(), 3u);  // once
  EXPECT_EQ(entered, 1);
}
