// The typed episode metrics (mrm/simulation/episode_metrics.hpp): the one table of columns, the
// packed form the journal and MPI use, and the record stage that computes them (the error after
// a fault's onset against a hand computation from the trajectory).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/episode_metrics.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/simulator.hpp"

using namespace mrm;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool same_bits(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

EpisodeMetrics example(int dof) {
  EpisodeMetrics m;
  for (int j = 0; j < dof; ++j)
    m.joints.push_back({0.1 * (j + 1), 0.2 + j, 1.5 * j, 0.25, 300.0 + j, j == 0 ? kNaN : 0.01 * j, 0.03 * j,
                        j == 0 ? std::numeric_limits<double>::infinity() : 0.5, 2.0 + j});
  m.rmse_total = 0.7;
  m.diverged = true;
  m.diverged_at = 1.25;
  m.diverged_cause = DivergenceCause::controller_non_finite;
  return m;
}

// Collects q - q_ref at every control instant at or after `onset` (the simulator calls row()
// at every instant with output.every = 1).
class ErrorAfter final : public TrajectorySink {
 public:
  explicit ErrorAfter(double onset) : onset_(onset) {}
  void begin(const Simulator& sim) override { sum_.assign(static_cast<std::size_t>(sim.dof()), 0.0); }
  void row(const Simulator& sim) override {
    if (sim.time() < onset_) return;
    ++n_;
    for (int i = 0; i < sim.dof(); ++i) {
      const double e = sim.state().q[i] - sim.q_ref()[i];
      sum_[static_cast<std::size_t>(i)] += e * e;
    }
  }
  void end(const Simulator&) override {}
  double rmse(int i) const { return std::sqrt(sum_[static_cast<std::size_t>(i)] / static_cast<double>(n_)); }

 private:
  double onset_;
  std::vector<double> sum_;
  long n_ = 0;
};

}  // namespace

TEST(EpisodeMetrics, ColumnsAreTheTablesInEpisodesCsvOrder) {
  EXPECT_EQ(metric_columns(2), (std::vector<std::string>{"rmse1",
                                                         "max_abs_e1",
                                                         "max_abs_tau1",
                                                         "saturated_fraction1",
                                                         "u_total_variation1",
                                                         "rmse_after_fault1",
                                                         "peak_e_after_fault1",
                                                         "recovery_time_s1",
                                                         "control_effort1",
                                                         "rmse2",
                                                         "max_abs_e2",
                                                         "max_abs_tau2",
                                                         "saturated_fraction2",
                                                         "u_total_variation2",
                                                         "rmse_after_fault2",
                                                         "peak_e_after_fault2",
                                                         "recovery_time_s2",
                                                         "control_effort2",
                                                         "rmse_total",
                                                         "diverged",
                                                         "diverged_at_s"}));
  const EpisodeMetrics m = example(2);
  const std::vector<double> row = metric_row(m);
  ASSERT_EQ(row.size(), metric_columns(2).size());
  EXPECT_EQ(row[4], 300.0);  // u_total_variation1
  EXPECT_EQ(row[14], 0.01);  // rmse_after_fault2
  EXPECT_EQ(row[18], 0.7);   // rmse_total
  EXPECT_EQ(row[19], 1.0);   // diverged
  EXPECT_EQ(row[20], 1.25);  // diverged_at_s
  for (std::size_t k = 0; k < row.size(); ++k) EXPECT_TRUE(same_bits(metric_value(m, k), row[k])) << k;
}

TEST(EpisodeMetrics, PackedRowsReadBackBitwiseWithTheirCause) {
  for (int dof : {1, 3, 7}) {
    const EpisodeMetrics m = example(dof);
    std::vector<double> packed(packed_metric_size(dof));
    pack_metrics(m, packed.data());
    EpisodeMetrics back;
    ASSERT_TRUE(unpack_metrics(packed.data(), dof, back));
    EXPECT_EQ(back.diverged_cause, DivergenceCause::controller_non_finite);
    const std::vector<double> a = metric_row(m), b = metric_row(back);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(same_bits(a[k], b[k])) << dof << " " << k;
  }
}

TEST(EpisodeMetrics, MalformedPackedRowsAreRefused) {
  const EpisodeMetrics m = example(2);
  std::vector<double> packed(packed_metric_size(2));
  pack_metrics(m, packed.data());
  EpisodeMetrics back;
  std::vector<double> bad = packed;
  bad.back() = 17.0;  // no such cause
  EXPECT_FALSE(unpack_metrics(bad.data(), 2, back));
  bad.back() = 0.0;  // diverged without a cause
  EXPECT_FALSE(unpack_metrics(bad.data(), 2, back));
  bad = packed;
  bad[bad.size() - 3] = 0.5;  // diverged is a flag
  EXPECT_FALSE(unpack_metrics(bad.data(), 2, back));
}

TEST(EpisodeMetrics, TheRecordStageComputesTheErrorAfterTheFaultAndTheTotal) {
  const std::string fixture = std::string(MRM_FIXTURES_DIR) + "/campaign_base.yaml";
  Scenario s = load_scenario_file(
      fixture, {{"faults[0].at", "0.1", {}}, {"simulation.duration", "0.3", {}}, {"output.every", "1", {}}});
  ASSERT_FALSE(s.faults.empty());
  const double onset = s.faults[0].at;
  const RunSummary r = make_simulator(s)->run();
  ErrorAfter after(onset);
  make_simulator(s)->run(&after);
  double sum_sq = 0.0;
  for (int i = 0; i < s.model.dof(); ++i) {
    EXPECT_EQ(r.joints[static_cast<std::size_t>(i)].rmse_after_fault, after.rmse(i)) << i;
    sum_sq += r.joints[static_cast<std::size_t>(i)].rmse * r.joints[static_cast<std::size_t>(i)].rmse;
  }
  EXPECT_EQ(r.rmse_total, std::sqrt(sum_sq));
  EXPECT_EQ(r.diverged_cause, DivergenceCause::none);
  EXPECT_EQ(r.diverged_reason(), "");

  s.faults.clear();
  const RunSummary no_fault = make_simulator(s)->run();
  for (const JointStats& js : no_fault.joints) EXPECT_TRUE(std::isnan(js.rmse_after_fault));
}

TEST(EpisodeMetrics, EachCauseHasItsMessageAndName) {
  EXPECT_STREQ(to_string(DivergenceCause::controller_non_finite), "the controller produced a non-finite command");
  EXPECT_STREQ(to_string(DivergenceCause::speed_limit), "joint speed beyond simulation.max_speed");
  EXPECT_STREQ(divergence_cause_name(DivergenceCause::plant_singular), "plant_singular");
  for (int c = 1; c < kDivergenceCauseCount; ++c) EXPECT_STRNE(to_string(static_cast<DivergenceCause>(c)), "") << c;
}
