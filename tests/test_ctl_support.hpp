#pragma once
// Helpers for the controller tests (tests/test_ctl_*.cpp): small models, a controller spec
// builder, and a single-joint closed loop with joint torque feedback simulated independently of
// the project's plant:
//   motor: I_m gamma q_dd = sat(u) - f(dq) - tau_s/gamma + I_m gamma d(t)   (d: rad/s^2)
//   link:  tau_s = J q_dd + G(q),   G(q) = -m g l cos(q)   (horizontal axis y, COM at (l, 0, 0))
// i.e. q_dd = B (u - f - tau_s/gamma) + d, with the torque sensor modelled.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/multibody/model.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm::ctl_test {

// mrm3-like arm built in code (no file needed).
inline Model three_joint_arm(bool rotor_coupling = false) {
  Model m;
  m.name = "ctl_test_arm";
  m.rotor_coupling = rotor_coupling;
  auto add = [&](Eigen::Vector3d axis, Eigen::Vector3d origin, double mass, Eigen::Vector3d com, Eigen::Vector3d I) {
    JointModule j;
    j.name = "j" + std::to_string(m.modules.size() + 1);
    j.axis = axis;
    j.origin = origin;
    j.mass = mass;
    j.com = com;
    j.inertia = I.asDiagonal();
    j.rotor_inertia = 3.45e-5;
    j.gear_ratio = 101.0;
    j.rated_torque_min = -0.5;
    j.rated_torque_max = 0.5;
    j.friction.viscous = 2.0e-4;
    m.modules.push_back(j);
  };
  add({0, 0, 1}, {0, 0, 0}, 1.6, {0, 0, 0.06}, {0.0035, 0.0035, 0.0020});
  add({0, 1, 0}, {0, 0, 0.12}, 1.2, {0.15, 0, 0}, {0.0006, 0.0095, 0.0095});
  add({0, 1, 0}, {0.30, 0, 0}, 0.8, {0.125, 0, 0}, {0.0003, 0.0045, 0.0045});
  return m;
}

// One module rotating about the horizontal y axis, COM at (l, 0, 0).
struct SingleJoint {
  double rotor_inertia = 3.45e-5;  // kg m^2
  double gear_ratio = 101.0;
  double mass = 1.2;           // kg
  double com = 0.15;           // m, l
  double inertia_yy = 0.0095;  // kg m^2 about the COM
  double viscous = 2.0e-4;     // N m s/rad, motor side
  double limit = 0.5;          // N m, motor side (true saturation)
  double g = 9.81;

  double link_inertia() const { return inertia_yy + mass * com * com; }
  double gravity_torque(double q) const { return -mass * g * com * std::cos(q); }

  Model model() const {
    Model m;
    m.name = "single_joint";
    m.rotor_coupling = false;
    JointModule j;
    j.name = "j1";
    j.axis = Eigen::Vector3d::UnitY();
    j.mass = mass;
    j.com = Eigen::Vector3d(com, 0, 0);
    j.inertia = Eigen::Vector3d(0.0006, inertia_yy, inertia_yy).asDiagonal();
    j.rotor_inertia = rotor_inertia;
    j.gear_ratio = gear_ratio;
    j.rated_torque_min = -limit;
    j.rated_torque_max = limit;
    j.friction.viscous = viscous;
    m.modules.push_back(j);
    return m;
  }

  // q_dd for applied command u (saturated here) and acceleration disturbance d.
  double acceleration(double q, double dq, double u, double d) const {
    const double tau = std::clamp(u, -limit, limit);
    const double B = 1.0 / (rotor_inertia * gear_ratio);
    return (tau - viscous * dq - gravity_torque(q) / gear_ratio + d / B) / (1.0 / B + link_inertia() / gear_ratio);
  }
  double sensor_torque(double q, double dq, double u, double d) const {
    return link_inertia() * acceleration(q, dq, u, d) + gravity_torque(q);
  }
};

// The paper's reference for joint 1 (Eq. 33) and its derivatives.
struct PaperReference {
  double q(double t) const { return 0.6 * std::sin(1.5 * t) + 0.5 * std::sin(0.5 * t); }
  double dq(double t) const { return 0.9 * std::cos(1.5 * t) + 0.25 * std::cos(0.5 * t); }
  double ddq(double t) const { return -1.35 * std::sin(1.5 * t) - 0.125 * std::sin(0.5 * t); }
};

inline ControllerSpec spec_of(const std::string& type) {
  ControllerSpec s;
  s.type = type;
  s.where = {"test.yaml", 3, "controller.type"};
  return s;
}
inline void add_gain(ControllerSpec& s, const std::string& name, std::vector<double> values, int line = 10) {
  s.gains.push_back({name, std::move(values), {"test.yaml", line, "controller.gains." + name}});
}
inline void add_option(ControllerSpec& s, const std::string& name, const std::string& value, int line = 20) {
  s.options.push_back({name, value, {"test.yaml", line, "controller.options." + name}});
}

struct TrackingResult {
  bool finite = true;
  bool status_ok = true;
  double max_error_after_settle = 0.0;    // rad
  double rms_error_after_settle = 0.0;    // rad
  double max_abs_u = 0.0;                 // N m
  double u_total_variation = 0.0;         // N m
  std::vector<double> t, e, u;            // sampled every `record_every` periods
  std::vector<std::vector<double>> diag;  // per record: the controller's diagnostics for joint 0
};

// Runs `controller` (1 joint) on `plant` with zero-order hold at period dt, RK4 with `substeps`
// per period; the torque sensor is read at t_k with the command still held from t_{k-1}.
inline TrackingResult run_single_joint(ArmController& controller, const SingleJoint& plant,
                                       const std::function<double(double)>& disturbance, double duration,
                                       double dt = 1e-4, double settle = 2.0, double q0 = 0.0, double dq0 = 0.0,
                                       int record_every = 100, int substeps = 2) {
  PaperReference ref;
  TrackingResult r;
  Eigen::VectorXd q(1), dq(1), tau_s(1), qr(1), dqr(1), ddqr(1), u(1);
  q[0] = q0;
  dq[0] = dq0;
  double u_held = 0.0, u_last = 0.0, sum_sq = 0.0;
  long n_settled = 0;
  const long steps = static_cast<long>(std::llround(duration / dt));
  for (long k = 0; k <= steps; ++k) {
    const double t = k * dt;
    tau_s[0] = plant.sensor_torque(q[0], dq[0], u_held, disturbance(t));
    qr[0] = ref.q(t);
    dqr[0] = ref.dq(t);
    ddqr[0] = ref.ddq(t);
    ArmSignals sig{t, q, dq, tau_s, qr, dqr, ddqr};
    if (k == 0) controller.reset(sig);
    const ControlStatus st = controller.update(sig, dt, u);
    if (st != ControlStatus::ok) r.status_ok = false;
    u_held = u[0];
    const double e = q[0] - qr[0];
    if (!std::isfinite(e) || !std::isfinite(u_held)) {
      r.finite = false;
      return r;
    }
    if (t >= settle) {
      r.max_error_after_settle = std::max(r.max_error_after_settle, std::abs(e));
      sum_sq += e * e;
      ++n_settled;
    }
    r.max_abs_u = std::max(r.max_abs_u, std::abs(u_held));
    if (k > 0) r.u_total_variation += std::abs(u_held - u_last);
    u_last = u_held;
    if (k % record_every == 0) {
      r.t.push_back(t);
      r.e.push_back(e);
      r.u.push_back(u_held);
      std::vector<double> d;
      for (std::size_t j = 0; j < controller.diagnostic_names().size(); ++j)
        d.push_back(controller.diagnostic(static_cast<int>(j), 0));
      r.diag.push_back(d);
    }
    // RK4 over [t, t + dt] with u held.
    const double h = dt / substeps;
    for (int sstep = 0; sstep < substeps; ++sstep) {
      const double ts = t + sstep * h;
      auto f = [&](double tt, double qq, double vv) { return plant.acceleration(qq, vv, u_held, disturbance(tt)); };
      const double x = q[0], v = dq[0];
      const double k1q = v, k1v = f(ts, x, v);
      const double k2q = v + 0.5 * h * k1v, k2v = f(ts + 0.5 * h, x + 0.5 * h * k1q, k2q);
      const double k3q = v + 0.5 * h * k2v, k3v = f(ts + 0.5 * h, x + 0.5 * h * k2q, k3q);
      const double k4q = v + h * k3v, k4v = f(ts + h, x + h * k3q, k4q);
      q[0] = x + h / 6.0 * (k1q + 2 * k2q + 2 * k3q + k4q);
      dq[0] = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
  r.rms_error_after_settle = n_settled ? std::sqrt(sum_sq / static_cast<double>(n_settled)) : 0.0;
  return r;
}

inline int diagnostic_index(const ArmController& c, const std::string& name) {
  const auto names = c.diagnostic_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace mrm::ctl_test
