#pragma once
// What the modules' sensors report: encoder position (optionally quantized), velocity and the
// joint torque sensor (joint side), each optionally with seeded Gaussian noise, then the
// scenario's sensor faults (plant/faults.hpp: bias, drift, gain, noise, dropout, quantization).
// Off by default. The controller gets these readings; the plant and the metrics the true values.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <vector>

#include "mrm/plant/faults.hpp"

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
  // The sensor faults among `faults` (the others are the plant's) act on the readings.
  Sensors(const SensorSpec& spec, const std::vector<FaultSpec>& faults, int n);
  explicit Sensors(const SensorSpec& spec, int n = 0) : Sensors(spec, {}, n) {}
  // Writes the readings at time t (the sample instant); allocates nothing.
  void measure(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& tau_s,
               Eigen::VectorXd& q_meas, Eigen::VectorXd& dq_meas, Eigen::VectorXd& tau_s_meas) noexcept;
  // Restarts the noise sequences from the seed and releases the dropouts' holds (as freshly
  // constructed).
  void reset() noexcept;

 private:
  // One sensor fault as the sense stage applies it.
  struct Fault {
    FaultSpec spec;
    std::uint64_t seed = 0;  // its noise stream's (sensor_noise)
    std::mt19937_64 rng;
    std::normal_distribution<double> normal{0.0, 1.0};
    bool held = false;  // sensor_dropout: the reading is held
    double held_value = 0.0;
  };
  double noisy(double value, double stddev) noexcept;
  void apply_faults(double t, Eigen::VectorXd& q_meas, Eigen::VectorXd& dq_meas, Eigen::VectorXd& tau_s_meas) noexcept;
  SensorSpec spec_;
  double encoder_step_ = 0.0;  // rad per count, 0 = no quantization
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<Fault> faults_;
};

}  // namespace mrm
