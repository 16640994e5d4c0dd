#pragma once
// Gaussian radial-basis-function network (paper Eq. 4-5), fixed size, no allocation.
//
//   Q_hat(x) = W_hat^T Phi(x)                                   (Eq. 4 without the residual)
//   Phi_j(x) = exp( -||x - c_j||^2 / (2 b^2) ),  j = 1..Nodes     (Eq. 5)
//
// Eq. 5 as printed has no minus sign in the exponent; that would make every activation >= 1 and
// grow without bound away from the centres, which is not a Gaussian receptive field and not what
// RBF approximation theory (or the paper's own "Gaussian function") means. The minus sign is
// restored here (tests/test_ctl_rbf.cpp checks Phi_j <= 1, = 1 at its centre).
#include <Eigen/Core>
#include <cmath>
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

  // Eq. (5), with the minus sign: Phi_j(x) = exp(-||x - c_j||^2 / (2 b^2)).
  void activations(const Input& x, Activation& phi) const noexcept {
    for (int j = 0; j < Nodes; ++j) phi[j] = std::exp(-(x - centres_.col(j)).squaredNorm() * inv_two_width_sq_);
  }
  Activation activations(const Input& x) const noexcept {
    Activation phi;
    activations(x, phi);
    return phi;
  }

  const Centres& centres() const noexcept { return centres_; }
  double width() const noexcept { return width_; }

 private:
  Centres centres_;
  double width_;
  double inv_two_width_sq_;
};

// Eq. (4) without the approximation error: the network output W_hat^T Phi.
template <int Nodes>
inline double rbf_output(const Eigen::Matrix<double, Nodes, 1>& weights,
                         const Eigen::Matrix<double, Nodes, 1>& phi) noexcept {
  return weights.dot(phi);
}

}  // namespace mrm
