// The simulate command end to end on the acceptance fixture: files, columns, rows, determinism,
// and the summary's statistics against the trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "mrm/io/scenario_file.hpp"
#include "mrm/output/run_output.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "mrm/simulation/simulator.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

int run_cli(const std::string& args) {
  const std::string cmd = std::string(MRM_CLI) + " " + args + " > /dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  return out;
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("mrm_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(p);
  return p;
}

}  // namespace

TEST(Simulate, AcceptanceFixtureRunsUnchanged) {
  const fs::path out = scratch("fixture");
  ASSERT_EQ(run_cli("simulate " + std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml --out " + out.string()), 0);
  const std::string csv = mrm::test_support::read_file(out / "trajectory.csv");
  std::stringstream ss(csv);
  std::string header;
  std::getline(ss, header);
  const auto cols = split(header);
  const std::vector<std::string> expected_start{"t", "q1", "dq1", "u1", "tau1", "tau_s1", "d1", "q2"};
  ASSERT_GE(cols.size(), 19u);
  for (std::size_t i = 0; i < expected_start.size(); ++i) EXPECT_EQ(cols[i], expected_start[i]);
  EXPECT_EQ(cols.size(), 1u + 3u * 6u);  // no reference: no q_ref, dq_ref, e columns
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(ss, line);) rows.push_back(split(line));
  ASSERT_EQ(rows.size(), 501u);  // 5000 periods, every 10th instant, t = 0 and t = 0.5 included
  EXPECT_EQ(std::stod(rows.front()[0]), 0.0);
  EXPECT_NEAR(std::stod(rows.back()[0]), 0.5, 1e-12);
  EXPECT_NEAR(std::stod(rows.front()[1]), 0.1, 1e-15);                   // initial q1
  EXPECT_NEAR(std::stod(rows[1][3]), 0.05 * std::sin(3 * 1e-3), 1e-15);  // u1 at t = 1 ms
  const auto summary = nlohmann::json::parse(mrm::test_support::read_file(out / "summary.json"));
  EXPECT_EQ(summary["steps"], 5000);
  EXPECT_EQ(summary["diverged"], false);
  EXPECT_TRUE(summary["diverged_at_s"].is_null());
  EXPECT_EQ(summary["joints"].size(), 3u);
  fs::remove_all(out);
}

TEST(Simulate, SameFileSameBits) {
  const fs::path a = scratch("det_a"), b = scratch("det_b");
  const std::string scenario = std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml";
  ASSERT_EQ(run_cli("simulate " + scenario + " --out " + a.string()), 0);
  ASSERT_EQ(run_cli("simulate " + scenario + " --out " + b.string()), 0);
  EXPECT_EQ(mrm::test_support::read_file(a / "trajectory.csv"), mrm::test_support::read_file(b / "trajectory.csv"));
  auto ja = nlohmann::json::parse(mrm::test_support::read_file(a / "summary.json")),
       jb = nlohmann::json::parse(mrm::test_support::read_file(b / "summary.json"));
  ja.erase("wall_time_s");
  jb.erase("wall_time_s");
  EXPECT_EQ(ja, jb);
  fs::remove_all(a);
  fs::remove_all(b);
}

TEST(Simulate, NoTemporaryFilesAreLeftBehind) {
  const fs::path out = scratch("tmpfiles");
  ASSERT_EQ(run_cli("simulate " + std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml --out " + out.string()), 0);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{".mrm-output", "summary.json", "trajectory.csv"}));
  for (const auto& e : fs::directory_iterator(out.parent_path()))  // no staging directory beside DIR
    EXPECT_NE(e.path().filename().string().rfind(out.filename().string() + ".mrm-staging-", 0), 0u) << e.path();
  fs::remove_all(out);
}

TEST(Simulate, DivergenceEndsTheRunWithExitCode3) {
  // A huge constant torque on a frictionless arm spins it past max_speed.
  const fs::path dir = scratch("diverge");
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "robot: " << MRM_FIXTURES_DIR << "/robots/mrm3_viscous.yaml\n"
                                << "simulation: {duration: 5.0, control_period: 1.0e-3, max_speed: 50}\n"
                                << "controller: {type: open_loop, torque: ['0.5', '0', '0']}\n";
  const fs::path out = dir / "out";
  ASSERT_EQ(run_cli("simulate " + (dir / "s.yaml").string() + " --out " + out.string()), 3);
  const auto summary = nlohmann::json::parse(mrm::test_support::read_file(out / "summary.json"));
  EXPECT_EQ(summary["diverged"], true);
  EXPECT_GT(summary["diverged_at_s"].get<double>(), 0.0);
  EXPECT_LT(summary["diverged_at_s"].get<double>(), 5.0);
  fs::remove_all(dir);
}

TEST(Simulate, BadInputLeavesNoOutputAndExits2) {
  const fs::path dir = scratch("bad");
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "robot: mrm3\nsimulation: {duration: 1.0}\ncontroller: {type: no_such_controller}\n";
  const fs::path out = dir / "out";
  EXPECT_EQ(run_cli("simulate " + (dir / "s.yaml").string() + " --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run_cli("simulate " + (dir / "missing.yaml").string() + " --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run_cli("simulate --no-such-flag"), 2);
  fs::remove_all(dir);
}

// A Scenario built in code skips the loader's timing checks: the simulator itself refuses a
// period count that does not fit (1e16 s once ran "0 periods" and wrote null statistics), and a
// run of 0 periods still records t = 0, so no statistic is ever null.
TEST(Simulate, NoSummaryStatisticIsNullForAnyPeriodCount) {
  mrm::Scenario sc = mrm::load_scenario_file(std::string(MRM_FIXTURES_DIR) + "/open_loop_viscous.yaml");
  const mrm::ControllerContext ctx{sc.model, sc.simulation.control_period, sc.reference.given};
  for (const double duration : {1e16, 1e300, -1.0, std::nan("")}) {
    sc.simulation.duration = duration;
    EXPECT_THROW(mrm::Simulator(sc, mrm::make_controller(sc.controller, ctx)), std::invalid_argument) << duration;
  }
  sc.simulation.duration = 0.0;
  mrm::Simulator sim(sc, mrm::make_controller(sc.controller, ctx));
  const mrm::RunSummary summary = sim.run(nullptr);
  EXPECT_EQ(summary.steps, 0);
  // (rmse and diverged_at are null by design here: no reference, no divergence)
  const auto json = nlohmann::json::parse(mrm::summary_json_text(summary, sim));
  for (const auto& joint : json["joints"])
    for (const char* metric : {"max_abs_tau_Nm", "saturated_fraction", "u_total_variation_Nm"})
      EXPECT_TRUE(joint[metric].is_number()) << metric << " in " << json.dump();
}

// The benchmark's measures in summary.json are the run's own (EpisodeMetrics, tested by hand in
// test_benchmark_measures), with null where they do not apply and "never" for a recovery that
// did not happen by the run's end.
TEST(Simulate, SummaryCarriesTheBenchmarkMeasures) {
  mrm::Scenario sc = mrm::load_scenario_text(
      "robot: mrm3\nsimulation: {duration: 0.3, control_period: 1.0e-4}\n"
      "reference: {q: [\"0.1*sin(t)\", \"0.1*sin(t)\", \"0.1*sin(t)\"]}\n"
      "controller: {type: pd_jtf}\n"
      "faults:\n  - {type: loss_of_effectiveness, joint: 2, at: 0.1, fraction: 0.5}\n",
      "measures.yaml", ".");
  const mrm::ControllerContext ctx{sc.model, sc.simulation.control_period, sc.reference.given};
  mrm::Simulator sim(sc, mrm::make_controller(sc.controller, ctx));
  mrm::RunSummary summary = sim.run(nullptr);
  auto json = nlohmann::json::parse(mrm::summary_json_text(summary, sim));
  ASSERT_EQ(json["joints"].size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    const mrm::JointStats& js = summary.joints[j];
    const auto& o = json["joints"][j];
    ASSERT_TRUE(std::isfinite(js.rmse_after_fault) && !std::isnan(js.recovery_time)) << j;
    EXPECT_EQ(o["rmse_after_fault_rad"].get<double>(), js.rmse_after_fault) << j;
    EXPECT_EQ(o["peak_error_after_fault_rad"].get<double>(), js.peak_error_after_fault) << j;
    if (std::isinf(js.recovery_time))
      EXPECT_EQ(o["recovery_time_s"], "never") << j;
    else
      EXPECT_EQ(o["recovery_time_s"].get<double>(), js.recovery_time) << j;
    EXPECT_EQ(o["control_effort_N2m2s"].get<double>(), js.control_effort) << j;
    EXPECT_GT(js.control_effort, 0.0) << j;
  }
  summary.joints[0].recovery_time = std::numeric_limits<double>::infinity();
  summary.joints[2].rmse_after_fault = summary.joints[2].peak_error_after_fault = summary.joints[2].recovery_time =
      std::numeric_limits<double>::quiet_NaN();
  json = nlohmann::json::parse(mrm::summary_json_text(summary, sim));
  EXPECT_EQ(json["joints"][0]["recovery_time_s"], "never");
  EXPECT_TRUE(json["joints"][2]["rmse_after_fault_rad"].is_null());
  EXPECT_TRUE(json["joints"][2]["peak_error_after_fault_rad"].is_null());
  EXPECT_TRUE(json["joints"][2]["recovery_time_s"].is_null());
}
