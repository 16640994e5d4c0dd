#include "mrm/simulation/sensors.hpp"

#include <cmath>

namespace mrm {

Sensors::Sensors(const SensorSpec& spec, int /*n*/) : spec_(spec), rng_(spec.seed) {
  if (spec.encoder_counts_per_rev > 0) encoder_step_ = 2.0 * M_PI / static_cast<double>(spec.encoder_counts_per_rev);
}

void Sensors::reset() noexcept {
  rng_.seed(spec_.seed);
  normal_.reset();
}

double Sensors::noisy(double value, double stddev) noexcept {
  return stddev > 0.0 ? value + stddev * normal_(rng_) : value;
}

void Sensors::measure(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& tau_s,
                      Eigen::VectorXd& q_meas, Eigen::VectorXd& dq_meas, Eigen::VectorXd& tau_s_meas) noexcept {
  if (spec_.q_noise_std <= 0.0 && spec_.dq_noise_std <= 0.0 && spec_.tau_s_noise_std <= 0.0 && encoder_step_ <= 0.0) {
    q_meas = q;  // ideal sensors
    dq_meas = dq;
    tau_s_meas = tau_s;
    return;
  }
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    double qi = noisy(q[i], spec_.q_noise_std);
    if (encoder_step_ > 0.0) qi = std::round(qi / encoder_step_) * encoder_step_;
    q_meas[i] = qi;
    dq_meas[i] = noisy(dq[i], spec_.dq_noise_std);
    tau_s_meas[i] = noisy(tau_s[i], spec_.tau_s_noise_std);
  }
}

}  // namespace mrm
