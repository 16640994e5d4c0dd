#pragma once
// Scalar helpers shared by the sliding-mode controllers. All noexcept, no allocation; NaN in,
// NaN out (so that a non-finite signal is never silently turned into a 0 and reaches the
// controller's finiteness check).
#include <bit>
#include <cmath>
#include <cstdint>

namespace mrm {

// Paper Eq. (28): sgn(x) = 1 if x > 0, 0 if x = 0, -1 if x < 0 (NaN stays NaN).
inline double sgn(double x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : x); }

// sig^a(x) = |x|^a sgn(x): the odd extension of a fractional power, used wherever the paper
// writes x^a for a signed x (Eq. 9, 10, 17, 26, 27), so that no fractional power ever meets a
// negative number.
inline double sig(double x, double a) noexcept { return std::copysign(std::pow(std::abs(x), a), x); }

// sig^(1/2)(x) = sig(x, 1/2), with std::sqrt (the super-twisting term, Eq. 27).
inline double sig_half(double x) noexcept { return std::copysign(std::sqrt(std::abs(x)), x); }

// Cube root within 1 ulp of the exact value (glibc's std::cbrt: within ~3.4 ulp), about 1.6
// times as fast as std::cbrt, which calls frexp and ldexp: an exponent-divided-by-3 first guess
// (~5 %), two Halley steps y <- y (y^3 + 2x)/(2y^3 + x) and a last Newton step
// y <- y - (y^3 - x)/(3 y^2), written y - y (y^3 - x)/(3x) (the same to O(err^2), and 1/(3x) is
// computed off the critical path). 0, subnormals, |x| outside [2^-1000, 2^1000], inf and NaN go
// to std::cbrt. tests/test_ctl_fast_paths.cpp checks the ulp bound against cbrtl.
inline double fast_cbrt(double x) noexcept {
  const double ax = std::abs(x);
  if (!(ax >= 0x1p-1000 && ax <= 0x1p+1000)) return std::cbrt(x);
  const double inv_3x = 1.0 / (3.0 * ax);
  double y = std::bit_cast<double>(std::bit_cast<std::uint64_t>(ax) / 3 + 0x2A9F7893782DA1CEull);
  double y3 = y * y * y;
  y *= (y3 + 2.0 * ax) / (2.0 * y3 + ax);  // the ratio first: y (y^3 + 2x) would leave the range
  y3 = y * y * y;
  y *= (y3 + 2.0 * ax) / (2.0 * y3 + ax);
  y -= y * ((y * y * y - ax) * inv_3x);
  return std::copysign(y, x);
}

// An exponent a fixed at construction, with the cases that need no std::pow found once:
// a = k (integer), k + 1/2 or k + 1/3, k + 2/3 (k a small integer, a the double nearest to the
// fraction, as `5.0 / 3.0` writes it). Then |x|^a is |x|^k times sqrt(|x|), cbrt(|x|) or
// cbrt(|x|)^2 (fast_cbrt()); every other a uses std::pow. The result equals std::pow(|x|, a)
// up to round-off (a few ulps; for thirds also the ~1e-16 relative representation error of the
// exponent itself, times |a ln |x||), with the same values at 0, inf and NaN
// (tests/test_ctl_fast_paths.cpp).
class FixedPower {
 public:
  static constexpr int kMaxWhole = 8;  // largest k of the special cases

  explicit FixedPower(double a) noexcept : a_(a) {
    for (int den = 1; den <= 3 && den_ == 0; ++den) {
      for (int num = 1; num <= (kMaxWhole + 1) * den; ++num) {
        if (static_cast<double>(num) / den == a) {
          den_ = den;
          num_ = num;
          break;
        }
      }
    }
  }

  double exponent() const noexcept { return a_; }
  // a = num/den exactly (as a double) with den in {1, 2, 3}; den = 0: the generic std::pow case.
  int numerator() const noexcept { return num_; }
  int denominator() const noexcept { return den_; }

  // |x|^a for ax = |x| (>= 0 or NaN).
  double abs_pow(double ax) const noexcept {
    switch (den_) {
      case 1:
        return whole_power(ax, num_);
      case 2:
        return whole_power(ax, num_ / 2) * std::sqrt(ax);
      case 3: {
        const double r = fast_cbrt(ax);
        return whole_power(ax, num_ / 3) * (num_ % 3 == 1 ? r : r * r);
      }
      default:
        return std::pow(ax, a_);
    }
  }
  // sig^a(x) = |x|^a sgn(x), = sig(x, a) up to round-off.
  double sig(double x) const noexcept { return std::copysign(abs_pow(std::abs(x)), x); }

  // x^k by k - 1 multiplications (k >= 0; x^0 = 1).
  static double whole_power(double x, int k) noexcept {
    double r = 1.0;
    for (int i = 0; i < k; ++i) r *= x;
    return r;
  }

 private:
  double a_;
  int num_ = 0;
  int den_ = 0;
};

// Unit saturation sat(x) = clamp(x, -1, 1).
inline double unit_saturation(double x) noexcept { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }

// The discontinuous part of a sliding-mode law. `sign` is the paper's sgn (Eq. 28); `saturation`
// replaces it by sat(s / boundary_layer), the classic boundary-layer remedy for chattering at a
// finite control rate (Slotine & Li, Applied Nonlinear Control, 1991, Sec. 7.3).
enum class Switching { sign, saturation };

struct SwitchingFunction {
  Switching kind = Switching::sign;
  double boundary_layer = 1.0;  // same unit as s; used only by `saturation`, > 0

  double operator()(double s) const noexcept {
    return kind == Switching::sign ? sgn(s) : unit_saturation(s / boundary_layer);
  }
};

}  // namespace mrm
