// The paper's study scenarios with every controller: no divergence, applied torque within the
// true limits at every control instant, and tracking where the controller can track.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

using namespace mrm;

namespace {

// Checks every recorded instant (output.every = 1) against the true limits implied by the
// scenario's torque_limits faults.
class LimitChecker final : public TrajectorySink {
 public:
  explicit LimitChecker(const Scenario& sc) : sc_(sc) {}
  void begin(const Simulator&) override {}
  void end(const Simulator&) override {}
  void row(const Simulator& sim) override {
    for (int i = 0; i < sim.dof(); ++i) {
      const JointModule& m = sc_.model.modules[static_cast<std::size_t>(i)];
      double lo = m.rated_torque_min, hi = m.rated_torque_max;
      for (const auto& f : sc_.faults)
        if (const auto* lim = std::get_if<TorqueLimitsFault>(&f.kind); lim && f.joint == i && sim.time() >= f.at) {
          lo = lim->limit_min;
          hi = lim->limit_max;
        }
      const double tau = sim.applied_torque()[i];
      if (tau < lo || tau > hi) ++violations;
      max_abs_tau = std::max(max_abs_tau, std::abs(tau));
    }
  }
  long violations = 0;
  double max_abs_tau = 0.0;

 private:
  const Scenario& sc_;
};

struct Outcome {
  RunSummary summary;
  long violations;
};

Outcome run(const std::string& scenario_file, const std::string& controller) {
  Scenario sc = load_scenario_file(std::string(MRM_SOURCE_DIR) + "/scenarios/" + scenario_file);
  sc.output.every = 1;
  const auto sim = make_simulator(sc, controller);
  LimitChecker checker(sc);
  Outcome o{sim->run(&checker), 0};
  o.violations = checker.violations;
  return o;
}

double worst_rmse(const RunSummary& s) {
  double w = 0;
  for (const auto& j : s.joints) w = std::max(w, j.rmse);
  return w;
}

const char* kControllers[] = {"nn_itsmc", "pid_smc", "nftsmc", "pd_jtf", "computed_torque"};

}  // namespace

TEST(Study, NoControllerDivergesAndTorquesStayWithinTheTrueLimits) {
  for (const char* file : {"paper_no_fault.yaml", "paper_fault.yaml", "paper_fault_physical.yaml"})
    for (const char* ctl : kControllers) {
      SCOPED_TRACE(std::string(file) + " " + ctl);
      const Outcome o = run(file, ctl);
      EXPECT_FALSE(o.summary.diverged) << o.summary.diverged_reason();
      EXPECT_EQ(o.summary.steps, 200000);
      EXPECT_EQ(o.violations, 0);
    }
}

TEST(Study, EveryControllerTracksWhenTheDisturbanceIsReadOnTheJointSide) {
  for (const char* ctl : kControllers) {
    SCOPED_TRACE(ctl);
    const Outcome o = run("paper_no_fault_joint_side.yaml", ctl);
    EXPECT_FALSE(o.summary.diverged);
    EXPECT_LT(worst_rmse(o.summary), 2e-3);  // measured: 1e-7 (nftsmc) ... 1.5e-3 (pd_jtf) rad
  }
}

TEST(Study, UnderTheMotorSideDisturbanceTheBaselinesTrackOnlyAboveTheirBound) {
  // Eq. (2) as written puts 0.3 N m on the motor side: up to 97.5 rad/s^2 on the joint
  // (switching_bound.hpp), over four times the paper's literal switching gain (20 rad/s^2, preset
  // paper), under the defaults' 117 rad/s^2. Measured RMSE (rad, worst joint), 20 s: nn_itsmc
  // (defaults) a few 1e-4 .. 1e-3, pd_jtf 7.6e-2, computed_torque 7.1e-2; pid_smc 2.1e-4 and
  // nftsmc 7.3e-6 with their defaults, 2.9 and 4.4 with the paper's k.
  EXPECT_LT(worst_rmse(run("paper_no_fault.yaml", "nn_itsmc").summary), 5e-3);
  EXPECT_LT(worst_rmse(run("paper_no_fault.yaml", "pd_jtf").summary), 0.1);
  EXPECT_LT(worst_rmse(run("paper_no_fault.yaml", "computed_torque").summary), 0.1);
  EXPECT_LT(worst_rmse(run("paper_no_fault.yaml", "pid_smc").summary), 1e-3);
  EXPECT_LT(worst_rmse(run("paper_no_fault.yaml", "nftsmc").summary), 1e-4);
  Scenario sc = load_scenario_file(std::string(MRM_SOURCE_DIR) + "/scenarios/paper_no_fault.yaml");
  for (const char* type : {"pid_smc", "nftsmc"}) {
    ControllerSpec paper;
    paper.type = type;
    paper.preset = "paper";
    EXPECT_GT(worst_rmse(make_simulator(sc, paper)->run()), 0.5) << type;
  }
}

TEST(Study, ReproduceWritesTablesRunsAndFigures) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("mrm_reproduce_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = std::string(MRM_CLI) + " reproduce --out " + out.string() + " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream csv(out / "table1.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "scenario,controller,joint,rmse,paper_rmse");
  int rows = 0, with_paper = 0;
  while (std::getline(csv, line)) {
    ++rows;
    if (line.back() != ',') ++with_paper;
  }
  EXPECT_EQ(rows, 72);        // 3 scenarios x 8 controller entries x 3 joints
  EXPECT_EQ(with_paper, 48);  // fault_physical has no paper column
  for (const char* fig : {"fig2_disturbance_estimate", "fig3_tracking_no_fault", "fig4_errors_no_fault",
                          "fig5_inputs_no_fault", "fig6_errors_fault", "fig7_inputs_fault"})
    for (const char* ext : {".png", ".svg"}) EXPECT_TRUE(fs::exists(out / (std::string(fig) + ext))) << fig << ext;
  for (const char* sc : {"no_fault", "fault", "fault_physical"})
    for (const char* ctl : {"pid_smc", "nftsmc", "nn_itsmc"}) {
      EXPECT_TRUE(fs::exists(out / sc / ctl / "trajectory.csv"));
      EXPECT_TRUE(fs::exists(out / sc / ctl / "summary.json"));
    }
  std::ifstream nn(out / "no_fault" / "nn_itsmc" / "trajectory.csv");
  std::getline(nn, line);
  for (const char* col : {",s1,", ",omega_hat1,", ",upsilon1,"}) EXPECT_NE(line.find(col), std::string::npos) << col;
  fs::remove_all(out);
}
