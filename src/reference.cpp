#include "mrm/reference.hpp"

namespace mrm {

namespace {
// 8th-order central-difference weights for the 1st and 2nd derivative at offsets 1..4 (times h).
constexpr double kD1[4] = {4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
constexpr double kD2[5] = {-205.0 / 72.0, 8.0 / 5.0, -1.0 / 5.0, 8.0 / 315.0, -1.0 / 560.0};
}  // namespace

Reference::Reference(const ReferenceSpec& spec, int n) : given_(spec.given), n_(n) {
  if (!given_) return;
  const std::vector<VariableBinding> bindings{{"t", time_.get()}};
  auto compile = [&](const std::vector<std::string>& texts, const char* key, std::vector<Expression>& out) {
    for (std::size_t i = 0; i < texts.size(); ++i) {
      SourceLocation where = spec.where;
      where.key = std::string("reference.") + key + "[" + std::to_string(i) + "]";
      out.emplace_back(texts[i], bindings, where);
    }
  };
  compile(spec.q, "q", q_);
  compile(spec.dq, "dq", dq_);
  compile(spec.ddq, "ddq", ddq_);
}

double Reference::value(const Expression& e, double t) const noexcept {
  *time_ = t;
  return e.eval();
}

void Reference::evaluate(double t, Eigen::VectorXd& q, Eigen::VectorXd& dq, Eigen::VectorXd& ddq) const noexcept {
  if (!given_) {
    q.setZero();
    dq.setZero();
    ddq.setZero();
    return;
  }
  const double h = kDifferenceStep;
  for (int i = 0; i < n_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Expression& e = q_[k];
    const double f0 = value(e, t);
    q[i] = f0;
    const bool need_dq = dq_.empty(), need_ddq = ddq_.empty();
    if (need_dq || need_ddq) {
      double d1 = 0.0, d2 = kD2[0] * f0;
      for (int m = 1; m <= 4; ++m) {
        const double fp = value(e, t + m * h), fm = value(e, t - m * h);
        d1 += kD1[m - 1] * (fp - fm);
        d2 += kD2[m] * (fp + fm);
      }
      dq[i] = need_dq ? d1 / h : value(dq_[k], t);
      if (need_ddq) ddq[i] = d2 / (h * h);
    } else {
      dq[i] = value(dq_[k], t);
    }
    if (!need_ddq) ddq[i] = value(ddq_[k], t);
  }
}

}  // namespace mrm
