#include "mrm/simulation/reference.hpp"

#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <limits>

#include "mrm/core/input_error.hpp"

namespace mrm {

namespace {
// 8th-order central-difference weights for the 1st and 2nd derivative at offsets 1..4 (times h).
constexpr double kD1[4] = {4.0 / 5.0, -1.0 / 5.0, 4.0 / 105.0, -1.0 / 280.0};
constexpr double kD2[5] = {-205.0 / 72.0, 8.0 / 5.0, -1.0 / 5.0, 8.0 / 315.0, -1.0 / 560.0};

bool same_bits(double a, double b) noexcept {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// The parameters among `constants` that `texts` read. A parameter whose name is not even a
// substring of a text is not read; for the others, the text is compiled once more with the
// parameters as variables, and muParser's list of used variables (Expression::reads) says.
std::vector<NamedConstant> parameters_read_by(const std::vector<const std::string*>& texts,
                                              const std::vector<NamedConstant>& constants,
                                              const SourceLocation& where) {
  std::vector<NamedConstant> candidates;
  for (const NamedConstant& c : constants)
    for (const std::string* text : texts)
      if (text->find(c.name) != std::string::npos) {
        candidates.push_back(c);
        break;
      }
  if (candidates.empty()) return candidates;
  double t = 0.0;
  std::vector<double> slots(candidates.size(), 0.0);
  std::vector<VariableBinding> bindings{{"t", &t}};
  for (std::size_t c = 0; c < candidates.size(); ++c) bindings.push_back({candidates[c].name, &slots[c]});
  std::vector<unsigned char> read(candidates.size(), 0);
  try {
    for (const std::string* text : texts) {
      const Expression probe(*text, bindings, where);
      for (const VariableBinding& r : probe.reads())
        for (std::size_t c = 0; c < candidates.size(); ++c)
          if (r.name == candidates[c].name) read[c] = 1;
    }
  } catch (const InputError&) {
    return candidates;  // (the texts compiled with the parameters as constants) all of them, to be safe
  }
  std::vector<NamedConstant> out;
  for (std::size_t c = 0; c < candidates.size(); ++c)
    if (read[c]) out.push_back(candidates[c]);
  return out;
}
}  // namespace

Reference::Reference(const ReferenceSpec& spec, int n, const std::vector<NamedConstant>& constants)
    : given_(spec.given), n_(n) {
  if (!given_) return;
  const std::vector<VariableBinding> bindings{{"t", time_.get()}};
  auto compile = [&](const std::vector<std::string>& texts, const char* key, std::vector<Expression>& out) {
    for (std::size_t i = 0; i < texts.size(); ++i) {
      SourceLocation where = spec.where;
      where.key = std::string("reference.") + key + "[" + std::to_string(i) + "]";
      out.emplace_back(texts[i], bindings, where, constants);
    }
  };
  compile(spec.q, "q", q_);
  compile(spec.dq, "dq", dq_);
  compile(spec.ddq, "ddq", ddq_);
  std::vector<const std::string*> texts;
  for (const auto* list : {&spec.q, &spec.dq, &spec.ddq})
    for (const std::string& text : *list) texts.push_back(&text);
  parameters_read_ = parameters_read_by(texts, constants, spec.where);
}

bool Reference::same_values_as(const Reference& other) const noexcept {
  if (given_ != other.given_) return false;
  if (!given_) return true;
  if (n_ != other.n_ || !same_bits(grid_step_, other.grid_step_) || grid_stride_ != other.grid_stride_) return false;
  const auto same_texts = [](const std::vector<Expression>& a, const std::vector<Expression>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].text() != b[i].text()) return false;
    return true;
  };
  if (!same_texts(q_, other.q_) || !same_texts(dq_, other.dq_) || !same_texts(ddq_, other.ddq_)) return false;
  if (parameters_read_.size() != other.parameters_read_.size()) return false;
  for (std::size_t c = 0; c < parameters_read_.size(); ++c)
    if (parameters_read_[c].name != other.parameters_read_[c].name ||
        !same_bits(parameters_read_[c].value, other.parameters_read_[c].value))
      return false;
  return true;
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

double Reference::non_finite_time(double t, int& joint) const noexcept {
  const double h = kDifferenceStep;
  double earliest = std::numeric_limits<double>::infinity();
  joint = 0;
  for (int i = 0; i < n_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    auto note = [&](double at) {
      if (at < earliest) {
        earliest = at;
        joint = i;
      }
    };
    const bool differences = dq_.empty() || ddq_.empty();
    for (int m = differences ? -4 : 0; m <= (differences ? 4 : 0); ++m)
      if (!std::isfinite(value(q_[k], t + m * h))) {
        note(t + m * h);
        break;
      }
    if (!dq_.empty() && !std::isfinite(value(dq_[k], t))) note(t);
    if (!ddq_.empty() && !std::isfinite(value(ddq_[k], t))) note(t);
  }
  return std::isfinite(earliest) ? earliest : t;
}

void Reference::prepare_grid(double step) {
  grid_step_ = step;
  grid_stride_ = 0;
  grid_size_ = 0;
  grid_index_.clear();
  grid_value_.clear();
  if (!given_ || !(step > 0.0) || (!dq_.empty() && !ddq_.empty())) return;
  const double ratio = kDifferenceStep / step;
  const long m = std::lround(ratio);
  if (m < 1 || std::abs(ratio - static_cast<double>(m)) > 1e-9 * ratio) return;
  grid_stride_ = m;
  grid_size_ = 8 * m + 1;
  grid_index_.assign(static_cast<std::size_t>(n_ * grid_size_), LONG_MIN);
  grid_value_.assign(static_cast<std::size_t>(n_ * grid_size_), 0.0);
}

void Reference::evaluate_at_step(long k, double step, Eigen::VectorXd& q, Eigen::VectorXd& dq,
                                 Eigen::VectorXd& ddq) noexcept {
  if (step != grid_step_) prepare_grid(step);  // allocates: only when the grid changes
  if (grid_stride_ == 0) {
    evaluate(static_cast<double>(k) * step, q, dq, ddq);
    return;
  }
  const double h = static_cast<double>(grid_stride_) * step;
  // The nine samples k + j m (j = -4..4) and their ring slots, the same for every joint.
  long index[9];
  std::size_t slot[9];
  for (int j = 0; j < 9; ++j) {
    index[j] = k + (j - 4) * grid_stride_;
    long r = index[j] % grid_size_;
    if (r < 0) r += grid_size_;
    slot[j] = static_cast<std::size_t>(r);
  }
  for (int i = 0; i < n_; ++i) {
    const auto base = static_cast<std::size_t>(i) * static_cast<std::size_t>(grid_size_);
    double f[9];
    for (int j = 0; j < 9; ++j) {
      const std::size_t at = base + slot[j];
      if (grid_index_[at] != index[j]) {
        grid_index_[at] = index[j];
        grid_value_[at] = value(q_[static_cast<std::size_t>(i)], static_cast<double>(index[j]) * step);
      }
      f[j] = grid_value_[at];
    }
    const double f0 = f[4];
    q[i] = f0;
    double d1 = 0.0, d2 = kD2[0] * f0;
    for (int m = 1; m <= 4; ++m) {
      const double fp = f[4 + m], fm = f[4 - m];
      d1 += kD1[m - 1] * (fp - fm);
      d2 += kD2[m] * (fp + fm);
    }
    dq[i] = dq_.empty() ? d1 / h : value(dq_[static_cast<std::size_t>(i)], static_cast<double>(k) * step);
    ddq[i] = ddq_.empty() ? d2 / (h * h) : value(ddq_[static_cast<std::size_t>(i)], static_cast<double>(k) * step);
  }
}

}  // namespace mrm
