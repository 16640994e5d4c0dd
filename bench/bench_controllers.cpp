// One joint controller update (Google Benchmark). Inputs cycle through a precomputed table of
// realistic signals (the paper's reference with a small tracking error), so nothing is constant-
// folded and branches see realistic data. Targets (issue "fast enough to embed"): nn_itsmc
// <= 150 ns median, pid_smc and nftsmc <= 30 ns; timing is reported, never asserted.
// BM_NnItsmcUpdateLargeError uses 100 times the tracking error (1e-2 rad, 0.1 rad/s, as in a
// transient), where the c-equation's solver needs more Newton steps. The *Paper variants use the
// paper's gains (NnItsmcGains::paper()) instead of the engineered defaults. BM_NnItsmcArm* update
// a DecentralizedController of 3 nn_itsmc joints (one period of mrm3's controller; the joints'
// signals are the table's, shifted by 1/3 of it), which runs them in lockstep.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>

#include <memory>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pd_jtf.hpp"
#include "mrm/controllers/pid_smc.hpp"

namespace {

constexpr std::size_t kTable = 4096;

std::array<mrm::JointSignals, kTable> make_signal_table(double error_scale) {
  std::array<mrm::JointSignals, kTable> t{};
  for (std::size_t k = 0; k < kTable; ++k) {
    const double time = static_cast<double>(k) * 1e-4;
    mrm::JointSignals& s = t[k];
    s.t = time;
    s.q_ref = 0.6 * std::sin(1.5 * time) + 0.5 * std::sin(0.5 * time);
    s.dq_ref = 0.9 * std::cos(1.5 * time) + 0.25 * std::cos(0.5 * time);
    s.ddq_ref = -1.35 * std::sin(1.5 * time) - 0.125 * std::sin(0.5 * time);
    s.q = s.q_ref + error_scale * 1e-4 * std::sin(700.0 * time);
    s.dq = s.dq_ref + error_scale * 1e-3 * std::cos(700.0 * time);
    s.tau_s = 2.0 + 0.5 * std::sin(3.0 * time);
    s.u_prev = 0.1 * std::sin(2.0 * time);
  }
  return t;
}

const std::array<mrm::JointSignals, kTable>& signal_table(bool large_error = false) {
  static const std::array<mrm::JointSignals, kTable> small = make_signal_table(1.0);
  static const std::array<mrm::JointSignals, kTable> large = make_signal_table(100.0);
  return large_error ? large : small;
}

template <class Controller>
void run_updates(benchmark::State& state, Controller& c, bool large_error = false) {
  const auto& table = signal_table(large_error);
  c.reset(table[0]);
  std::size_t k = 0;
  double u = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.update(table[k], 1e-4, u));
    benchmark::DoNotOptimize(u);
    k = (k + 1) & (kTable - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_NnItsmcUpdate(benchmark::State& state) {
  mrm::NnItsmcJointController c(mrm::NnItsmcGains{}, mrm::NnItsmcOptions{});
  run_updates(state, c);
}
BENCHMARK(BM_NnItsmcUpdate);

void BM_NnItsmcUpdateLargeError(benchmark::State& state) {
  mrm::NnItsmcJointController c(mrm::NnItsmcGains{}, mrm::NnItsmcOptions{});
  run_updates(state, c, true);
}
BENCHMARK(BM_NnItsmcUpdateLargeError);

void BM_NnItsmcUpdatePaper(benchmark::State& state) {
  mrm::NnItsmcJointController c(mrm::NnItsmcGains::paper(), mrm::NnItsmcOptions{});
  run_updates(state, c);
}
BENCHMARK(BM_NnItsmcUpdatePaper);

void run_arm_updates(benchmark::State& state, const mrm::NnItsmcGains& gains) {
  constexpr int kJoints = 3;
  std::vector<std::unique_ptr<mrm::JointController>> joints;
  for (int i = 0; i < kJoints; ++i)
    joints.push_back(std::make_unique<mrm::NnItsmcJointController>(gains, mrm::NnItsmcOptions{}));
  mrm::DecentralizedController arm(std::move(joints));
  // Column i of the arm's signals at period k: the table's row k + i kTable/3.
  const auto& table = signal_table();
  auto fill = [&](std::size_t k, Eigen::VectorXd(&v)[6]) {
    for (int i = 0; i < kJoints; ++i) {
      const mrm::JointSignals& s = table[(k + static_cast<std::size_t>(i) * (kTable / 3)) & (kTable - 1)];
      v[0][i] = s.q, v[1][i] = s.dq, v[2][i] = s.tau_s, v[3][i] = s.q_ref, v[4][i] = s.dq_ref, v[5][i] = s.ddq_ref;
    }
  };
  Eigen::VectorXd v[6];
  for (auto& x : v) x = Eigen::VectorXd::Zero(kJoints);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(kJoints);
  const mrm::ArmSignals in{0.0, v[0], v[1], v[2], v[3], v[4], v[5]};
  fill(0, v);
  arm.reset(in);
  std::size_t k = 0;
  for (auto _ : state) {
    fill(k, v);
    benchmark::DoNotOptimize(arm.update(in, 1e-4, u));
    benchmark::DoNotOptimize(u.data());
    k = (k + 1) & (kTable - 1);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_NnItsmcArmUpdate(benchmark::State& state) { run_arm_updates(state, mrm::NnItsmcGains{}); }
BENCHMARK(BM_NnItsmcArmUpdate);

void BM_NnItsmcArmUpdatePaper(benchmark::State& state) { run_arm_updates(state, mrm::NnItsmcGains::paper()); }
BENCHMARK(BM_NnItsmcArmUpdatePaper);

void BM_PidSmcUpdate(benchmark::State& state) {
  mrm::PidSmcJointController c(mrm::PidSmcGains{}, mrm::Switching::sign);
  run_updates(state, c);
}
BENCHMARK(BM_PidSmcUpdate);

void BM_NftsmcUpdate(benchmark::State& state) {
  mrm::NftsmcJointController c(mrm::NftsmcGains{}, mrm::Switching::sign);
  run_updates(state, c);
}
BENCHMARK(BM_NftsmcUpdate);

}  // namespace

BENCHMARK_MAIN();
