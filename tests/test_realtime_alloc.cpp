// Real-time contract: after construction, the plant step and the simulate loop allocate nothing
// per step. Counts heap allocations by replacing the global operator new in this test binary.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "mrm/controllers/factory.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/output.hpp"
#include "mrm/plant.hpp"
#include "mrm/simulator.hpp"
#include "test_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace mrm;

TEST(RealTime, PlantStepAllocatesNothingOver10000Steps) {
  for (bool coupling : {false, true}) {
    Model model = test_support::mrm3();
    model.rotor_coupling = coupling;
    FaultSpec add;
    add.type = FaultType::additive;
    add.joint = 0;
    add.at = 0.2;
    add.domain = FaultDomain::acceleration;
    add.expr = "1.5*sin(theta)";
    DisturbanceSpec dist{true, DisturbanceSide::motor, {"0.3*sin(t)", "0.3*sin(t)-0.2*cos(t)^2", "0.3*sin(t)^2-0.2*cos(t)"}, {}};
    PlantModel pm{model, dist, {add}};
    PlantData pd(pm);
    PlantState x{Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d::Zero()};
    const Eigen::VectorXd u = Eigen::Vector3d(0.01, 0.05, 0.02);
    for (Integrator integrator : {Integrator::rk4, Integrator::semi_implicit_euler}) {
      const long before = g_allocations.load();
      for (int k = 0; k < 10000; ++k) ASSERT_EQ(plant_step(pm, pd, x, k * 1e-4, 1e-4, u, integrator), PlantStatus::ok);
      EXPECT_EQ(g_allocations.load() - before, 0) << "coupling " << coupling;
    }
  }
}

namespace {
// Allocations made by one Simulator::run of the scenario with the given duration (construction
// excluded), writing its trajectory to /dev/null.
long allocations_of_run(double duration) {
  Scenario sc = load_scenario_file(std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml");
  sc.simulation.duration = duration;
  const ControllerContext ctx{sc.model, sc.simulation.control_period, sc.reference.given};
  Simulator sim(sc, make_controller(sc.controller, ctx));
  CsvTrajectoryWriter writer("/dev/null");
  const long before = g_allocations.load();
  const RunSummary s = sim.run(&writer);
  const long used = g_allocations.load() - before;
  EXPECT_FALSE(s.diverged);
  return used;
}
}  // namespace

TEST(RealTime, SimulateLoopAllocationsDoNotGrowWithTheNumberOfSteps) {
  const long short_run = allocations_of_run(0.05);   // 500 periods
  const long long_run = allocations_of_run(1.0);     // 10 000 periods
  std::printf("allocations per run: %ld (500 periods), %ld (10000 periods)\n", short_run, long_run);
  EXPECT_EQ(short_run, long_run);
}

TEST(RealTime, SimulatorStepAllocatesNothing) {
  Scenario sc = load_scenario_file(std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml");
  sc.sensors.q_noise_std = 1e-4;  // the noisy path too
  const ControllerContext ctx{sc.model, sc.simulation.control_period, sc.reference.given};
  Simulator sim(sc, make_controller(sc.controller, ctx));
  const Eigen::VectorXd u = Eigen::Vector3d(0.01, 0.05, 0.02);
  const long before = g_allocations.load();
  sim.reset();
  for (int k = 0; k < 2000; ++k) ASSERT_EQ(sim.step(u), PlantStatus::ok);
  EXPECT_EQ(g_allocations.load() - before, 0);
}
