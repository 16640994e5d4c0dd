// mujoco_compare [ROBOT.yaml] [--chain N] [--steps N] [--reps N]
//
// Runs the open-loop torques of tests/fixtures/open_loop_viscous.yaml through OUR plant (RK4)
// and through MuJoCo (RK4, the model exported with export_mjcf), prints the max trajectory
// difference over 0.5 s and whether it is below 1e-9 rad, then times one RK4 step of each
// (median over --reps repetitions of --steps steps, steady_clock) and prints both and the ratio.
// --chain N replaces the robot file with a generated N-module chain (axes z,y,y,z,y,y,...,
// origins 0.1 m along the previous link, masses decreasing), to measure growth with N.
// Exit status: 0 when the trajectories agree, 1 when not, 2 on bad arguments or input.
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

#include "mrm/io/robot_file.hpp"
#include "mrm/mjcf.hpp"
#include "mrm/model.hpp"
#include "mrm/plant.hpp"

namespace {

constexpr double kDt = 1e-4;
constexpr int kCompareSteps = 5000;  // 0.5 s
constexpr double kTolerance = 1e-9;  // rad

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

MjModelPtr load_mjcf(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "mrm_model.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) return nullptr;
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) std::fprintf(stderr, "mj_loadXML: %s\n", error);
  return MjModelPtr(m);
}

// An N-module chain: axes z,y,y,z,y,y,...; a z-module's link extends along z, a y-module's
// along x; each origin is 0.1 m along the previous link; masses decrease geometrically. Each
// link is a slender rod (length 0.1 m, radius 0.03 m) about its COM at mid-length.
mrm::Model make_chain(int n) {
  mrm::Model model;
  model.name = "chain" + std::to_string(n);
  model.gravity = Eigen::Vector3d(0, 0, -9.81);
  model.rotor_coupling = false;
  const double L = 0.1, r = 0.03;
  Eigen::Vector3d prev_dir = Eigen::Vector3d::UnitZ();
  for (int i = 0; i < n; ++i) {
    mrm::JointModule m;
    m.name = "j" + std::to_string(i + 1);
    const bool z_axis = (i % 3 == 0);
    m.axis = z_axis ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d dir = z_axis ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    m.origin = i == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(L * prev_dir);
    m.mass = 1.6 * std::pow(0.95, i);
    m.com = 0.5 * L * dir;
    const double along = 0.5 * m.mass * r * r, across = m.mass * (3 * r * r + L * L) / 12.0;
    m.inertia = Eigen::Matrix3d::Identity() * across;
    const int k = z_axis ? 2 : 0;
    m.inertia(k, k) = along;
    m.rotor_inertia = 3.45e-5;
    m.gear_ratio = 101;
    m.rated_torque_min = -0.5;
    m.rated_torque_max = 0.5;
    m.friction.viscous = 2.0e-4;
    model.modules.push_back(m);
    prev_dir = dir;
  }
  return model;
}

// The fixture's open-loop torques (motor side, N m); further joints get a similar pattern.
void open_loop_torque(double t, Eigen::VectorXd& u) {
  for (int i = 0; i < u.size(); ++i) {
    switch (i) {
      case 0: u[i] = 0.05 * std::sin(3 * t); break;
      case 1: u[i] = 0.08 * std::sin(2 * t + 1.5708); break;
      case 2: u[i] = 0.03 * std::sin(5 * t + 0.5); break;
      default: u[i] = 0.02 * std::sin((1 + i % 4) * t + 0.3 * i);
    }
  }
}

Eigen::VectorXd initial_q(int n) {
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = (i == 0 ? 0.1 : i == 1 ? -0.2 : i == 2 ? 0.3 : 0.1 * std::sin(i));
  return q;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int usage() {
  std::fprintf(stderr, "usage: mujoco_compare [ROBOT.yaml] [--chain N] [--steps N] [--reps N]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string robot = std::string(MRM_SOURCE_DIR) + "/tests/fixtures/robots/mrm3_viscous.yaml";
  int chain = 0, steps = 10000, reps = 21;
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
    } else if (arg == "-h" || arg == "--help") {
      usage();
      return 0;
    } else if (!arg.empty() && arg[0] != '-') {
      robot = arg;
    } else {
      return usage();
    }
  }

  mrm::Model model;
  try {
    model = chain > 0 ? make_chain(chain) : mrm::load_robot_file(robot);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mujoco_compare: %s\n", e.what());
    return 2;
  }
  if (const std::string problem = mrm::check_model(model); !problem.empty()) {
    std::fprintf(stderr, "mujoco_compare: %s\n", problem.c_str());
    return 2;
  }
  const int n = model.dof();
  const std::string xml = mrm::export_mjcf(model, kDt, "RK4");
  if (xml.find("NOT REPRESENTED") != std::string::npos)
    std::printf("note: the model has physics MuJoCo cannot represent (see the MJCF comments); a difference is expected\n");
  const MjModelPtr m = load_mjcf(xml);
  if (!m) return 2;

  const mrm::PlantModel pm{model, {}, {}};
  mrm::PlantData pd(pm);
  MjDataPtr d(mj_makeData(m.get()));
  const Eigen::VectorXd q0 = initial_q(n), dq0 = Eigen::VectorXd::Zero(n);
  Eigen::VectorXd u(n);

  // 1. Agreement over 0.5 s.
  mrm::PlantState x{q0, dq0};
  for (int i = 0; i < n; ++i) {
    d->qpos[i] = q0[i];
    d->qvel[i] = 0.0;
  }
  double max_dq = 0.0, max_q = 0.0;
  bool ours_ok = true;
  for (int k = 0; k < kCompareSteps; ++k) {
    const double t = k * kDt;
    open_loop_torque(t, u);
    for (int i = 0; i < n; ++i) d->ctrl[i] = u[i];
    if (mrm::plant_step(pm, pd, x, t, kDt, u, mrm::Integrator::rk4) != mrm::PlantStatus::ok) {
      ours_ok = false;
      break;
    }
    mj_step(m.get(), d.get());
    for (int i = 0; i < n; ++i) {
      const double e = std::abs(x.q[i] - d->qpos[i]);
      max_q = std::isnan(e) ? INFINITY : std::max(max_q, e);
      max_dq = std::max(max_dq, std::abs(x.dq[i] - d->qvel[i]));
    }
  }
  const bool agree = ours_ok && max_q < kTolerance;
  std::printf("robot: %s (%d joints), RK4, dt = %g s, %d steps (%.2f s), fixture open-loop torques\n",
              chain > 0 ? model.name.c_str() : robot.c_str(), n, kDt, kCompareSteps, kCompareSteps * kDt);
  std::printf("max |q_ours - q_mujoco|   = %.3e rad   (%s 1e-9)%s\n", max_q, agree ? "below" : "NOT below",
              ours_ok ? "" : "  [our plant_step failed]");
  std::printf("max |dq_ours - dq_mujoco| = %.3e rad/s\n", max_dq);

  // 2. Timing: median over reps of `steps` steps from the same initial state.
  std::vector<double> ours_ns, mj_ns;
  double sink = 0.0;
  for (int r = 0; r < reps; ++r) {
    x = mrm::PlantState{q0, dq0};
    auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
      const double t = k * kDt;
      open_loop_torque(t, u);
      (void)mrm::plant_step(pm, pd, x, t, kDt, u, mrm::Integrator::rk4);
    }
    auto t1 = std::chrono::steady_clock::now();
    ours_ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / steps);
    sink += x.q[0];

    mj_resetData(m.get(), d.get());
    for (int i = 0; i < n; ++i) d->qpos[i] = q0[i];
    t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < steps; ++k) {
      open_loop_torque(k * kDt, u);
      for (int i = 0; i < n; ++i) d->ctrl[i] = u[i];
      mj_step(m.get(), d.get());
    }
    t1 = std::chrono::steady_clock::now();
    mj_ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / steps);
    sink += d->qpos[0];
  }
  const double ours = median(ours_ns), theirs = median(mj_ns);
  std::printf("one RK4 step (median of %d x %d steps): ours %.0f ns, MuJoCo %.0f ns, ours/MuJoCo = %.2f\n", reps,
              steps, ours, theirs, ours / theirs);
  if (!std::isfinite(sink)) std::printf("(state became non-finite while timing)\n");
  return agree ? 0 : 1;
}
