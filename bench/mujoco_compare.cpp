// mujoco_compare [ROBOT.yaml] [--chain N] [--growth] [--closed-loop SCENARIO.yaml] [--steps N] [--reps N]
//
// Runs the open-loop torques of tests/fixtures/open_loop_viscous.yaml through OUR plant (RK4)
// and through MuJoCo (RK4, the model exported with export_mjcf), prints the max trajectory
// difference over 0.5 s and whether it is below 1e-9 rad, then times one RK4 step of each:
// --reps repetitions of --steps steps from the same initial state, ours and MuJoCo alternating,
// steady_clock; prints the median and the spread (min..max) of each, and the median of the
// per-repetition ratio ours/MuJoCo. The torque sequence is computed before the timed loops, so
// both time only the step (plus copying the command).
//   --chain N  replaces the robot file with a generated N-module chain (bench/chain_model.hpp).
//   --closed-loop SCENARIO.yaml  times one control period of SCENARIO (sense, control, actuate,
//              record, integrate; no trajectory file; --steps periods per repetition) against
//              MuJoCo's open-loop RK4 step on ROBOT (default mrm3_viscous), alternating.
//   --growth   does the chains of 3, 7, 14, 28 and 56 modules and prints a table (markdown):
//              ours and MuJoCo with rotor_coupling false, ours with rotor_coupling true (against
//              the same MuJoCo step, which has no such coupling), and the log-log slope of our
//              cost over the last three sizes.
// Exit status: 0 when every trajectory agrees, 1 when not, 2 on bad arguments or input.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "chain_model.hpp"
#include "mrm/io/mjcf.hpp"
#include "mrm/io/robot_file.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/multibody/model.hpp"
#include "mrm/plant/plant.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/simulation/simulator.hpp"
#include "mujoco_support.hpp"

namespace {

constexpr double kDt = 1e-4;
constexpr int kCompareSteps = 5000;  // 0.5 s
constexpr double kTolerance = 1e-9;  // rad

using mrm_mujoco::MjDataPtr;
using mrm_mujoco::MjModelPtr;

MjModelPtr load_mjcf(const std::string& xml) {
  std::string error;
  MjModelPtr m = mrm_mujoco::load_mjcf(xml, error);
  if (!m) std::fprintf(stderr, "%s\n", error.c_str());
  return m;
}

struct Stats {
  double median = 0.0, min = 0.0, max = 0.0;
};
Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front(), v.back()};
}

struct Agreement {
  double max_q = 0.0, max_dq = 0.0;
  bool ours_ok = true;
  bool agree() const { return ours_ok && max_q < kTolerance; }
};

// Ours and MuJoCo side by side over 0.5 s, the command held over each step.
Agreement compare(const mrm::Model& model, const mjModel* m) {
  const int n = model.dof();
  const mrm::PlantModel pm{model, {}, {}};
  mrm::PlantData pd(pm);
  MjDataPtr d(mj_makeData(m));
  const Eigen::VectorXd q0 = mrm_bench::initial_q(n);
  mrm::PlantState x{q0, Eigen::VectorXd::Zero(n)};
  for (int i = 0; i < n; ++i) d->qpos[i] = q0[i];
  Eigen::VectorXd u(n);
  Agreement a;
  for (int k = 0; k < kCompareSteps; ++k) {
    const double t = k * kDt;
    mrm_bench::open_loop_torque(t, u);
    for (int i = 0; i < n; ++i) d->ctrl[i] = u[i];
    if (mrm::plant_step(pm, pd, x, t, kDt, u, mrm::Integrator::rk4) != mrm::PlantStatus::ok) {
      a.ours_ok = false;
      break;
    }
    mj_step(m, d.get());
    for (int i = 0; i < n; ++i) {
      const double e = std::abs(x.q[i] - d->qpos[i]);
      a.max_q = std::isnan(e) ? INFINITY : std::max(a.max_q, e);
      a.max_dq = std::max(a.max_dq, std::abs(x.dq[i] - d->qvel[i]));
    }
  }
  return a;
}

struct Timing {
  Stats ours, mujoco, ratio;     // ns per RK4 step; ratio ours/MuJoCo per repetition
  Stats coupled, coupled_ratio;  // ours with rotor_coupling true (when asked)
};

// Precomputed open-loop torques (the fixture's) and MuJoCo's RK4 step timed over them.
struct MujocoTimer {
  MujocoTimer(const mjModel* model, int n, int steps) : m(model), d(mj_makeData(model)), n(n), steps(steps) {
    useq.resize(static_cast<std::size_t>(steps) * static_cast<std::size_t>(n));
    Eigen::VectorXd u(n);
    for (int k = 0; k < steps; ++k) {
      mrm_bench::open_loop_torque(k * kDt, u);
      std::copy(u.data(), u.data() + n, useq.data() + static_cast<std::size_t>(k) * static_cast<std::size_t>(n));
    }
    q0 = mrm_bench::initial_q(n);
  }
  const double* command(int k) const { return useq.data() + static_cast<std::size_t>(k) * static_cast<std::size_t>(n); }
  // ns per mj_step, from the same initial state every time.
  double run() {
    mj_resetData(m, d.get());
    for (int i = 0; i < n; ++i) d->qpos[i] = q0[i];
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
      std::copy(command(k), command(k + 1), d->ctrl);
      mj_step(m, d.get());
    }
    const auto t1 = std::chrono::steady_clock::now();
    sink += d->qpos[0];
    return std::chrono::duration<double, std::nano>(t1 - t0).count() / steps;
  }
  const mjModel* m;
  MjDataPtr d;
  int n, steps;
  std::vector<double> useq;
  Eigen::VectorXd q0;
  double sink = 0.0;
};

// Times `steps` RK4 steps of ours (model, and model_coupled if given) and of MuJoCo, `reps`
// times, alternating.
Timing time_steps(const mrm::Model& model, const mrm::Model* model_coupled, const mjModel* m, int steps, int reps) {
  const int n = model.dof();
  MujocoTimer mujoco(m, n, steps);
  Eigen::VectorXd u(n);
  const Eigen::VectorXd dq0 = Eigen::VectorXd::Zero(n);
  double sink = 0.0;
  auto run_ours = [&](const mrm::Model& mdl) {
    const mrm::PlantModel pm{mdl, {}, {}};
    mrm::PlantData pd(pm);
    mrm::PlantState x{mujoco.q0, dq0};
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
      std::copy(mujoco.command(k), mujoco.command(k + 1), u.data());
      (void)mrm::plant_step(pm, pd, x, k * kDt, kDt, u, mrm::Integrator::rk4);
    }
    const auto t1 = std::chrono::steady_clock::now();
    sink += x.q[0];
    return std::chrono::duration<double, std::nano>(t1 - t0).count() / steps;
  };
  auto run_mujoco = [&] { return mujoco.run(); };
  std::vector<double> ours, theirs, ratio, coupled, coupled_ratio;
  for (int r = 0; r < reps; ++r) {
    ours.push_back(run_ours(model));
    theirs.push_back(run_mujoco());
    ratio.push_back(ours.back() / theirs.back());
    if (model_coupled) {
      coupled.push_back(run_ours(*model_coupled));
      coupled_ratio.push_back(coupled.back() / theirs.back());
    }
  }
  if (!std::isfinite(sink + mujoco.sink)) std::printf("(state became non-finite while timing)\n");
  Timing t{stats(ours), stats(theirs), stats(ratio), {}, {}};
  if (model_coupled) {
    t.coupled = stats(coupled);
    t.coupled_ratio = stats(coupled_ratio);
  }
  return t;
}

int usage() {
  std::fprintf(stderr,
               "usage: mujoco_compare [ROBOT.yaml] [--chain N] [--growth] [--closed-loop SCENARIO.yaml] [--steps N] "
               "[--reps N]\n");
  return 2;
}

// One control period of SCENARIO (sense, control, actuate, record, integrate; no trajectory
// file) against MuJoCo's open-loop RK4 step on the robot of the main comparison, alternating.
int closed_loop(const std::string& scenario_path, const mrm::Model& robot, const mjModel* m, int steps, int reps) {
  mrm::Scenario sc;
  try {
    sc = mrm::load_scenario_file(scenario_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mujoco_compare: %s\n", e.what());
    return 2;
  }
  sc.simulation.duration = steps * sc.simulation.control_period;
  const auto simulator = mrm::make_simulator(sc);
  mrm::Simulator& sim = *simulator;
  MujocoTimer mujoco(m, robot.dof(), steps);
  std::vector<double> ours, theirs, ratio;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const mrm::RunSummary s = sim.run(nullptr);
    const auto t1 = std::chrono::steady_clock::now();
    if (s.diverged || s.steps == 0) {
      std::fprintf(stderr, "mujoco_compare: the closed loop diverged\n");
      return 1;
    }
    ours.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(s.steps));
    theirs.push_back(mujoco.run());
    ratio.push_back(ours.back() / theirs.back());
  }
  const Stats o = stats(ours), t = stats(theirs), q = stats(ratio);
  std::printf("closed loop: %s (%s, controller %s, %d periods of %g s per repetition, no trajectory file)\n",
              scenario_path.c_str(), sc.model.name.c_str(), sc.controller.type.c_str(), steps,
              sc.simulation.control_period);
  std::printf(
      "one closed-loop period (%d reps): ours %.0f ns [%.0f..%.0f], MuJoCo open-loop RK4 step (%s) %.0f ns "
      "[%.0f..%.0f], ours/MuJoCo = %.3f [%.3f..%.3f]\n",
      reps, o.median, o.min, o.max, robot.name.c_str(), t.median, t.min, t.max, q.median, q.min, q.max);
  return 0;
}

MjModelPtr mujoco_model(const mrm::Model& model) {
  const std::string xml = mrm::export_mjcf(model, kDt, "RK4");
  if (xml.find("NOT REPRESENTED") != std::string::npos)
    std::printf(
        "note: the model has physics MuJoCo cannot represent (see the MJCF comments); a difference is expected\n");
  return load_mjcf(xml);
}

int growth(int steps, int reps) {
  const int sizes[] = {3, 7, 14, 28, 56};
  std::printf(
      "RK4 step, dt = %g s, median [min..max] of %d repetitions of %d steps (ns); ratio: median of per-repetition "
      "ratios\n\n",
      kDt, reps, steps);
  std::printf(
      "| n | ours | MuJoCo | ours/MuJoCo | ours, rotor_coupling true | coupled/MuJoCo | max abs q difference (0.5 s) "
      "|\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  bool all_agree = true;
  std::vector<double> ours_med, coupled_med;
  for (int n : sizes) {
    const mrm::Model model = mrm_bench::make_chain(n, false), coupled = mrm_bench::make_chain(n, true);
    const MjModelPtr m = mujoco_model(model);
    if (!m) return 2;
    const Agreement a = compare(model, m.get());
    all_agree = all_agree && a.agree();
    const int s = std::max(200, steps * 3 / n);  // about the same time per size
    const Timing t = time_steps(model, &coupled, m.get(), s, reps);
    ours_med.push_back(t.ours.median);
    coupled_med.push_back(t.coupled.median);
    std::printf(
        "| %d | %.0f [%.0f..%.0f] | %.0f [%.0f..%.0f] | %.2f [%.2f..%.2f] | %.0f [%.0f..%.0f] | %.2f | %.1e%s |\n", n,
        t.ours.median, t.ours.min, t.ours.max, t.mujoco.median, t.mujoco.min, t.mujoco.max, t.ratio.median, t.ratio.min,
        t.ratio.max, t.coupled.median, t.coupled.min, t.coupled.max, t.coupled_ratio.median, a.max_q,
        a.agree() ? "" : " NOT below 1e-9");
  }
  // Least-squares slope of log(cost) against log(n) over the last three sizes.
  auto slope = [&](const std::vector<double>& c) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int k = 2; k < 5; ++k) {
      const double x = std::log(sizes[k]), y = std::log(c[static_cast<std::size_t>(k)]);
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
    return (3 * sxy - sx * sy) / (3 * sxx - sx * sx);
  };
  std::printf("\nlog-log slope of our cost over n = 14, 28, 56: %.2f (rotor_coupling false), %.2f (true)\n",
              slope(ours_med), slope(coupled_med));
  return all_agree ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string robot = std::string(MRM_SOURCE_DIR) + "/tests/fixtures/robots/mrm3_viscous.yaml";
  int chain = 0, steps = 10000, reps = 21;
  bool growth_table = false;
  std::string scenario;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    auto int_value = [&](int& out) {
      if (a + 1 >= argc) return false;
      char* end = nullptr;
      const long v = std::strtol(argv[++a], &end, 10);
      if (*end != '\0' || v <= 0 || v > 100000000) return false;
      out = static_cast<int>(v);
      return true;
    };
    if (arg == "--chain") {
      if (!int_value(chain)) return usage();
    } else if (arg == "--steps") {
      if (!int_value(steps)) return usage();
    } else if (arg == "--reps") {
      if (!int_value(reps)) return usage();
    } else if (arg == "--growth") {
      growth_table = true;
    } else if (arg == "--closed-loop") {
      if (a + 1 >= argc) return usage();
      scenario = argv[++a];
    } else if (arg == "-h" || arg == "--help") {
      usage();
      return 0;
    } else if (!arg.empty() && arg[0] != '-') {
      robot = arg;
    } else {
      return usage();
    }
  }
  if (growth_table) return growth(steps, reps);

  mrm::Model model;
  try {
    model = chain > 0 ? mrm_bench::make_chain(chain) : mrm::load_robot_file(robot);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mujoco_compare: %s\n", e.what());
    return 2;
  }
  if (const std::string problem = mrm::check_model(model); !problem.empty()) {
    std::fprintf(stderr, "mujoco_compare: %s\n", problem.c_str());
    return 2;
  }
  const int n = model.dof();
  const MjModelPtr m = mujoco_model(model);
  if (!m) return 2;

  const Agreement a = compare(model, m.get());
  if (!scenario.empty()) {
    if (!a.agree()) std::printf("the open-loop trajectories do NOT agree to 1e-9 rad (%.3e rad)\n", a.max_q);
    const int st = closed_loop(scenario, model, m.get(), steps, reps);
    return st != 0 ? st : a.agree() ? 0 : 1;
  }
  std::printf("robot: %s (%d joints), RK4, dt = %g s, %d steps (%.2f s), fixture open-loop torques\n",
              chain > 0 ? model.name.c_str() : robot.c_str(), n, kDt, kCompareSteps, kCompareSteps * kDt);
  std::printf("max |q_ours - q_mujoco|   = %.3e rad   (%s 1e-9)%s\n", a.max_q, a.agree() ? "below" : "NOT below",
              a.ours_ok ? "" : "  [our plant_step failed]");
  std::printf("max |dq_ours - dq_mujoco| = %.3e rad/s\n", a.max_dq);

  const Timing t = time_steps(model, nullptr, m.get(), steps, reps);
  std::printf(
      "one RK4 step (%d x %d steps): ours %.0f ns [%.0f..%.0f], MuJoCo %.0f ns [%.0f..%.0f], "
      "ours/MuJoCo = %.3f [%.3f..%.3f]\n",
      reps, steps, t.ours.median, t.ours.min, t.ours.max, t.mujoco.median, t.mujoco.min, t.mujoco.max, t.ratio.median,
      t.ratio.min, t.ratio.max);
  return a.agree() ? 0 : 1;
}
