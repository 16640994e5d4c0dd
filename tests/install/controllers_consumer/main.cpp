// One joint module's loop with the paper's controller, built against mrm::controllers alone:
// 1 s at 10 kHz on a stand-in joint; prints the final tracking error (rad).
#include <cmath>
#include <cstdio>

#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pid_smc.hpp"
#ifdef MRM_DELIBERATE_VIOLATION
#include "mrm/simulation/scenario.hpp"  // a header above the controllers: install_check.sh must see it
#endif

int main() {
  mrm::NnItsmcGains gains = mrm::NnItsmcGains::paper();
  if (mrm::GainProblem p = gains.validate()) {
    std::fprintf(stderr, "gain %s: %s\n", p.gain.c_str(), p.expected.c_str());
    return 2;
  }
  mrm::NnItsmcOptions options;
  options.switching = mrm::Switching::saturation;
  mrm::NnItsmcJointController controller(gains, options);
  mrm::PidSmcJointController baseline(mrm::PidSmcGains::paper(), mrm::Switching::saturation);
  const double J = 0.05, I_m = gains.rotor_inertia, gamma = gains.gear_ratio, dt = 1e-4;
  double q = 0.0, dq = 0.0, tau_s = 0.0, u = 0.0, u_baseline = 0.0;
  mrm::JointSignals s;
  controller.reset(s);
  baseline.reset(s);
  for (int k = 0; k < 10000; ++k) {
    s.t = k * dt;
    s.q = q;
    s.dq = dq;
    s.tau_s = tau_s;
    s.q_ref = 0.5 * std::sin(s.t);
    s.dq_ref = 0.5 * std::cos(s.t);
    s.ddq_ref = -0.5 * std::sin(s.t);
    s.u_prev = u;
    if (controller.update(s, dt, u) != mrm::ControlStatus::ok) return 1;
    if (baseline.update(s, dt, u_baseline) != mrm::ControlStatus::ok) return 1;
    const double ddq = gamma * u / (J + I_m * gamma * gamma);  // motor-side u, N m
    tau_s = J * ddq;                                           // joint side, N m
    dq += dt * ddq;
    q += dt * dq;
  }
  std::printf("%.3e\n", std::fabs(q - 0.5 * std::sin(1.0)));
  return 0;
}
