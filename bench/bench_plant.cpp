// Google Benchmark programs for the plant and the closed loop (docs/performance.md).
//   PlantStep/<robot>     one RK4 step of plant_step, 1e-4 s, a fresh torque each step (as in
//                         mujoco_compare): mrm3_viscous (no rotor coupling, viscous friction)
//                         and mrm3 (rotor coupling, full friction)
//   PlantStepChain/N      one RK4 step of the generated N-module chain (bench/chain_model.hpp),
//   PlantStepChainCoupled/N   the same chain with rotor_coupling true
//   ArticulatedBody/N     one forward-dynamics evaluation alone (aba_factor + aba_solve of
//                         dynamics.hpp) of the N-module chain at random states (1024 states,
//                         q in [-pi, pi], dq in [-2, 2] rad/s, torques in [-5, 5] N m, drawn
//                         before timing), as Pinocchio's benchmarks time its aba()
//   ArticulatedBodyCoupled/N  the same with the rotor-coupled variant (aba_factor_coupled)
//   ClosedLoopPeriod      one control period of scenarios/paper_no_fault.yaml (nn_itsmc on every
//                         joint): sense, control, actuate, record, integrate; no trajectory file.
//                         Each iteration runs 0.1 s (1000 periods); time per period is reported.
// In CI, once briefly: bench_plant --benchmark_min_time=0.01
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "chain_model.hpp"
#include "mrm/io/robot_file.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/multibody/dynamics.hpp"
#include "mrm/plant/plant.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/simulator.hpp"

namespace {

constexpr double kDt = 1e-4;

void run_plant_steps(benchmark::State& state, const mrm::Model& model) {
  const int n = model.dof();
  const mrm::PlantModel pm{model, {}, {}};
  mrm::PlantData pd(pm);
  const Eigen::VectorXd q0 = mrm_bench::initial_q(n);
  mrm::PlantState x{q0, Eigen::VectorXd::Zero(n)};
  Eigen::VectorXd u(n);
  long k = 0;
  for (auto _ : state) {
    const double t = static_cast<double>(k) * kDt;
    mrm_bench::open_loop_torque(t, u);
    if (mrm::plant_step(pm, pd, x, t, kDt, u, mrm::Integrator::rk4) != mrm::PlantStatus::ok) {
      state.SkipWithError("plant_step failed");
      break;
    }
    benchmark::DoNotOptimize(x.q.data());
    if (++k == 20000) {  // restart every 2 s so the motion stays like the comparison's
      k = 0;
      x = mrm::PlantState{q0, Eigen::VectorXd::Zero(n)};
    }
  }
  state.counters["dof"] = n;
}

void PlantStep(benchmark::State& state, const std::string& robot_file) {
  run_plant_steps(state, mrm::load_robot_file(robot_file));
}
BENCHMARK_CAPTURE(PlantStep, mrm3_viscous, std::string(MRM_SOURCE_DIR) + "/tests/fixtures/robots/mrm3_viscous.yaml");
BENCHMARK_CAPTURE(PlantStep, mrm3, std::string(MRM_SOURCE_DIR) + "/models/mrm3.yaml");
BENCHMARK_CAPTURE(PlantStep, ur5, std::string(MRM_SOURCE_DIR) + "/models/ur5.yaml");  // URDF, coupling + Coulomb
BENCHMARK_CAPTURE(PlantStep, ur5_viscous, std::string(MRM_SOURCE_DIR) + "/bench/ur5_viscous.yaml");
BENCHMARK_CAPTURE(PlantStep, panda, std::string(MRM_SOURCE_DIR) + "/models/panda.yaml");
BENCHMARK_CAPTURE(PlantStep, panda_viscous, std::string(MRM_SOURCE_DIR) + "/bench/panda_viscous.yaml");

void PlantStepChain(benchmark::State& state) {
  run_plant_steps(state, mrm_bench::make_chain(static_cast<int>(state.range(0))));
}
BENCHMARK(PlantStepChain)->Arg(3)->Arg(7)->Arg(14)->Arg(28)->Arg(56);

void PlantStepChainCoupled(benchmark::State& state) {
  run_plant_steps(state, mrm_bench::make_chain(static_cast<int>(state.range(0)), true));
}
BENCHMARK(PlantStepChainCoupled)->Arg(3)->Arg(7)->Arg(14)->Arg(28)->Arg(56);

// One forward-dynamics evaluation (factor + solve) at 1024 random states drawn before timing;
// coupled: the rotor-coupled variant with kappa_i = gamma_i I_m,i.
void run_articulated_body(benchmark::State& state, bool coupled) {
  const mrm::Model model = mrm_bench::make_chain(static_cast<int>(state.range(0)));
  const int n = model.dof();
  mrm::DynamicsData d(model);
  Eigen::VectorXd armature(n), kappa(n), ddq(n), tau_link(n);
  for (int i = 0; i < n; ++i) {
    const mrm::JointModule& m = model.modules[static_cast<std::size_t>(i)];
    armature[i] = m.rotor_inertia * m.gear_ratio * m.gear_ratio;
    kappa[i] = m.rotor_inertia * m.gear_ratio;
  }
  constexpr int kStates = 1024;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uq(-M_PI, M_PI), udq(-2.0, 2.0), ut(-5.0, 5.0);
  std::vector<Eigen::VectorXd> q(kStates, Eigen::VectorXd(n)), dq(kStates, Eigen::VectorXd(n)),
      tau(kStates, Eigen::VectorXd(n));
  for (int s = 0; s < kStates; ++s)
    for (int i = 0; i < n; ++i) {
      q[static_cast<std::size_t>(s)][i] = uq(rng);
      dq[static_cast<std::size_t>(s)][i] = udq(rng);
      tau[static_cast<std::size_t>(s)][i] = ut(rng);
    }
  std::size_t s = 0;
  for (auto _ : state) {
    const bool ok = coupled ? mrm::aba_factor_coupled(model, d, q[s], dq[s], armature, kappa)
                            : mrm::aba_factor(model, d, q[s], dq[s], armature);
    if (!ok) {
      state.SkipWithError("factorization failed");
      break;
    }
    if (coupled)
      mrm::aba_solve_coupled(model, d, tau[s], armature, kappa, ddq, tau_link);
    else
      mrm::aba_solve(model, d, tau[s], armature, ddq, tau_link);
    benchmark::DoNotOptimize(ddq.data());
    s = (s + 1) % kStates;
  }
}
void ArticulatedBody(benchmark::State& state) { run_articulated_body(state, false); }
void ArticulatedBodyCoupled(benchmark::State& state) { run_articulated_body(state, true); }
BENCHMARK(ArticulatedBody)->Arg(3)->Arg(7)->Arg(56);
BENCHMARK(ArticulatedBodyCoupled)->Arg(3)->Arg(7)->Arg(56);

void ClosedLoopPeriod(benchmark::State& state) {
  mrm::Scenario sc = mrm::load_scenario_file(std::string(MRM_SOURCE_DIR) + "/scenarios/paper_no_fault.yaml");
  sc.simulation.duration = 0.1;
  const auto simulator = mrm::make_simulator(sc);
  mrm::Simulator& sim = *simulator;
  long periods = 0;
  for (auto _ : state) {
    const mrm::RunSummary s = sim.run(nullptr);
    if (s.diverged) {
      state.SkipWithError("diverged");
      break;
    }
    periods += s.steps;
  }
  state.counters["period"] =
      benchmark::Counter(static_cast<double>(periods), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(ClosedLoopPeriod)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
