#include "mrm/simulation/sensors.hpp"

#include <cmath>
#include <variant>

namespace mrm {

namespace {
// SplitMix64's finalizer: well-spread seeds for the sensor faults' noise streams.
std::uint64_t mix(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31U);
}

SensedSignal signal_of(const FaultKind& k) noexcept {
  return std::visit(
      [](const auto& f) {
        if constexpr (requires { f.signal; })
          return f.signal;
        else
          return SensedSignal::q;
      },
      k);
}
}  // namespace

Sensors::Sensors(const SensorSpec& spec, const std::vector<FaultSpec>& faults, int /*n*/)
    : spec_(spec), rng_(spec.seed) {
  if (spec.encoder_counts_per_rev > 0) encoder_step_ = 2.0 * M_PI / static_cast<double>(spec.encoder_counts_per_rev);
  for (std::size_t k = 0; k < faults.size(); ++k) {
    if (!is_sensor_fault(faults[k].kind)) continue;
    Fault f;
    f.spec = faults[k];
    // Stream k of the scenario's seed: its own draws, whatever other noise the scenario has.
    f.seed = mix(spec.seed + 0x9e3779b97f4a7c15ULL * (k + 1));
    f.rng.seed(f.seed);
    faults_.push_back(std::move(f));
  }
}

void Sensors::reset() noexcept {
  rng_.seed(spec_.seed);
  normal_.reset();
  for (Fault& f : faults_) {
    f.rng.seed(f.seed);
    f.normal.reset();
    f.held = false;
    f.held_value = 0.0;
  }
}

double Sensors::noisy(double value, double stddev) noexcept {
  return stddev > 0.0 ? value + stddev * normal_(rng_) : value;
}

void Sensors::apply_faults(double t, Eigen::VectorXd& q_meas, Eigen::VectorXd& dq_meas,
                           Eigen::VectorXd& tau_s_meas) noexcept {
  for (Fault& f : faults_) {
    const FaultSpec& s = f.spec;
    if (!fault_active(s, t)) continue;
    const SensedSignal sig = signal_of(s.kind);
    Eigen::VectorXd& reading = sig == SensedSignal::q ? q_meas : sig == SensedSignal::dq ? dq_meas : tau_s_meas;
    double& r = reading[s.joint];
    if (const auto* b = std::get_if<SensorBias>(&s.kind)) {
      r += b->value;
    } else if (const auto* d = std::get_if<SensorDrift>(&s.kind)) {
      r += d->rate * (t - s.at);
    } else if (const auto* g = std::get_if<SensorGain>(&s.kind)) {
      r *= g->gain;
    } else if (const auto* nz = std::get_if<SensorNoise>(&s.kind)) {
      r += nz->std * f.normal(f.rng);
    } else if (std::holds_alternative<SensorDropout>(s.kind)) {
      if (!f.held) {
        f.held = true;
        f.held_value = r;
      }
      r = f.held_value;
    } else if (const auto* qz = std::get_if<SensorQuantization>(&s.kind)) {
      r = qz->step * std::round(r / qz->step);
    }
  }
}

void Sensors::measure(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& tau_s,
                      Eigen::VectorXd& q_meas, Eigen::VectorXd& dq_meas, Eigen::VectorXd& tau_s_meas) noexcept {
  if (spec_.q_noise_std <= 0.0 && spec_.dq_noise_std <= 0.0 && spec_.tau_s_noise_std <= 0.0 && encoder_step_ <= 0.0) {
    q_meas = q;  // ideal sensors
    dq_meas = dq;
    tau_s_meas = tau_s;
  } else {
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      double qi = noisy(q[i], spec_.q_noise_std);
      if (encoder_step_ > 0.0) qi = std::round(qi / encoder_step_) * encoder_step_;
      q_meas[i] = qi;
      dq_meas[i] = noisy(dq[i], spec_.dq_noise_std);
      tau_s_meas[i] = noisy(tau_s[i], spec_.tau_s_noise_std);
    }
  }
  if (!faults_.empty()) apply_faults(t, q_meas, dq_meas, tau_s_meas);
}

}  // namespace mrm
