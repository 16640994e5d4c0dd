// The MuJoCo plant (plant: {engine: mujoco}, src/mujoco/) against our plant where the two models
// are the same: the armature model (rotor_coupling: false), viscous friction, no contacts, RK4.
// The MJCF is export_mjcf's of the robot file; the scenario maps its hinges to the same motors.
// Open loop, closed loop with the laws whose command is Lipschitz in the state (pd_jtf, nn_itsmc
// with switching: saturation and the super-twisting term off), faults of every type, a
// disturbance, our Coulomb/Stribeck friction: the same trajectories to 1e-9 rad. The full
// nn_itsmc with saturation (its sig^1/2 term is continuous, not Lipschitz) to 1e-7 rad and the
// RMSE to 1 %; a sign-switching law (pid_smc): the per-joint RMSE within 1 %. And the deliberate
// mismatches: the mapping's gear ratio off by 1 %, the friction left out of MuJoCo's side, move
// the trajectories far beyond 1e-9 rad (so the agreement checks are not ones that cannot fail).
// docs/model.md "Agreement" shows this test's report lines (scripts/doc_numbers.py).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "../temp_dir.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/mjcf.hpp"
#include "mrm/io/robot_file.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"

namespace {

using mrm::test_support::TempDir;

std::string fmt_double(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

const std::string kRobot = std::string(MRM_FIXTURES_DIR) + "/robots/mrm3_viscous.yaml";

// What both scenarios share: timing, initial state, reference, disturbance, faults, controller.
std::string common(const std::string& controller, bool faults, double duration, bool every_fault,
                   const std::string& extra_faults = "") {
  std::string s = "simulation: {duration: " + std::to_string(duration) + ", control_period: 1.0e-4}\n";
  if (controller == "open_loop") {
    s += "initial_state: {q: [0.1, -0.2, 0.3], dq: [0, 0, 0]}\n";
    s +=
        "controller: {type: open_loop, torque: [\"0.05*sin(3*t)\", \"0.08*sin(2*t+1.5708)\", \"0.03*sin(5*t+0.5)\"]}\n";
  } else {
    s += "reference: {q: [\"0.6*sin(1.5*t)\", \"0.5*sin(0.4*t) + 0.5*(cos(2*t) - 1)\", \"0.6*sin(2*t) - "
         "0.4*sin(t)\"]}\n";
    s += "controller: " + controller + "\n";
  }
  s += "disturbance: {side: motor, torque: [\"0.03*sin(t)\", \"0.03*sin(t) - 0.02*cos(t)^2\", \"0.02*cos(t)\"]}\n";
  if (faults)
    s += "faults:\n"
         "  - {type: additive, joint: 1, at: 0.3, domain: acceleration, expr: \"1.5*sin(theta)\"}\n"
         "  - {type: additive, joint: 2, at: 0.35, domain: torque, expr: \"0.1*tau\"}\n"
         "  - {type: loss_of_effectiveness, joint: 3, at: 0.4, fraction: 0.3}\n"
         "  - {type: bias, joint: 1, at: 0.5, torque: 0.01}\n";
  if (faults && every_fault)
    s += "  - {type: torque_limits, joint: 2, at: 0.6, limits: [-0.2, 0.25]}\n"
         "  - {type: failure, joint: 3, at: 0.8}\n";
  if (!extra_faults.empty()) s += (faults ? "" : "faults:\n") + extra_faults;
  return s;
}

// The scenario on our plant, and the same on MuJoCo with the exported MJCF (armature left to
// the mapping: the MJCF's armature is set to 0, so that the mapping's motor is the one used).
struct Pair {
  mrm::Scenario ours, mujoco;
};

// `friction`, when given, is our nonlinear friction beyond the fixture's viscous term (e.g.
// "coulomb: 0.004, stribeck: 0.002"): in our robot file beside `viscous`, and in the MuJoCo
// plant's module mapping (its viscous part is the exported MJCF's damping) unless
// `friction_on_mujoco` is false (the deliberate mismatch: MuJoCo's side without it).
Pair make_pair(const TempDir& dir, const std::string& controller, bool faults, double gear_scale = 1.0,
               double duration = 1.0, bool every_fault = true, bool keep_armature = false,
               const std::string& extra_faults = "", const std::string& friction = "", bool friction_on_mujoco = true) {
  const mrm::Model model = mrm::load_robot_file(kRobot);
  std::string xml = mrm::export_mjcf(model, 1e-4, "RK4");
  if (!keep_armature) xml = std::regex_replace(xml, std::regex("armature=\"[^\"]*\""), "armature=\"0\"");
  dir.write("arm.xml", xml);
  const std::string body = common(controller, faults, duration, every_fault, extra_faults);
  Pair p;
  std::string robot = kRobot;
  if (!friction.empty()) {
    const std::string text = mrm::test_support::read_file(kRobot);
    const std::string viscous = "friction: { viscous: 2.0e-4 }";
    if (text.find(viscous) == std::string::npos)
      throw std::runtime_error(kRobot + ": no \"" + viscous + "\" to extend");
    dir.write("robot.yaml", std::regex_replace(text, std::regex("friction: \\{ viscous: 2.0e-4 \\}"),
                                               "friction: { viscous: 2.0e-4, " + friction + " }"));
    robot = (dir.path() / "robot.yaml").string();
  }
  p.ours = mrm::load_scenario_text("robot: " + robot + "\n" + body, "ours.yaml", dir.path().string());
  std::string plant = "plant:\n  engine: mujoco\n  mjcf: arm.xml\n  modules:\n";
  for (const auto& m : model.modules)
    plant += "    - {joint: " + m.name + ", motor: {rotor_inertia: " + fmt_double(m.rotor_inertia) +
             ", gear_ratio: " + fmt_double(m.gear_ratio * gear_scale) + ", torque_limits: [" +
             fmt_double(m.rated_torque_min) + ", " + fmt_double(m.rated_torque_max) + "]}" +
             (!friction.empty() && friction_on_mujoco ? ", friction: {" + friction + "}" : std::string()) + "}\n";
  p.mujoco = mrm::load_scenario_text(plant + body, "mujoco.yaml", dir.path().string());
  return p;
}

// Every control instant's q (one row per period).
class Recorder : public mrm::TrajectorySink {
 public:
  std::vector<Eigen::VectorXd> q, tau_s;
  void begin(const mrm::Simulator&) override {}
  void row(const mrm::Simulator& sim) override {
    q.push_back(sim.state().q);
    tau_s.push_back(sim.sensor_torque());
  }
  void end(const mrm::Simulator&) override {}
};

struct Compared {
  double max_q = 0.0;      // rad
  double max_tau_s = 0.0;  // N m, joint side
  std::vector<double> rmse_ours, rmse_mujoco;
  bool diverged = false;
  long rows = 0;
};

Compared run_both(const Pair& p) {
  Recorder a, b;
  const mrm::RunSummary sa = mrm::make_simulator(p.ours)->run(&a);
  const mrm::RunSummary sb = mrm::make_simulator(p.mujoco)->run(&b);
  Compared c;
  c.diverged = sa.diverged || sb.diverged;
  EXPECT_EQ(a.q.size(), b.q.size());
  c.rows = static_cast<long>(std::min(a.q.size(), b.q.size()));
  for (long k = 0; k < c.rows; ++k) {
    const double dq = (a.q[k] - b.q[k]).cwiseAbs().maxCoeff();
    c.max_q = std::isnan(dq) ? INFINITY : std::max(c.max_q, dq);
    c.max_tau_s = std::max(c.max_tau_s, (a.tau_s[k] - b.tau_s[k]).cwiseAbs().maxCoeff());
  }
  for (const auto& j : sa.joints) c.rmse_ours.push_back(j.rmse);
  for (const auto& j : sb.joints) c.rmse_mujoco.push_back(j.rmse);
  return c;
}

void report(const std::string& what, const Compared& c) {
  std::printf("[ MuJoCo   ] %s: max |q_ours - q_mujoco| = %.3e rad, max |tau_s diff| = %.3e N m over %ld instants\n",
              what.c_str(), c.max_q, c.max_tau_s, c.rows);
}

}  // namespace

TEST(MujocoPlant, OpenLoopAgreesWithOurPlant) {
  const TempDir dir("mujoco_plant");
  const Compared c = run_both(make_pair(dir, "open_loop", false));
  report("open loop", c);
  EXPECT_FALSE(c.diverged);
  EXPECT_EQ(c.rows, 10001);
  EXPECT_LT(c.max_q, 1e-9);
  EXPECT_LT(c.max_tau_s, 1e-9);
}

TEST(MujocoPlant, OpenLoopWithEveryFaultTypeAgrees) {
  const TempDir dir("mujoco_plant");
  const Compared c = run_both(make_pair(dir, "open_loop", true));
  report("open loop, every fault type", c);
  EXPECT_FALSE(c.diverged);
  EXPECT_LT(c.max_q, 1e-9);
}

TEST(MujocoPlant, ClosedLoopPdJtfWithFaultsAgrees) {
  const TempDir dir("mujoco_plant");
  const Compared c = run_both(make_pair(dir, "{type: pd_jtf}", true));
  report("pd_jtf, faults", c);
  EXPECT_FALSE(c.diverged);
  EXPECT_LT(c.max_q, 1e-9);
}

// The benchmark's fault classes on MuJoCo: a stuck actuator (onset between two control instants:
// it locks at the next one, in the simulator's actuate stage; MuJoCo's control callback then gets
// the locked torque from the shared actuation chain), an intermittent bias and sensor faults
// (the sense stage is shared). pd_jtf feeds tau_s back, so the sensor faults change its commands.
TEST(MujocoPlant, StuckIntermittentAndSensorFaultsAgree) {
  const TempDir dir("mujoco_plant");
  const std::string extra =
      "  - {type: stuck, joint: 1, at: 0.30005}\n"
      "  - {type: bias, joint: 2, at: 0.2, torque: 0.02, period: 0.1, duty: 0.3}\n"
      "  - {type: sensor_bias, joint: 3, at: 0.1, signal: tau_s, value: 0.5}\n"
      "  - {type: sensor_noise, joint: 2, at: 0.1, signal: dq, std: 0.01}\n"
      "  - {type: sensor_dropout, joint: 1, at: 0.6, signal: tau_s}\n"
      "sensors: {seed: 3}\n";
  const Compared c = run_both(make_pair(dir, "{type: pd_jtf}", false, 1.0, 1.0, true, false, extra));
  report("pd_jtf, stuck, intermittent and sensor faults", c);
  EXPECT_FALSE(c.diverged);
  EXPECT_LT(c.max_q, 1e-9);
  EXPECT_LT(c.max_tau_s, 1e-9);
}

TEST(MujocoPlant, ClosedLoopNnItsmcSaturationAgrees) {
  const TempDir dir("mujoco_plant");
  const Compared c = run_both(make_pair(dir, "{type: nn_itsmc, options: {switching: saturation}}", false));
  report("nn_itsmc (switching: saturation), no faults", c);
  EXPECT_FALSE(c.diverged);
  EXPECT_LT(c.max_q, 1e-9);
}

// Both directions: export-mjcf's output as it is (armature I_m gamma^2 in the MJCF, damping gamma *
// viscous), read back as a MuJoCo plant with the plant: block export-mjcf --plant writes, runs the
// robot file's trajectories.
TEST(MujocoPlant, ExportReadBackAsPlantGivesTheRobotFilesTrajectories) {
  const TempDir dir("mujoco_plant");
  const Compared c = run_both(make_pair(dir, "{type: pd_jtf}", true, 1.0, 1.0, true, true));
  report("export-mjcf read back (armature in the MJCF), pd_jtf, faults", c);
  EXPECT_FALSE(c.diverged);
  EXPECT_LT(c.max_q, 1e-9);
  EXPECT_LT(c.max_tau_s, 1e-9);
}

// nn_itsmc's super-twisting term k1 sig^1/2(s) (Eq. 27) is continuous but not Lipschitz at
// s = 0: its slope k1 / (2 |s|^1/2) is unbounded, so near s = 0 the sampled loop expands a
// difference (measured: a round-off difference in the command grows ~1.7x per period while the
// surface crosses 0, and settles at ~1e-8 of the command's scale). Without faults the
// trajectories still agree to 1e-11 rad (the test above); with every fault type (a failing
// joint sweeps its surface through 0 many times) they part by up to 2.8e-8 rad (measured), so
// the full law's bound is 1e-7 rad, and the per-joint RMSE agrees to 1 % (docs/model.md,
// "Agreement"). The 1e-9 agreement with faults is asserted for the Lipschitz part of the law,
// the next test.
TEST(MujocoPlant, ClosedLoopNnItsmcSaturationWithFaultsAgrees) {
  const TempDir dir("mujoco_plant");
  const Compared c = run_both(make_pair(dir, "{type: nn_itsmc, options: {switching: saturation}}", true));
  report("nn_itsmc (switching: saturation), faults", c);
  EXPECT_FALSE(c.diverged);
  EXPECT_LT(c.max_q, 1e-7);
  for (std::size_t j = 0; j < c.rmse_ours.size(); ++j)
    EXPECT_LT(std::abs(c.rmse_ours[j] - c.rmse_mujoco[j]), 0.01 * c.rmse_ours[j]) << "joint " << j + 1;
}

// nn_itsmc with a command Lipschitz in the state (switching: saturation, the super-twisting term
// off: every other term, the observer, the three networks and eps_hat adapting): every fault
// type, 1e-9 rad (measured 3.4e-11).
TEST(MujocoPlant, ClosedLoopNnItsmcLipschitzWithEveryFaultAgreesTo1e9) {
  const TempDir dir("mujoco_plant");
  const Compared c =
      run_both(make_pair(dir, "{type: nn_itsmc, options: {switching: saturation, super_twisting: false}}", true));
  report("nn_itsmc (switching: saturation, super_twisting: false), faults", c);
  EXPECT_FALSE(c.diverged);
  EXPECT_LT(c.max_q, 1e-9);
}

// Our nonlinear friction (Coulomb and Stribeck, smoothed with tanh) in the module mapping: the
// MuJoCo plant evaluates it with our friction_torque() in the control callback, not mapped to
// MuJoCo's frictionloss (a hard Coulomb constraint of another shape), so the trajectories agree
// as with viscous friction alone; without it on MuJoCo's side they do not.
TEST(MujocoPlant, OurStribeckFrictionInTheMappingAgrees) {
  const TempDir dir("mujoco_plant");
  const std::string friction = "coulomb: 0.004, stribeck: 0.003, stribeck_decay: 20";
  const Compared open = run_both(make_pair(dir, "open_loop", false, 1.0, 1.0, true, false, "", friction));
  report("open loop, Coulomb + Stribeck friction", open);
  EXPECT_LT(open.max_q, 1e-9);
  const Compared closed = run_both(make_pair(dir, "{type: pd_jtf}", true, 1.0, 1.0, true, false, "", friction));
  report("pd_jtf, faults, Coulomb + Stribeck friction", closed);
  EXPECT_LT(closed.max_q, 1e-9);
  const Compared missing =
      run_both(make_pair(dir, "open_loop", false, 1.0, 1.0, true, false, "", friction, /*friction_on_mujoco=*/false));
  report("open loop, Stribeck friction on our side only (the mismatch)", missing);
  EXPECT_GT(missing.max_q, 1e-6);
}

// A sign-switching law: one ulp can flip a sign, so the trajectories part by ~1e-7 rad; the
// per-joint RMSE (what the study reports) agrees to 1 %.
TEST(MujocoPlant, SignSwitchingLawRmseAgreesToOnePercent) {
  const TempDir dir("mujoco_plant");
  const Compared c = run_both(make_pair(dir, "{type: pid_smc}", true));
  report("pid_smc, faults", c);
  EXPECT_FALSE(c.diverged);
  ASSERT_EQ(c.rmse_ours.size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    std::printf("[ MuJoCo   ] pid_smc joint %zu RMSE: ours %.6e, MuJoCo %.6e rad\n", j + 1, c.rmse_ours[j],
                c.rmse_mujoco[j]);
    EXPECT_LT(std::abs(c.rmse_ours[j] - c.rmse_mujoco[j]), 0.01 * c.rmse_ours[j]) << "joint " << j + 1;
  }
}

// The deliberate mismatch: the mapping's gear ratio 1 % off. The check above must see it.
TEST(MujocoPlant, GearRatioOffByOnePercentIsSeen) {
  const TempDir dir("mujoco_plant");
  const Compared open = run_both(make_pair(dir, "open_loop", false, 1.01));
  report("open loop, gear ratio 1 % off", open);
  EXPECT_GT(open.max_q, 1e-6);
  const Compared closed = run_both(make_pair(dir, "{type: pd_jtf}", true, 1.01));
  report("pd_jtf, gear ratio 1 % off", closed);
  EXPECT_GT(closed.max_q, 1e-9 * 100);
  const Compared lipschitz =
      run_both(make_pair(dir, "{type: nn_itsmc, options: {switching: saturation, super_twisting: false}}", true, 1.01));
  report("nn_itsmc (super_twisting: false), gear ratio 1 % off", lipschitz);
  EXPECT_GT(lipschitz.max_q, 1e-9 * 100);
}
