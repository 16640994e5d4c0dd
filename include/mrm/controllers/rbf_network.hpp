#pragma once
// Gaussian radial-basis-function network (paper Eq. 4-5), fixed size, no allocation.
//
//   Q_hat(x) = W_hat^T Phi(x)                                   (Eq. 4 without the residual)
//   Phi_j(x) = exp( -||x - c_j||^2 / (2 b^2) ),  j = 1..Nodes     (Eq. 5)
//
// Eq. 5 as printed has no minus sign in the exponent; that would make every activation >= 1 and
// grow without bound away from the centres, which is not a Gaussian receptive field and not what
// RBF approximation theory (or the paper's own "Gaussian function") means. The minus sign is
// restored here (tests/test_ctl_nn_itsmc_parts.cpp, CtlRbf.GaussianHasNegativeExponent, checks
// Phi_j <= 1, = 1 at its centre).
//
// Fast path of Eq. 5 (the paper's layout: node j centred at (c_j, ..., c_j), c_j = c_0 + j h):
// with d = x - c_0 (each component), S1 = sum d_i, S2 = sum d_i^2, k = 1/(2 b^2), n = Inputs,
//   -k ||x - c_j||^2 = -k S2 + j (2 k h S1) - j^2 (k n h^2),
// so Phi_j = Phi_0 r^j Q^(j^2) with Phi_0 = exp(-k S2), r = exp(2 k h S1), Q = exp(-k n h^2)
// (a constant): 2 exp per evaluation instead of Nodes. The terms of that sum grow with |x|
// while their total may not, so the recurrence is used only while every exponent stays above
// -kRecurrenceExponentLimit (then it agrees with the direct formula to ~1e-14 relative,
// tests/test_ctl_fast_paths.cpp); otherwise (and for NaN) the direct formula is evaluated.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrm {

// The paper uses 5 nodes per network: centres [-2 -1 0 1 2] in every input.
inline constexpr int kRbfNodes = 5;

template <int Inputs, int Nodes = kRbfNodes>
class RbfBasis {
 public:
  using Input = Eigen::Matrix<double, Inputs, 1>;
  using Activation = Eigen::Matrix<double, Nodes, 1>;
  using Centres = Eigen::Matrix<double, Inputs, Nodes>;  // column j: centre c_j

  RbfBasis(const Centres& centres, double width) : centres_(centres), width_(width) {
    if (!(width > 0.0) || !std::isfinite(width)) throw std::invalid_argument("RbfBasis: width must be finite and > 0");
    if (!centres.allFinite()) throw std::invalid_argument("RbfBasis: centres must be finite");
    inv_two_width_sq_ = 1.0 / (2.0 * width * width);
    find_progression();
  }

  // The paper's layout: node j centred at (c_j, ..., c_j), c_j evenly spaced over [lo, hi]
  // (lo = -2, hi = 2 gives the paper's [-2 -1 0 1 2; -2 -1 0 1 2]).
  static RbfBasis diagonal(double lo, double hi, double width) {
    Centres c;
    for (int j = 0; j < Nodes; ++j) {
      const double cj = Nodes == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * static_cast<double>(j) / (Nodes - 1);
      c.col(j).setConstant(cj);
    }
    return RbfBasis(c, width);
  }

  // Eq. (5), with the minus sign: Phi_j(x) = exp(-||x - c_j||^2 / (2 b^2)). Uses the
  // recurrence of the file comment when the centres allow it and x is not too far from them.
  void activations(const Input& x, Activation& phi) const noexcept {
    if (progression_) {
      const double e0 = -(x - centres_.col(0)).squaredNorm() * inv_two_width_sq_;  // as activations_direct()
      const double s1 = (x.array() - c0_).sum();
      const double b = two_k_h_ * s1;
      const double e_last = e0 + (Nodes - 1) * b + last_quadratic_;
      if (e0 >= -kRecurrenceExponentLimit && e_last >= -kRecurrenceExponentLimit) {
        double value = std::exp(e0);
        double ratio = std::exp(b) * q_;  // Phi_1 / Phi_0 = r Q; Phi_(j+1) / Phi_j = r Q^(2j+1)
        phi[0] = value;
        for (int j = 1; j < Nodes; ++j) {
          value *= ratio;
          phi[j] = value;
          ratio *= q_squared_;
        }
        return;
      }
    }
    activations_direct(x, phi);
  }
  // Eq. (5) term by term (Nodes exp), the reference for the fast path.
  void activations_direct(const Input& x, Activation& phi) const noexcept {
    for (int j = 0; j < Nodes; ++j) phi[j] = std::exp(-(x - centres_.col(j)).squaredNorm() * inv_two_width_sq_);
  }
  Activation activations(const Input& x) const noexcept {
    Activation phi;
    activations(x, phi);
    return phi;
  }

  const Centres& centres() const noexcept { return centres_; }
  double width() const noexcept { return width_; }
  // True when the centres are (c_j, ..., c_j) with c_j = c_0 + j h (to a few ulps), so that
  // activations() may use the recurrence.
  bool uses_recurrence() const noexcept { return progression_; }

  // Exponents below -limit make activations() evaluate the direct formula.
  static constexpr double kRecurrenceExponentLimit = 40.0;

 private:
  void find_progression() noexcept {
    if (Nodes < 2) return;
    const double c0 = centres_(0, 0);
    const double h = (centres_(0, Nodes - 1) - c0) / (Nodes - 1);
    const double tol = 4.0 * std::numeric_limits<double>::epsilon() * centres_.cwiseAbs().maxCoeff();
    for (int j = 0; j < Nodes; ++j) {
      for (int i = 0; i < Inputs; ++i)
        if (centres_(i, j) != centres_(0, j)) return;
      if (!(std::abs(centres_(0, j) - (c0 + j * h)) <= tol)) return;
    }
    const double k = inv_two_width_sq_;
    const double kappa = k * Inputs * h * h;  // -ln Q
    c0_ = c0;
    two_k_h_ = 2.0 * k * h;
    q_ = std::exp(-kappa);
    q_squared_ = std::exp(-2.0 * kappa);
    last_quadratic_ = -static_cast<double>((Nodes - 1) * (Nodes - 1)) * kappa;
    progression_ = true;
  }

  Centres centres_;
  double width_;
  double inv_two_width_sq_;
  bool progression_ = false;
  double c0_ = 0.0, two_k_h_ = 0.0, q_ = 1.0, q_squared_ = 1.0, last_quadratic_ = 0.0;
};

// Eq. (4) without the approximation error: the network output W_hat^T Phi.
template <int Nodes>
inline double rbf_output(const Eigen::Matrix<double, Nodes, 1>& weights,
                         const Eigen::Matrix<double, Nodes, 1>& phi) noexcept {
  return weights.dot(phi);
}

}  // namespace mrm
