// The benchmark's library parts (mrm/campaign/benchmark.hpp, mrm/io/benchmark_file.hpp): the
// scorecard's measures over the joints by hand, the reference rows read back bitwise, stale rows
// and bad suite files refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "mrm/campaign/benchmark.hpp"
#include "mrm/core/input_error.hpp"
#include "temp_dir.hpp"

namespace {

using mrm::test_support::TempDir;

double measure(const char* name, const mrm::EpisodeMetrics& m) {
  for (const auto& x : mrm::benchmark_measures())
    if (std::string(x.name) == name) return x.get(m);
  ADD_FAILURE() << "no measure " << name;
  return NAN;
}

mrm::EpisodeMetrics two_joints() {
  mrm::EpisodeMetrics m;
  m.joints.resize(2);
  m.joints[0].rmse_after_fault = 0.3;
  m.joints[1].rmse_after_fault = 0.4;
  m.joints[0].peak_error_after_fault = 0.1;
  m.joints[1].peak_error_after_fault = 0.25;
  m.joints[0].recovery_time = 0.5;
  m.joints[1].recovery_time = 0.7;
  m.joints[0].control_effort = 1.5;
  m.joints[1].control_effort = 2.0;
  m.joints[0].saturated_fraction = 0.2;
  m.joints[1].saturated_fraction = 0.4;
  m.joints[0].u_total_variation = 3.0;
  m.joints[1].u_total_variation = 4.0;
  m.rmse_total = 0.9;
  return m;
}

TEST(BenchmarkMeasures, OverTheJointsByHand) {
  mrm::EpisodeMetrics m = two_joints();
  EXPECT_DOUBLE_EQ(measure("rmse_total", m), 0.9);
  EXPECT_DOUBLE_EQ(measure("rmse_after_fault", m), 0.5);  // sqrt(0.09 + 0.16)
  EXPECT_DOUBLE_EQ(measure("peak_e_after_fault", m), 0.25);
  EXPECT_DOUBLE_EQ(measure("recovery_time_s", m), 0.7);  // the last joint to recover
  EXPECT_DOUBLE_EQ(measure("control_effort", m), 3.5);
  EXPECT_DOUBLE_EQ(measure("saturated_fraction", m), 0.3);
  EXPECT_DOUBLE_EQ(measure("u_total_variation", m), 7.0);
  // One joint that never recovers: the arm never does.
  m.joints[0].recovery_time = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(std::isinf(measure("recovery_time_s", m)));
  // No fault: the after-fault measures are not applicable.
  for (auto& j : m.joints) j.peak_error_after_fault = j.recovery_time = NAN;
  EXPECT_TRUE(std::isnan(measure("peak_e_after_fault", m)));
  EXPECT_TRUE(std::isnan(measure("recovery_time_s", m)));
}

// The ci suite of the source tree (MRM_BENCHMARKS_DIR points the loader at it).
mrm::BenchmarkSuite ci_suite() {
  ::setenv("MRM_BENCHMARKS_DIR", (MRM_SOURCE_DIR + "/benchmarks").c_str(), 1);
  return mrm::load_benchmark_suite("ci");
}

TEST(BenchmarkReference, RowsReadBackBitwiseWithTheirCause) {
  const mrm::BenchmarkSuite suite = ci_suite();
  ASSERT_FALSE(suite.entries.empty());
  mrm::CampaignSpec spec = suite.entries[0].campaign;
  spec.episodes_per_point = 2;
  spec.controllers.resize(2);
  mrm::CampaignOptions options;
  options.workers = 2;
  mrm::CampaignResult r = mrm::run_campaign(spec, options);
  ASSERT_EQ(r.rows.size(), 4u);
  // A diverged row with a cause and a never-recovered joint, as the file must carry them.
  r.rows[1].metrics.diverged = true;
  r.rows[1].metrics.diverged_at = 1.25;
  r.rows[1].metrics.diverged_cause = mrm::DivergenceCause::speed_limit;
  r.rows[2].metrics.joints[1].recovery_time = std::numeric_limits<double>::infinity();
  TempDir dir("benchmark_reference");
  const std::string file = dir.write("rows.csv", mrm::reference_rows_csv(spec, r));
  const mrm::ReferenceRows back = mrm::read_reference_rows(file, spec, r.dof);
  ASSERT_EQ(back.controllers, spec.controller_names());
  for (const auto& row : r.rows) {
    const mrm::EpisodeMetrics& b = back.rows[row.controller][static_cast<std::size_t>(row.episode)];
    const std::vector<double> x = mrm::metric_row(row.metrics), y = mrm::metric_row(b);
    ASSERT_EQ(x.size(), y.size());
    for (std::size_t k = 0; k < x.size(); ++k)
      EXPECT_TRUE((std::isnan(x[k]) && std::isnan(y[k])) || x[k] == y[k])
          << "episode " << row.episode << " column " << mrm::metric_columns(r.dof)[k] << ": " << x[k] << " vs " << y[k];
    EXPECT_EQ(b.diverged_cause, row.metrics.diverged_cause);
  }
}

TEST(BenchmarkReference, RowsOfOtherDrawsOrCountsAreRefused) {
  const mrm::BenchmarkSuite suite = ci_suite();
  const mrm::BenchmarkEntry& e = suite.entries[0];
  const std::string committed = suite.reference_dir + "/" + e.id() + ".csv";
  const int dof = 3;
  EXPECT_NO_THROW(mrm::read_reference_rows(committed, e.campaign, dof));
  // The same rows against the campaign with another seed: episode 0's drawn values differ.
  mrm::CampaignSpec other = e.campaign;
  other.seed += 1;
  try {
    mrm::read_reference_rows(committed, other, dof);
    ADD_FAILURE() << "rows of other draws were read";
  } catch (const mrm::InputError& err) {
    EXPECT_EQ(err.line(), 2);
    EXPECT_NE(std::string(err.what()).find("episode 0's drawn"), std::string::npos) << err.what();
  }
  // More episodes than the rows hold.
  mrm::CampaignSpec more = e.campaign;
  more.episodes_per_point += 1;
  EXPECT_THROW(mrm::read_reference_rows(committed, more, dof), mrm::InputError);
}

TEST(BenchmarkSuiteFile, BadSuitesAreRefusedAtTheirKey) {
  const std::string campaigns = MRM_SOURCE_DIR + "/benchmarks/campaigns";
  TempDir dir("benchmark_suite");
  auto message = [&](const std::string& text) -> std::string {
    const std::string f = dir.write("suite.yaml", text);
    try {
      mrm::load_benchmark_suite(f);
    } catch (const mrm::InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  const std::string entry = "  - { class: bias, arm: mrm3, campaign: " + campaigns + "/bias/mrm3.yaml";
  EXPECT_NE(
      message("reference: r\nentries:\n" + entry + ", episodes: 21 }\n").find("suite.yaml:3: entries[0].episodes"),
      std::string::npos);
  EXPECT_NE(message("reference: r\nentries:\n" + entry + " }\n" + entry + " }\n").find("bias_mrm3 is listed twice"),
            std::string::npos);
  EXPECT_NE(message("reference: r\nentrys: []\n").find("suite.yaml:2: entrys: unknown key"), std::string::npos);
  EXPECT_NE(message("reference: r\ntuned: [nn_itsmc]\ntuned_dir: nowhere\nentries:\n" + entry + " }\n")
                .find("nowhere/mrm3/nn_itsmc.yaml"),
            std::string::npos);
  EXPECT_NE(
      message("reference: r\nentries:\n  - { class: Bias, arm: mrm3, campaign: x.yaml }\n").find("entries[0].class"),
      std::string::npos);
  // A correct one loads, episodes set from the entry.
  const std::string ok = dir.write("ok.yaml", "reference: r\nentries:\n" + entry + ", episodes: 3 }\n");
  const mrm::BenchmarkSuite s = mrm::load_benchmark_suite(ok);
  ASSERT_EQ(s.entries.size(), 1u);
  EXPECT_EQ(s.entries[0].campaign.episode_count(), 3);
  EXPECT_EQ(s.entries[0].id(), "bias_mrm3");
}

}  // namespace
