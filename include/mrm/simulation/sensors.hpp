#pragma once
// What the modules' sensors report: encoder position (optionally quantized), velocity and the
// joint torque sensor (joint side), each optionally with seeded Gaussian noise. Off by default.
#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace mrm {

// Sensor noise and quantization (docs/file_formats.md, sensors); all off by default.
struct SensorSpec {
  double q_noise_std = 0.0;      // rad
  double dq_noise_std = 0.0;     // rad/s
  double tau_s_noise_std = 0.0;  // N m, joint side
  std::uint64_t seed = 0;
  long encoder_counts_per_rev = 0;  // joint-side counts per revolution; 0 = no quantization
};

class Sensors {
 public:
  Sensors(const SensorSpec& spec, int n);
  // Writes the measured values; allocates nothing.
  void measure(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& tau_s,
               Eigen::VectorXd& q_meas, Eigen::VectorXd& dq_meas, Eigen::VectorXd& tau_s_meas) noexcept;
  // Restarts the noise sequence from the seed (as freshly constructed).
  void reset() noexcept;

 private:
  double noisy(double value, double stddev) noexcept;
  SensorSpec spec_;
  double encoder_step_ = 0.0;  // rad per count, 0 = no quantization
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace mrm
