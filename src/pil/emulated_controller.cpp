#include "mrm/pil/emulated_controller.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace mrm::pil {

EmulatedArmController::EmulatedArmController(std::vector<std::unique_ptr<JointEmulator>> joints, double control_period,
                                             const LinkOptions& options)
    : joints_(std::move(joints)), period_(control_period), options_(options), rng_(options.seed) {
  if (options.delay_periods != 0 && options.delay_periods != 1)
    throw std::invalid_argument("EmulatedArmController: delay_periods must be 0 or 1");
  if (!(options.lost_frames >= 0.0 && options.lost_frames < 1.0))
    throw std::invalid_argument("EmulatedArmController: lost_frames must be in [0, 1)");
  const std::size_t n = joints_.size();
  computed_.assign(n, 0.0);
  applied_.assign(n, 0.0);
  pending_.assign(n, 0.0);
  last_update_.assign(n, -1);
  lost_.assign(n, 0);
  stats_.assign(n, ModuleStats{});
}

JointSignals EmulatedArmController::slice(const ArmSignals& in, int i) const noexcept {
  return joint_signals_of(in, i, computed_[static_cast<std::size_t>(i)]);
}

void EmulatedArmController::fail(int joint, double t) noexcept {
  if (!error_.empty()) return;
  try {
    error_ = fmt::format("{} (at t = {} s of the run)", joints_[static_cast<std::size_t>(joint)]->error(), t);
  } catch (...) {
  }
}

void EmulatedArmController::reset(const ArmSignals& initial) noexcept {
  k_ = 0;
  rng_.seed(options_.seed);
  std::fill(computed_.begin(), computed_.end(), 0.0);
  std::fill(applied_.begin(), applied_.end(), 0.0);
  std::fill(pending_.begin(), pending_.end(), 0.0);
  std::fill(last_update_.begin(), last_update_.end(), -1);
  for (ModuleStats& s : stats_) s = ModuleStats{};
  for (int i = 0; i < dof(); ++i)
    if (error_.empty() && !joints_[static_cast<std::size_t>(i)]->reset(slice(initial, i))) fail(i, initial.t);
}

ControlStatus EmulatedArmController::update(const ArmSignals& in, double dt, Eigen::Ref<Eigen::VectorXd> u) noexcept {
  if (!error_.empty()) return ControlStatus::failed;
  if (!(std::isfinite(dt) && dt > 0.0)) return ControlStatus::invalid_period;
  const int n = dof();
  // Every module gets its frame first, so that the processors compute at the same time.
  for (int i = 0; i < n; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    lost_[idx] = options_.lost_frames > 0.0 && uniform_(rng_) < options_.lost_frames;
    if (lost_[idx]) {
      ++stats_[idx].lost;
      continue;
    }
    // The module's own clock: the time since its last update (more than dt after lost frames).
    const double module_dt = last_update_[idx] < 0 ? dt : static_cast<double>(k_ - last_update_[idx]) * dt;
    if (!joints_[idx]->send_update(slice(in, i), module_dt)) {
      fail(i, in.t);
      return ControlStatus::failed;
    }
  }
  ControlStatus worst = ControlStatus::ok;
  for (int i = 0; i < n; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    if (!lost_[idx]) {
      UpdateReply r;
      if (!joints_[idx]->receive_update(r)) {
        fail(i, in.t);
        return ControlStatus::failed;
      }
      const auto status = static_cast<ControlStatus>(r.status);
      if (r.status == MRM_JC_OK || r.status == MRM_JC_NON_FINITE) {
        computed_[idx] = r.u;
        last_update_[idx] = k_;
        ModuleStats& s = stats_[idx];
        s.instructions_min = s.updates == 0 ? r.instructions : std::min(s.instructions_min, r.instructions);
        s.instructions_max = std::max(s.instructions_max, r.instructions);
        s.instructions_sum += r.instructions;
        ++s.updates;
      }
      if (r.status != MRM_JC_OK && worst == ControlStatus::ok)
        worst = r.status == MRM_JC_NON_FINITE || r.status == MRM_JC_INVALID_PERIOD ? status : ControlStatus::failed;
    }
    if (options_.delay_periods == 0) {
      if (!lost_[idx]) applied_[idx] = computed_[idx];
    } else {
      applied_[idx] = pending_[idx];
      if (!lost_[idx]) pending_[idx] = computed_[idx];
    }
    u[i] = applied_[idx];
  }
  if (worst == ControlStatus::failed && error_.empty()) {
    try {
      error_ = fmt::format("a module's firmware answered with an unexpected status at t = {} s", in.t);
    } catch (...) {
    }
  }
  ++k_;
  return worst;
}

void EmulatedArmController::finish() {
  for (auto& j : joints_) j->finish();
}

}  // namespace mrm::pil
