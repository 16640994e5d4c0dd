#pragma once
// The desired joint trajectory q_d(t) and its first two derivatives, from the scenario's
// expressions of t. Where dq or ddq are not given they are computed by 8th-order central
// differences with step h = 1e-2 s (truncation ~ (omega h)^8 for a component of frequency omega,
// round-off ~ 1e-16/h^2): below 1e-8 for the references of the paper (tested); give dq/ddq
// explicitly for references faster than ~10 rad/s.
#include <Eigen/Core>
#include <vector>

#include "mrm/expression.hpp"
#include "mrm/scenario.hpp"

namespace mrm {

class Reference {
 public:
  // Compiles the expressions (throws InputError on a bad one). n = the robot's joint count.
  Reference(const ReferenceSpec& spec, int n);
  bool given() const noexcept { return given_; }
  // q_d, dq_d, ddq_d at time t (each of size n; zero when the scenario has no reference).
  void evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const noexcept;

  static constexpr double kDifferenceStep = 1e-2;  // s

 private:
  double value(const Expression& e, double t) const noexcept;
  bool given_ = false;
  int n_ = 0;
  // Expressions write their variable t into time_ (shared).
  std::unique_ptr<double> time_ = std::make_unique<double>(0.0);
  std::vector<Expression> q_, dq_, ddq_;
};

}  // namespace mrm
