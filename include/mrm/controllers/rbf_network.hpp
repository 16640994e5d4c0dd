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
//
// Templated on the Scalar of the arithmetic (default double; float on a Cortex-M4F). Construction
// either throws (the host's constructors and diagonal()) or reports a status (init(),
// init_diagonal(): the firmware path, no exceptions).
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mrm/controllers/precision.hpp"

namespace mrm {

// The paper uses 5 nodes per network: centres [-2 -1 0 1 2] in every input.
inline constexpr int kRbfNodes = 5;

template <int Inputs, int Nodes = kRbfNodes, class Scalar = double>
class RbfBasis {
 public:
  using Input = Eigen::Matrix<Scalar, Inputs, 1>;
  using Activation = Eigen::Matrix<Scalar, Nodes, 1>;
  using Centres = Eigen::Matrix<Scalar, Inputs, Nodes>;  // column j: centre c_j

  // Not ready for activations() until init() succeeded.
  RbfBasis() noexcept : centres_(Centres::Zero()), width_(Scalar(1)), inv_two_width_sq_(Scalar(0.5)) {}
  // Throws std::invalid_argument for a width that is not finite and > 0 or centres not finite.
  RbfBasis(const Centres& centres, Scalar width) {
    if (!(width > Scalar(0)) || !std::isfinite(width))
      throw std::invalid_argument("RbfBasis: width must be finite and > 0");
    if (!centres.allFinite()) throw std::invalid_argument("RbfBasis: centres must be finite");
    init(centres, width);
  }

  // The same without exceptions: false (and *this unchanged) for a bad width or centres.
  bool init(const Centres& centres, Scalar width) noexcept {
    if (!(width > Scalar(0)) || !std::isfinite(width) || !centres.allFinite()) return false;
    centres_ = centres;
    width_ = width;
    inv_two_width_sq_ = Scalar(1) / (Scalar(2) * width * width);
    progression_ = false;
    find_progression();
    return true;
  }

  // The paper's layout: node j centred at (c_j, ..., c_j), c_j evenly spaced over [lo, hi]
  // (lo = -2, hi = 2 gives the paper's [-2 -1 0 1 2; -2 -1 0 1 2]).
  static Centres diagonal_centres(Scalar lo, Scalar hi) noexcept {
    Centres c;
    for (int j = 0; j < Nodes; ++j) {
      const Scalar cj = Nodes == 1 ? Scalar(0.5) * (lo + hi)
                                   : lo + (hi - lo) * static_cast<Scalar>(j) / static_cast<Scalar>(Nodes - 1);
      c.col(j).setConstant(cj);
    }
    return c;
  }
  static RbfBasis diagonal(Scalar lo, Scalar hi, Scalar width) { return RbfBasis(diagonal_centres(lo, hi), width); }
  bool init_diagonal(Scalar lo, Scalar hi, Scalar width) noexcept { return init(diagonal_centres(lo, hi), width); }

  // Eq. (5), with the minus sign: Phi_j(x) = exp(-||x - c_j||^2 / (2 b^2)). Uses the
  // recurrence of the file comment when the centres allow it and x is not too far from them.
  void activations(const Input& x, Activation& phi) const noexcept {
    if (progression_) {
      const Scalar e0 = -(x - centres_.col(0)).squaredNorm() * inv_two_width_sq_;  // as activations_direct()
      const Scalar s1 = (x.array() - c0_).sum();
      const Scalar b = two_k_h_ * s1;
      const Scalar e_last = e0 + static_cast<Scalar>(Nodes - 1) * b + last_quadratic_;
      if (e0 >= -kRecurrenceExponentLimit && e_last >= -kRecurrenceExponentLimit) {
        Scalar value = std::exp(e0);
        Scalar ratio = std::exp(b) * q_;  // Phi_1 / Phi_0 = r Q; Phi_(j+1) / Phi_j = r Q^(2j+1)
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
  Scalar width() const noexcept { return width_; }
  // True when the centres are (c_j, ..., c_j) with c_j = c_0 + j h (to a few ulps), so that
  // activations() may use the recurrence.
  bool uses_recurrence() const noexcept { return progression_; }

  // Exponents below -limit make activations() evaluate the direct formula (precision.hpp).
  static constexpr Scalar kRecurrenceExponentLimit = Precision<Scalar>::kRbfRecurrenceExponentLimit;

 private:
  void find_progression() noexcept {
    if (Nodes < 2) return;
    const Scalar c0 = centres_(0, 0);
    const Scalar h = (centres_(0, Nodes - 1) - c0) / static_cast<Scalar>(Nodes - 1);
    const Scalar tol = Scalar(4) * std::numeric_limits<Scalar>::epsilon() * centres_.cwiseAbs().maxCoeff();
    for (int j = 0; j < Nodes; ++j) {
      for (int i = 0; i < Inputs; ++i)
        if (centres_(i, j) != centres_(0, j)) return;
      if (!(std::abs(centres_(0, j) - (c0 + static_cast<Scalar>(j) * h)) <= tol)) return;
    }
    const Scalar k = inv_two_width_sq_;
    const Scalar kappa = k * static_cast<Scalar>(Inputs) * h * h;  // -ln Q
    c0_ = c0;
    two_k_h_ = Scalar(2) * k * h;
    q_ = std::exp(-kappa);
    q_squared_ = std::exp(Scalar(-2) * kappa);
    last_quadratic_ = -static_cast<Scalar>((Nodes - 1) * (Nodes - 1)) * kappa;
    progression_ = true;
  }

  Centres centres_;
  Scalar width_;
  Scalar inv_two_width_sq_;
  bool progression_ = false;
  Scalar c0_ = Scalar(0), two_k_h_ = Scalar(0), q_ = Scalar(1), q_squared_ = Scalar(1), last_quadratic_ = Scalar(0);
};

namespace rbf_detail {

// The sum of a[Start .. Start + 2 Length) taken as two lanes, lane l holding the elements
// Start + l, Start + l + 2, ...: the lanes of the halves are added, recursively (halves of
// floor(Length/2) and the rest).
template <int Start, int Length, class Scalar>
inline void lane_sums(const Scalar* a, Scalar& lane0, Scalar& lane1) noexcept {
  if constexpr (Length == 1) {
    lane0 = a[Start];
    lane1 = a[Start + 1];
  } else {
    constexpr int half = Length / 2;
    Scalar l0, l1, r0, r1;
    lane_sums<Start, half>(a, l0, l1);
    lane_sums<Start + 2 * half, Length - half>(a, r0, r1);
    lane0 = l0 + r0;
    lane1 = l1 + r1;
  }
}

}  // namespace rbf_detail

// Eq. (4) without the approximation error: the network output W_hat^T Phi, summed in one fixed
// order on every processor: the products in two lanes (even and odd indices, pairs of pairs
// added first), the lanes added, then the odd one out. That is the order Eigen's SSE2 dot product
// has on the x86-64 host (the host's results are the ones it always had), written out so that
// the same sum comes out of a scalar Cortex-M and of a host that vectorises otherwise (AVX): the
// Cortex-M7's double firmware then equals the host bit for bit (docs/embedded.md).
template <int Nodes, class Scalar>
inline Scalar rbf_output(const Eigen::Matrix<Scalar, Nodes, 1>& weights,
                         const Eigen::Matrix<Scalar, Nodes, 1>& phi) noexcept {
  Scalar products[Nodes];
  for (int j = 0; j < Nodes; ++j) products[j] = weights[j] * phi[j];
  if constexpr (Nodes == 1) {
    return products[0];
  } else {
    Scalar lane0, lane1;
    rbf_detail::lane_sums<0, Nodes / 2>(products, lane0, lane1);
    Scalar sum = lane0 + lane1;
    if constexpr (Nodes % 2 == 1) sum = sum + products[Nodes - 1];
    return sum;
  }
}

}  // namespace mrm
