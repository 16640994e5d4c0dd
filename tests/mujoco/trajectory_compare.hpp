#pragma once
// Our plant against MuJoCo along one open-loop trajectory, shared by the MuJoCo reference tests.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "chain_model.hpp"
#include "mrm/multibody/model.hpp"
#include "mrm/plant/plant.hpp"
#include "mujoco_support.hpp"

namespace mrm_mujoco_test {

constexpr double kDt = 1e-4;
constexpr int kSteps = 5000;  // 0.5 s

using mrm_bench::open_loop_torque;  // the fixture's torques (bench/chain_model.hpp)
using mrm_mujoco::MjDataPtr;

enum class Drive { actuators, joint_force };

struct TrajectoryDiff {
  double max_q = 0.0;   // rad, max over every step and joint
  double max_dq = 0.0;  // rad/s
  double at_t = 0.0;    // s, where max_q occurred
  bool ours_ok = true;
  int mj_warnings = 0;
};

// Runs ours (plant_step) and MuJoCo (mj_step) side by side, the same motor-side command held
// over each step (evaluated at the step's start time), and compares after every step. MuJoCo's
// joint i is qpos[i] (a chain). `drive`: through its motor actuators (ctrl = u, gear = gamma), or,
// for a model without actuators (one MuJoCo read from a URDF), as the joint-side force gamma*u.
inline TrajectoryDiff compare_trajectory(const mrm::Model& model, const mjModel* m, const Eigen::VectorXd& q0,
                                         const Eigen::VectorXd& dq0, mrm::Integrator integrator, int steps = kSteps,
                                         Drive drive = Drive::actuators) {
  const int n = model.dof();
  const mrm::PlantModel pm{model, {}, {}};
  mrm::PlantData pd(pm);
  mrm::PlantState x{q0, dq0};

  MjDataPtr d(mj_makeData(m));
  for (int i = 0; i < n; ++i) {
    d->qpos[i] = q0[i];
    d->qvel[i] = dq0[i];
  }

  TrajectoryDiff r;
  Eigen::VectorXd u(n);
  for (int k = 0; k < steps; ++k) {
    const double t = k * kDt;
    open_loop_torque(t, u);
    for (int i = 0; i < n; ++i) {
      if (drive == Drive::actuators)
        d->ctrl[i] = u[i];
      else
        d->qfrc_applied[i] = model.modules[static_cast<std::size_t>(i)].gear_ratio * u[i];
    }
    if (mrm::plant_step(pm, pd, x, t, kDt, u, integrator) != mrm::PlantStatus::ok) {
      r.ours_ok = false;
      break;
    }
    mj_step(m, d.get());
    for (int i = 0; i < n; ++i) {
      const double eq = std::abs(x.q[i] - d->qpos[i]);
      if (!(eq <= r.max_q)) {  // also catches NaN
        r.max_q = std::isnan(eq) ? INFINITY : eq;
        r.at_t = t + kDt;
      }
      r.max_dq = std::max(r.max_dq, std::abs(x.dq[i] - d->qvel[i]));
    }
  }
  for (int w = 0; w < mjNWARNING; ++w) r.mj_warnings += d->warning[w].number;
  return r;
}

}  // namespace mrm_mujoco_test
