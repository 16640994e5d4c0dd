#pragma once
// Scalar helpers shared by the sliding-mode controllers. All noexcept, no allocation; NaN in,
// NaN out (so that a non-finite signal is never silently turned into a 0 and reaches the
// controller's finiteness check). Templates on the Scalar of the arithmetic (double on the host,
// float on a Cortex-M4F; precision.hpp has the constants that differ); the names without
// `Basic` are the double ones every host caller uses.
#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "mrm/controllers/precision.hpp"
#include "mrm/controllers/scalar.hpp"

namespace mrm {

// Paper Eq. (28): sgn(x) = 1 if x > 0, 0 if x = 0, -1 if x < 0 (NaN stays NaN).
template <LawScalar Scalar>
inline Scalar sgn(Scalar x) noexcept {
  return x > Scalar(0) ? Scalar(1) : (x < Scalar(0) ? Scalar(-1) : x);
}

// sig^a(x) = |x|^a sgn(x): the odd extension of a fractional power, used wherever the paper
// writes x^a for a signed x (Eq. 9, 10, 17, 26, 27), so that no fractional power ever meets a
// negative number.
template <LawScalar Scalar>
inline Scalar sig(Scalar x, Same<Scalar> a) noexcept {
  return std::copysign(std::pow(std::abs(x), a), x);
}

// sig^(1/2)(x) = sig(x, 1/2), with std::sqrt (the super-twisting term, Eq. 27).
template <LawScalar Scalar>
inline Scalar sig_half(Scalar x) noexcept {
  return std::copysign(std::sqrt(std::abs(x)), x);
}

// Cube root within 1 ulp of the exact value (glibc's std::cbrt: within ~3.4 ulp), about 1.6
// times as fast as std::cbrt, which calls frexp and ldexp: an exponent-divided-by-3 first guess
// (~5 %), two Halley steps y <- y (y^3 + 2x)/(2y^3 + x) and a last Newton step
// y <- y - (y^3 - x)/(3 y^2), written y - y (y^3 - x)/(3x) (the same to O(err^2), and 1/(3x) is
// computed off the critical path). 0, subnormals, |x| outside [kCbrtFastMin, kCbrtFastMax]
// (Precision<Scalar>: 2^+-1000 in double, 2^+-100 in float), inf and NaN go to std::cbrt.
// tests/test_ctl_fast_paths.cpp checks the ulp bound against cbrtl (double) and cbrt (float).
template <LawScalar Scalar>
inline Scalar fast_cbrt(Scalar x) noexcept {
  using P = Precision<Scalar>;
  using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
  const Scalar ax = std::abs(x);
  if (!(ax >= P::kCbrtFastMin && ax <= P::kCbrtFastMax)) return std::cbrt(x);
  const Scalar inv_3x = Scalar(1) / (Scalar(3) * ax);
  Scalar y = std::bit_cast<Scalar>(static_cast<Bits>(std::bit_cast<Bits>(ax) / 3 + P::kCbrtMagic));
  Scalar y3 = y * y * y;
  y *= (y3 + Scalar(2) * ax) / (Scalar(2) * y3 + ax);  // the ratio first: y (y^3 + 2x) would leave the range
  y3 = y * y * y;
  y *= (y3 + Scalar(2) * ax) / (Scalar(2) * y3 + ax);
  y -= y * ((y * y * y - ax) * inv_3x);
  return std::copysign(y, x);
}

// An exponent a fixed at construction, with the cases that need no std::pow found once:
// a = k (integer), k + 1/2 or k + 1/3, k + 2/3 (k a small integer, a the Scalar nearest to the
// fraction, as `5.0 / 3.0` writes it in double and `5.0f / 3.0f` in float). Then |x|^a is |x|^k
// times sqrt(|x|), cbrt(|x|) or cbrt(|x|)^2 (fast_cbrt()); every other a uses std::pow. The
// result equals std::pow(|x|, a) up to round-off (a few ulps; for thirds also the relative
// representation error of the exponent itself, times |a ln |x||), with the same values at 0,
// inf and NaN (tests/test_ctl_fast_paths.cpp).
template <class Scalar>
class BasicFixedPower {
 public:
  static constexpr int kMaxWhole = 8;  // largest k of the special cases

  explicit BasicFixedPower(Scalar a) noexcept : a_(a) {
    for (int den = 1; den <= 3 && den_ == 0; ++den) {
      for (int num = 1; num <= (kMaxWhole + 1) * den; ++num) {
        if (static_cast<Scalar>(num) / static_cast<Scalar>(den) == a) {
          den_ = den;
          num_ = num;
          break;
        }
      }
    }
  }

  Scalar exponent() const noexcept { return a_; }
  // a = num/den exactly (as a Scalar) with den in {1, 2, 3}; den = 0: the generic std::pow case.
  int numerator() const noexcept { return num_; }
  int denominator() const noexcept { return den_; }

  // |x|^a for ax = |x| (>= 0 or NaN).
  Scalar abs_pow(Scalar ax) const noexcept {
    switch (den_) {
      case 1:
        return whole_power(ax, num_);
      case 2:
        return whole_power(ax, num_ / 2) * std::sqrt(ax);
      case 3: {
        const Scalar r = fast_cbrt(ax);
        return whole_power(ax, num_ / 3) * (num_ % 3 == 1 ? r : r * r);
      }
      default:
        return std::pow(ax, a_);
    }
  }
  // sig^a(x) = |x|^a sgn(x), = sig(x, a) up to round-off.
  Scalar sig(Scalar x) const noexcept { return std::copysign(abs_pow(std::abs(x)), x); }

  // x^k by k - 1 multiplications (k >= 0; x^0 = 1).
  static Scalar whole_power(Scalar x, int k) noexcept {
    Scalar r = Scalar(1);
    for (int i = 0; i < k; ++i) r *= x;
    return r;
  }

 private:
  Scalar a_;
  int num_ = 0;
  int den_ = 0;
};
using FixedPower = BasicFixedPower<double>;

// Unit saturation sat(x) = clamp(x, -1, 1).
template <LawScalar Scalar>
inline Scalar unit_saturation(Scalar x) noexcept {
  return x > Scalar(1) ? Scalar(1) : (x < Scalar(-1) ? Scalar(-1) : x);
}

// The discontinuous part of a sliding-mode law. `sign` is the paper's sgn (Eq. 28); `saturation`
// replaces it by sat(s / boundary_layer), the classic boundary-layer remedy for chattering at a
// finite control rate (Slotine & Li, Applied Nonlinear Control, 1991, Sec. 7.3).
enum class Switching { sign, saturation };

template <class Scalar>
struct BasicSwitchingFunction {
  Switching kind = Switching::sign;
  Scalar boundary_layer = Scalar(1);  // same unit as s; used only by `saturation`, > 0

  Scalar operator()(Scalar s) const noexcept {
    return kind == Switching::sign ? sgn(s) : unit_saturation(s / boundary_layer);
  }
};
using SwitchingFunction = BasicSwitchingFunction<double>;

}  // namespace mrm
