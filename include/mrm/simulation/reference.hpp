#pragma once
// The desired joint trajectory q_d(t) and its first two derivatives, from the scenario's
// expressions of t. Where dq or ddq are not given they are computed by 8th-order central
// differences with step h = 1e-2 s (truncation ~ (omega h)^8 for a component of frequency omega,
// round-off ~ 1e-16/h^2): below 1e-8 for the references of the paper (tested); give dq/ddq
// explicitly for references faster than ~10 rad/s.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mrm/core/source_location.hpp"
#include "mrm/plant/expression.hpp"

namespace mrm {

// Desired joint trajectory: one expression of t per joint; derivatives optional (computed when
// absent, see reference.hpp).
struct ReferenceSpec {
  bool given = false;
  std::vector<std::string> q, dq, ddq;
  SourceLocation where;
};

class Reference {
 public:
  // Compiles the expressions (throws InputError on a bad one). n = the robot's joint count;
  // `constants`: the scenario's parameters.
  Reference(const ReferenceSpec& spec, int n, const std::vector<NamedConstant>& constants = {});
  bool given() const noexcept { return given_; }
  // q_d, dq_d, ddq_d at time t (each of size n; zero when the scenario has no reference).
  void evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const noexcept;

  // The same at t = k * step on a fixed grid (a simulator's control instants). When the
  // difference step h is a whole number m of grid steps, the difference samples q(t_k + j h)
  // are grid samples too: each is evaluated once, kept in a ring buffer and reused by the
  // eight neighbouring instants that need it, so a sweep over k costs one q evaluation per joint
  // per instant instead of nine. Otherwise this is evaluate(k * step). Allocates nothing after
  // the first call with a given step.
  void evaluate_at_step(long k, double step, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) noexcept;

  // After q, dq or ddq at instant t came out non-finite: the time of the expression value that
  // did (q at t or one of its difference samples t + j h, j = -4..4, the earliest; dq or ddq at
  // t), and its joint (0-based). t and joint 0 when none is found. Allocates nothing.
  double non_finite_time(double t, int& joint) const noexcept;

  // Sizes the grid cache for `step` (called by the simulator's constructor; optional).
  void prepare_grid(double step);

  // Whether this reference's values are bitwise other's at every instant, whichever of the two
  // computes them (Lockstep evaluates such references once per period): both without a
  // reference, or the same joint count, the same q/dq/ddq texts, the same grid step and the same
  // bits of every parameter the texts read (the parameters they do not read may differ). The
  // grid caches hold only values of (text, sample index), so either's cache serves.
  bool same_values_as(const Reference& other) const noexcept;
  // The scenario's parameters that the texts read (by name, in the order given), with their values.
  const std::vector<NamedConstant>& parameters_read() const noexcept { return parameters_read_; }

  static constexpr double kDifferenceStep = 1e-2;  // s

 private:
  double value(const Expression& e, double t) const noexcept;
  bool given_ = false;
  int n_ = 0;
  // Expressions write their variable t into time_ (shared).
  std::unique_ptr<double> time_ = std::make_unique<double>(0.0);
  std::vector<Expression> q_, dq_, ddq_;
  std::vector<NamedConstant> parameters_read_;

  // Grid cache (evaluate_at_step): sample j of joint i in slot (i, j mod size).
  double grid_step_ = 0.0;
  long grid_stride_ = 0;            // m = h / step, 0 when h is not a multiple of step
  long grid_size_ = 0;              // 8 m + 1 slots per joint
  std::vector<long> grid_index_;    // n * size, the sample index held (or LONG_MIN)
  std::vector<double> grid_value_;  // n * size
};

}  // namespace mrm
