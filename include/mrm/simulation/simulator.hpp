#pragma once
// The closed-loop simulator: a fixed-step loop over control periods, each run as explicit stages
// (like MuJoCo's mj_step1/mj_step2):
//   sense     : torque sensors at t_k (dynamics with the command still held from t_{k-1}),
//               encoders; sensor noise/quantization, then the sensor faults (the controller's
//               readings only); the reference at t_k
//   control   : u_k from the controller (zero-order hold over [t_k, t_{k+1}))
//   actuate   : what the actuators apply at t_k (saturation, faults), for the record; the
//               control instant at which a stuck actuator locks (plant_actuate's control_instant)
//   record    : statistics at every instant, a trajectory row every `output.every` periods
//   integrate : the plant advances `substeps` RK4 (or semi-implicit Euler) steps with u_k held
// Divergence (a non-finite state or |dq| > max_speed) ends the run cleanly with diverged = true;
// so does a controller that gives no command (ControlStatus::failed, e.g. an emulated module
// that stopped answering: its owner reports why).
// After construction, run() allocates nothing per step (the sink may buffer its output).
// With Scenario::plant_engine set (plant: {engine: mujoco}), sense and integrate are the
// engine's (plant_engine.hpp); actuate and every other stage stay the same.
//
// Step by step (for torques computed outside, e.g. in Python): reset() puts the simulator at
// t_0 with the sensors sampled, step(u) runs one control period with the given motor-side
// command instead of the controller's (actuate, integrate, then sense at t_{k+1}). The same
// stages in the same order as run(), so stepping with the commands run() issued reproduces its
// states bitwise. The controller is not used in this mode.
#include <Eigen/Core>
#include <chrono>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/plant/plant.hpp"
#include "mrm/simulation/episode_metrics.hpp"
#include "mrm/simulation/plant_engine.hpp"
#include "mrm/simulation/reference.hpp"
#include "mrm/simulation/scenario.hpp"
#include "mrm/simulation/sensors.hpp"

namespace mrm {

// A run's result: its metrics (episode_metrics.hpp, computed by the record stage) and how it ran.
struct RunSummary : EpisodeMetrics {
  long steps = 0;         // control periods integrated
  double duration = 0.0;  // s, simulated
  bool has_reference = false;
  double wall_time_s = 0.0;  // s: the loop and the sink (begin to end, output finished)
  // The joint (0-based) whose reference or disturbance went non-finite; -1 for other causes.
  int diverged_joint = -1;
  // Why the run stopped early (to_string(diverged_cause), with the joint where it is one's
  // input); "" when it did not diverge.
  std::string diverged_reason() const {
    std::string r = to_string(diverged_cause);
    if (diverged_joint >= 0) r += ", joint " + std::to_string(diverged_joint + 1);
    return r;
  }
};

class Simulator;

// Receives the simulator's state at the instants it records (see Simulator accessors).
class TrajectorySink {
 public:
  virtual ~TrajectorySink() = default;
  virtual void begin(const Simulator& sim) = 0;
  virtual void row(const Simulator& sim) = 0;
  virtual void end(const Simulator& sim) = 0;
};

class Simulator {
 public:
  // Compiles the scenario's expressions and sizes everything; throws InputError, and
  // std::invalid_argument when duration / control_period is not a period count from 0 to
  // kMaxRunSteps (the scenario loader reports that at the file's line; a Scenario built in
  // code gets this), so that run() always records at least the instant t = 0.
  Simulator(const Scenario& scenario, std::unique_ptr<ArmController> controller);

  // The whole run from t = 0 in the scenario's initial state, sensor noise restarted: calling it
  // again (or after stepping) repeats it bitwise.
  RunSummary run(TrajectorySink* sink = nullptr);

  // Step mode: back to t = 0 in the scenario's initial state (sensor noise reseeded), the
  // sensors sampled with the command held at zero. Allocates nothing.
  void reset() noexcept;
  // One control period [t_k, t_{k+1}) with u (size dof(), MOTOR side, N m) held; then the
  // sensors are sampled at t_{k+1}. Returns the first integrator problem: the state is then
  // not meaningful and t stays t_k (run() would stop there as diverged). Checking speeds
  // against simulation.max_speed is the caller's part. Allocates, throws, locks, prints nothing.
  PlantStatus step(const Eigen::Ref<const Eigen::VectorXd>& u) noexcept;

  // The state at the current instant t_k (valid inside TrajectorySink callbacks).
  int dof() const noexcept { return n_; }
  double time() const noexcept { return t_; }
  long step_index() const noexcept { return k_; }
  const PlantState& state() const noexcept { return x_; }
  const Eigen::VectorXd& command() const noexcept { return u_; }            // u_k, motor side
  const Eigen::VectorXd& applied_torque() const noexcept { return tau_; }   // tau at t_k, motor side
  const Eigen::VectorXd& sensor_torque() const noexcept { return tau_s_; }  // tau_s at t_k (true), joint side
  const Eigen::VectorXd& disturbance() const noexcept { return d_; }        // d at t_k, motor side
  bool has_reference() const noexcept { return reference_.given(); }
  const Eigen::VectorXd& q_ref() const noexcept { return q_ref_; }
  const Eigen::VectorXd& dq_ref() const noexcept { return dq_ref_; }
  const Eigen::VectorXd& ddq_ref() const noexcept { return ddq_ref_; }
  // What the controller sees at t_k (after noise, quantization and sensor faults; equal to the
  // true values with ideal sensors): rad, rad/s, N m joint side.
  const Eigen::VectorXd& measured_q() const noexcept { return q_meas_; }
  const Eigen::VectorXd& measured_dq() const noexcept { return dq_meas_; }
  const Eigen::VectorXd& measured_tau_s() const noexcept { return tau_s_meas_; }
  const ArmController& controller() const noexcept { return *controller_; }
  const PlantModel& plant_model() const noexcept { return plant_; }
  const Scenario& scenario() const noexcept { return scenario_; }

 private:
  friend class Lockstep;  // mrm/simulation/lockstep.hpp: runs several simulators' run() together
  friend bool can_run_in_lockstep(const Simulator& a);
  friend bool can_run_together(const Simulator& a, const Simulator& b);

  // run() in phases, so that Lockstep can run the plant of several simulators at once:
  // run_begin; then per period: the plant's sensor evaluation (sense_plant), the reference
  // (sense_reference; Lockstep shares one evaluation among lanes), run_control, the plant's
  // integration (integrate), run_after_integrate; stop at the first false; run_end.
  struct RunState {
    RunSummary summary;
    long periods = 0;
    long instants = 0;
    TrajectorySink* sink = nullptr;
    std::chrono::steady_clock::time_point wall_start;
  };
  void run_begin(RunState& rs, TrajectorySink* sink);
  // The sensors (sense_sensors), the input checks, control, actuate, record; q_ref_, dq_ref_ and
  // ddq_ref_ already hold the reference at t_k.
  bool run_control(RunState& rs) noexcept;
  bool run_after_integrate(RunState& rs, PlantStatus ps) noexcept;  // the state checks; t_k -> t_{k+1}
  RunSummary run_end(RunState& rs);
  // Substep s of the period: [t_k + s h, its end], the last one ending exactly at t_{k+1}.
  double substep_end(int s) const noexcept;

  void initial_state();  // t = 0, the initial state, noise restarted, the run's sums cleared
  void sense() noexcept;
  void sense_plant() noexcept;      // the plant's evaluation at (t_k, x_k, u_{k-1}) (part of sense)
  void sense_rest() noexcept;       // the rest of sense: reference, sensors
  void sense_reference() noexcept;  // q_ref_, dq_ref_, ddq_ref_ at t_k (part of sense_rest)
  void sense_sensors() noexcept;    // the sensors' readings at t_k (the other part)
  ControlStatus control() noexcept;
  void actuate() noexcept;
  void record(RunSummary& summary) noexcept;
  PlantStatus integrate() noexcept;

  Scenario scenario_;
  PlantModel plant_;
  PlantData pd_;
  Reference reference_;
  Sensors sensors_;
  std::unique_ptr<ArmController> controller_;
  std::unique_ptr<PlantEngine> engine_;  // null: our plant integrates (Scenario::plant_engine)
  int n_ = 0;
  long k_ = 0;
  double t_ = 0.0, dt_ = 0.0;
  PlantState x_;
  Eigen::VectorXd u_, u_prev_, tau_, tau_s_, d_, q_ref_, dq_ref_, ddq_ref_;
  Eigen::VectorXd q_meas_, dq_meas_, tau_s_meas_;
  Eigen::VectorXd sum_sq_error_, sum_sq_error_after_fault_, peak_error_after_fault_;
  std::vector<long> saturated_count_;
  std::vector<RecoveryClock> recovery_;  // one per joint, from the earliest fault's onset
  double fault_onset_ = 0.0;             // s: the earliest fault's onset (+inf without faults)
  long instants_after_fault_ = 0;
};

}  // namespace mrm
