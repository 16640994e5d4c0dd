#include "mrm/simulation/simulator.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrm {
namespace {
// The first index whose value is not finite, or -1.
int first_non_finite(const Eigen::VectorXd& v) noexcept {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return static_cast<int>(i);
  return -1;
}
}  // namespace

Simulator::Simulator(const Scenario& scenario, std::unique_ptr<ArmController> controller)
    : scenario_(scenario),
      plant_{scenario.model, scenario.disturbance, scenario.faults, scenario.parameters},
      pd_(plant_),
      reference_(scenario.reference, scenario.model.dof(), scenario.parameters),
      sensors_(scenario.sensors, scenario.faults, scenario.model.dof()),
      controller_(std::move(controller)),
      n_(scenario.model.dof()),
      dt_(scenario.simulation.control_period) {
  const double periods = std::round(scenario.simulation.duration / dt_);
  if (!(periods >= 0.0 && periods <= kMaxRunSteps))
    throw std::invalid_argument("Simulator: duration / control_period must be a period count from 0 to 1e12");
  for (Eigen::VectorXd* v :
       {&u_, &u_prev_, &tau_, &tau_s_, &d_, &q_ref_, &dq_ref_, &ddq_ref_, &q_meas_, &dq_meas_, &tau_s_meas_,
        &sum_sq_error_, &sum_sq_error_after_fault_, &peak_error_after_fault_, &x_.q, &x_.dq})
    *v = Eigen::VectorXd::Zero(n_);
  saturated_count_.assign(static_cast<std::size_t>(n_), 0);
  fault_onset_ = std::numeric_limits<double>::infinity();
  for (const FaultSpec& f : scenario.faults) fault_onset_ = std::min(fault_onset_, f.at);
  recovery_.assign(static_cast<std::size_t>(n_), RecoveryClock(fault_onset_, kRecoveryThreshold));
  reference_.prepare_grid(dt_);  // the reference's sample cache, sized once
  if (scenario.plant_engine) engine_ = scenario.plant_engine->instantiate(plant_, pd_);
}

void Simulator::initial_state() {
  k_ = 0;
  t_ = 0.0;
  reference_.evaluate_at_step(0, dt_, q_ref_, dq_ref_, ddq_ref_);
  const InitialState& init = scenario_.initial_state;
  if (init.given) {
    x_.q = Eigen::Map<const Eigen::VectorXd>(init.q.data(), n_);
    x_.dq = Eigen::Map<const Eigen::VectorXd>(init.dq.data(), n_);
  } else {
    x_.q = q_ref_;  // without a reference both are zero: the arm starts at rest at q = 0
    x_.dq = dq_ref_;
  }
  if (engine_) engine_->reset(x_);
  sensors_.reset();         // the noise sequence restarts with the run (a second run() repeats the first)
  plant_reset_faults(pd_);  // stuck faults lock afresh
  u_.setZero();
  u_prev_.setZero();
  sum_sq_error_.setZero();
  sum_sq_error_after_fault_.setZero();
  peak_error_after_fault_.setZero();
  std::fill(recovery_.begin(), recovery_.end(), RecoveryClock(fault_onset_, kRecoveryThreshold));
  instants_after_fault_ = 0;
  std::fill(saturated_count_.begin(), saturated_count_.end(), 0);
}

void Simulator::sense() noexcept {
  // The torque sensors see the torque of the command held so far (u_{k-1}); the new command
  // comes after the sample. The kinematics and factorization at x_k computed here are reused by
  // the first integrator stage (PlantData keys them on (q, dq)), and actuate()'s evaluation at
  // (t_k, x_k, u_k) by its actuation: that stage costs only a solve.
  sense_plant();
  sense_rest();
}

void Simulator::sense_plant() noexcept {
  if (engine_)
    engine_->forward(t_, x_, u_prev_);  // a warning here shows again at the next integration
  else
    plant_forward(plant_, pd_, t_, x_.q, x_.dq, u_prev_);
}

void Simulator::sense_rest() noexcept {
  sense_reference();
  sense_sensors();
}

void Simulator::sense_reference() noexcept { reference_.evaluate_at_step(k_, dt_, q_ref_, dq_ref_, ddq_ref_); }

void Simulator::sense_sensors() noexcept {
  tau_s_ = pd_.tau_s;
  sensors_.measure(t_, x_.q, x_.dq, tau_s_, q_meas_, dq_meas_, tau_s_meas_);
}

ControlStatus Simulator::control() noexcept {
  const ArmSignals signals{t_, q_meas_, dq_meas_, tau_s_meas_, q_ref_, dq_ref_, ddq_ref_};
  if (k_ == 0) controller_->reset(signals);
  return controller_->update(signals, dt_, u_);
}

void Simulator::actuate() noexcept {
  plant_actuate(plant_, pd_, t_, x_.q, x_.dq, u_, /*control_instant=*/true);
  tau_ = pd_.tau;
  d_ = pd_.d;
}

void Simulator::record(RunSummary& summary) noexcept {
  // The error after the earliest fault's onset is q - q_ref also without a reference (q_ref = 0).
  const bool after_fault = t_ >= fault_onset_;
  instants_after_fault_ += after_fault;
  for (int i = 0; i < n_; ++i) {
    if (after_fault) {
      const double e = x_.q[i] - q_ref_[i];
      sum_sq_error_after_fault_[i] += e * e;
      peak_error_after_fault_[i] = std::max(peak_error_after_fault_[i], std::abs(e));
      recovery_[static_cast<std::size_t>(i)].add(t_, std::abs(e));
    }
    JointStats& js = summary.joints[static_cast<std::size_t>(i)];
    if (reference_.given()) {
      const double e = x_.q[i] - q_ref_[i];
      sum_sq_error_[i] += e * e;
      js.max_abs_error = std::max(js.max_abs_error, std::abs(e));
    }
    js.max_abs_tau = std::max(js.max_abs_tau, std::abs(tau_[i]));
    if (pd_.tau_sat[i] != u_[i]) ++saturated_count_[static_cast<std::size_t>(i)];
    if (k_ > 0) js.u_total_variation += std::abs(u_[i] - u_prev_[i]);
  }
}

PlantStatus Simulator::integrate() noexcept {
  // Substep s spans [t_k + s h, t_k + (s + 1) h], the last one ending exactly at t_{k+1} =
  // (k + 1) dt: its length is the difference of its two ends (exact, by Sterbenz's lemma, as the
  // ends are within a factor of two), so the last RK4 stage's time t + h is bitwise t_{k+1}, the
  // next sensor sample's time, and an expression of t alone evaluated there is reused.
  const int substeps = scenario_.simulation.substeps;
  double t_begin = t_;
  for (int s = 0; s < substeps; ++s) {
    const double t_end = substep_end(s);
    const PlantStatus st =
        engine_ ? engine_->step(x_, t_begin, t_end - t_begin, u_)
                : plant_step(plant_, pd_, x_, t_begin, t_end - t_begin, u_, scenario_.simulation.integrator);
    if (st != PlantStatus::ok) return st;
    t_begin = t_end;
  }
  return PlantStatus::ok;
}

double Simulator::substep_end(int s) const noexcept {
  const int substeps = scenario_.simulation.substeps;
  const double h = dt_ / substeps;
  const double t_next = static_cast<double>(k_ + 1) * dt_;
  return s + 1 == substeps ? t_next : t_ + (s + 1) * h;
}

void Simulator::reset() noexcept {
  initial_state();
  sense();
}

PlantStatus Simulator::step(const Eigen::Ref<const Eigen::VectorXd>& u) noexcept {
  u_ = u;
  actuate();
  const PlantStatus ps = integrate();
  if (ps != PlantStatus::ok) return ps;
  u_prev_ = u_;
  ++k_;
  t_ = static_cast<double>(k_) * dt_;
  sense();
  return PlantStatus::ok;
}

RunSummary Simulator::run(TrajectorySink* sink) {
  RunState rs;
  run_begin(rs, sink);
  for (;;) {
    sense_plant();
    sense_reference();
    if (!run_control(rs)) break;
    if (!run_after_integrate(rs, integrate())) break;
  }
  return run_end(rs);
}

void Simulator::run_begin(RunState& rs, TrajectorySink* sink) {
  RunSummary& summary = rs.summary;
  summary.has_reference = reference_.given();
  summary.joints.assign(static_cast<std::size_t>(n_), JointStats{});
  rs.periods = std::lround(scenario_.simulation.duration / dt_);
  rs.sink = sink;
  initial_state();
  rs.wall_start = std::chrono::steady_clock::now();  // the loop and the trajectory output
  if (sink) sink->begin(*this);
  rs.instants = 0;
  k_ = 0;
  t_ = 0.0;
}

namespace {
// A scenario input that went non-finite stops the run as its own cause, at its own time,
// before the controller is handed it (it would otherwise be blamed for the NaN it gets).
void input_failure(RunSummary& summary, DivergenceCause cause, double at, int joint) noexcept {
  summary.diverged = true;
  summary.diverged_at = at;
  summary.diverged_cause = cause;
  summary.diverged_joint = joint;
}
}  // namespace

bool Simulator::run_control(RunState& rs) noexcept {
  RunSummary& summary = rs.summary;
  sense_sensors();
  if (!q_ref_.allFinite() || !dq_ref_.allFinite() || !ddq_ref_.allFinite()) {
    int joint = 0;
    const double at = reference_.non_finite_time(t_, joint);
    input_failure(summary, DivergenceCause::reference_non_finite, at, joint);
    return false;
  }
  if (const int j = first_non_finite(pd_.d); j >= 0) {
    input_failure(summary, DivergenceCause::disturbance_non_finite, pd_.d_time, j);
    return false;
  }
  const ControlStatus cs = control();
  actuate();
  record(summary);
  ++rs.instants;
  if (rs.sink && k_ % scenario_.output.every == 0) rs.sink->row(*this);
  if (cs == ControlStatus::non_finite || cs == ControlStatus::failed) {
    summary.diverged = true;
    summary.diverged_at = t_;
    summary.diverged_cause =
        cs == ControlStatus::non_finite ? DivergenceCause::controller_non_finite : DivergenceCause::controller_failed;
    return false;
  }
  if (k_ == rs.periods) return false;
  for (int i = 0; i < n_; ++i)  // u_k is held over [t_k, t_k+1]
    summary.joints[static_cast<std::size_t>(i)].control_effort += control_effort_step(u_[i], dt_);
  return true;
}

bool Simulator::run_after_integrate(RunState& rs, PlantStatus ps) noexcept {
  RunSummary& summary = rs.summary;
  u_prev_ = u_;
  summary.steps = k_ + 1;
  const bool too_fast = x_.dq.cwiseAbs().maxCoeff() > scenario_.simulation.max_speed;
  if (const int j = ps == PlantStatus::non_finite ? first_non_finite(pd_.d) : -1; j >= 0) {
    input_failure(summary, DivergenceCause::disturbance_non_finite, pd_.d_time, j);
    return false;
  }
  if (ps != PlantStatus::ok || too_fast || !x_.q.allFinite()) {
    summary.diverged = true;
    summary.diverged_at = static_cast<double>(k_ + 1) * dt_;
    summary.diverged_cause = ps == PlantStatus::non_finite       ? DivergenceCause::plant_non_finite
                             : ps == PlantStatus::singular       ? DivergenceCause::plant_singular
                             : ps == PlantStatus::engine_warning ? DivergenceCause::plant_engine_warning
                                                                 : DivergenceCause::speed_limit;
    return false;
  }
  ++k_;
  t_ = static_cast<double>(k_) * dt_;
  return true;
}

RunSummary Simulator::run_end(RunState& rs) {
  RunSummary& summary = rs.summary;
  TrajectorySink* sink = rs.sink;
  const long instants = rs.instants;
  const auto wall_start = rs.wall_start;
  if (sink) sink->end(*this);  // a sink may finish its output here (CsvTrajectoryWriter's formatter)
  summary.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  summary.duration = static_cast<double>(summary.steps) * dt_;
  for (int i = 0; i < n_; ++i) {
    JointStats& js = summary.joints[static_cast<std::size_t>(i)];
    js.rmse = reference_.given() ? std::sqrt(sum_sq_error_[i] / static_cast<double>(instants)) : 0.0;
    js.saturated_fraction =
        static_cast<double>(saturated_count_[static_cast<std::size_t>(i)]) / static_cast<double>(instants);
    if (std::isfinite(fault_onset_)) {
      js.rmse_after_fault = instants_after_fault_ == 0
                                ? std::numeric_limits<double>::quiet_NaN()
                                : std::sqrt(sum_sq_error_after_fault_[i] / static_cast<double>(instants_after_fault_));
      js.peak_error_after_fault =
          instants_after_fault_ == 0 ? std::numeric_limits<double>::quiet_NaN() : peak_error_after_fault_[i];
      js.recovery_time = recovery_[static_cast<std::size_t>(i)].result();
    }
  }
  double sum_sq = 0.0;
  for (const JointStats& js : summary.joints) sum_sq += js.rmse * js.rmse;
  summary.rmse_total = std::sqrt(sum_sq);
  return std::move(summary);
}

}  // namespace mrm
