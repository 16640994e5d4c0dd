#pragma once
// Bench- and test-only: a double that counts its floating-point operations, for the roofline
// figure of docs/performance.md ("Roofline of a closed-loop period"). This machine has no hardware
// performance counters (`perf stat`: cycles not supported), so the operations are counted in
// software: the plant's kernels (src/multibody/dynamics_kernels.hpp, aba_kernels.hpp) and the
// joint laws (NnItsmcJoint<Scalar>, PidSmcJoint<Scalar>, NftsmcJoint<Scalar>) are templates on
// their scalar, and instantiated with flops::Counted they run the real code path while counting.
//
// Convention (one place, the docs repeat it):
//   - FLOPs: each + - * / on a Counted value is 1 FLOP, and so is sqrt (an IEEE basic operation
//     with its own instruction); so are the compound forms += -= *= /=.
//   - Not FLOPs: negation, abs, copysign (sign-bit operations), comparisons (counted apart, as
//     `cmp`; min, max and clamp count their comparisons), conversions, and operations the
//     compiler evaluates (constant expressions: std::is_constant_evaluated() is true there, as
//     for `1.0 / 6.0` or a constexpr RootSeries, which the double path never executes either).
//   - Transcendental calls (sin, cos, exp, tanh, pow, cbrt, log) are counted apart, one per call,
//     by name, and are not FLOPs. A FLOP-equivalent, where a figure gives one, is stated there.
// What is counted is the operations the source writes on run-time values. The compiled double
// code executes the same IEEE operations (no -ffast-math, no contraction into FMA: GCC in ISO
// mode, and -ffp-contract=off on the lane kernels), except where the optimizer removes an exact
// identity (x * 1.0, x - 0.0): the count is then an upper bound by those few.
//
// Counting goes to flops::sink(), a thread-local Counts (StageScope redirects it per stage).
// Counted is 8 bytes, trivially copyable (std::bit_cast works on it, as fast_cbrt needs), and
// converts from double implicitly and to double only explicitly (value()).
//
// The overloads of std::abs, std::sqrt, ... for Counted below are declared in namespace std,
// which the standard reserves: acceptable for a bench/test-only header (the laws call the
// qualified std:: names); numeric_limits and Eigen::NumTraits are specialized as permitted.
#include <Eigen/Core>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "mrm/controllers/precision.hpp"

namespace mrm::flops {

struct Counts {
  std::uint64_t add = 0, sub = 0, mul = 0, div = 0, sqrt = 0;                     // FLOPs
  std::uint64_t cmp = 0;                                                          // comparisons (not FLOPs)
  std::uint64_t sin = 0, cos = 0, exp = 0, tanh = 0, pow = 0, cbrt = 0, log = 0;  // calls
  std::uint64_t flops() const noexcept { return add + sub + mul + div + sqrt; }
  std::uint64_t calls() const noexcept { return sin + cos + exp + tanh + pow + cbrt + log; }
  Counts& operator+=(const Counts& o) noexcept {
    add += o.add, sub += o.sub, mul += o.mul, div += o.div, sqrt += o.sqrt, cmp += o.cmp;
    sin += o.sin, cos += o.cos, exp += o.exp, tanh += o.tanh, pow += o.pow, cbrt += o.cbrt, log += o.log;
    return *this;
  }
};

inline Counts*& sink_pointer() noexcept {
  thread_local Counts fallback;
  thread_local Counts* p = &fallback;
  return p;
}
inline Counts& sink() noexcept { return *sink_pointer(); }

// Counts into `c` while in scope (nested scopes restore the outer one).
class StageScope {
 public:
  explicit StageScope(Counts& c) noexcept : previous_(sink_pointer()) { sink_pointer() = &c; }
  ~StageScope() { sink_pointer() = previous_; }
  StageScope(const StageScope&) = delete;
  StageScope& operator=(const StageScope&) = delete;

 private:
  Counts* previous_;
};

#define MRM_FLOPS_COUNT(field)                                       \
  do {                                                               \
    if (!std::is_constant_evaluated()) ++::mrm::flops::sink().field; \
  } while (0)

class Counted {
 public:
  constexpr Counted() noexcept = default;
  constexpr Counted(double v) noexcept : v_(v) {}  // NOLINT(google-explicit-constructor): the scalar's literals
  constexpr explicit operator double() const noexcept { return v_; }
  constexpr double value() const noexcept { return v_; }

  friend constexpr Counted operator+(Counted a, Counted b) noexcept {
    MRM_FLOPS_COUNT(add);
    return a.v_ + b.v_;
  }
  friend constexpr Counted operator-(Counted a, Counted b) noexcept {
    MRM_FLOPS_COUNT(sub);
    return a.v_ - b.v_;
  }
  friend constexpr Counted operator*(Counted a, Counted b) noexcept {
    MRM_FLOPS_COUNT(mul);
    return a.v_ * b.v_;
  }
  friend constexpr Counted operator/(Counted a, Counted b) noexcept {
    MRM_FLOPS_COUNT(div);
    return a.v_ / b.v_;
  }
  friend constexpr Counted operator-(Counted a) noexcept { return -a.v_; }  // sign flip: not a FLOP
  friend constexpr Counted operator+(Counted a) noexcept { return a; }
  constexpr Counted& operator+=(Counted b) noexcept { return *this = *this + b; }
  constexpr Counted& operator-=(Counted b) noexcept { return *this = *this - b; }
  constexpr Counted& operator*=(Counted b) noexcept { return *this = *this * b; }
  constexpr Counted& operator/=(Counted b) noexcept { return *this = *this / b; }

  friend constexpr bool operator<(Counted a, Counted b) noexcept {
    MRM_FLOPS_COUNT(cmp);
    return a.v_ < b.v_;
  }
  friend constexpr bool operator<=(Counted a, Counted b) noexcept {
    MRM_FLOPS_COUNT(cmp);
    return a.v_ <= b.v_;
  }
  friend constexpr bool operator>(Counted a, Counted b) noexcept {
    MRM_FLOPS_COUNT(cmp);
    return a.v_ > b.v_;
  }
  friend constexpr bool operator>=(Counted a, Counted b) noexcept {
    MRM_FLOPS_COUNT(cmp);
    return a.v_ >= b.v_;
  }
  friend constexpr bool operator==(Counted a, Counted b) noexcept {
    MRM_FLOPS_COUNT(cmp);
    return a.v_ == b.v_;
  }
  friend constexpr bool operator!=(Counted a, Counted b) noexcept {
    MRM_FLOPS_COUNT(cmp);
    return a.v_ != b.v_;
  }

 private:
  double v_ = 0.0;
};
static_assert(sizeof(Counted) == sizeof(double) && std::is_trivially_copyable_v<Counted>);

// The functions, found by argument-dependent lookup (Eigen's numext) and, below, as std::.
inline Counted abs(Counted x) noexcept { return std::abs(x.value()); }
inline Counted fabs(Counted x) noexcept { return std::abs(x.value()); }
inline Counted copysign(Counted x, Counted y) noexcept { return std::copysign(x.value(), y.value()); }
inline Counted sqrt(Counted x) noexcept {
  MRM_FLOPS_COUNT(sqrt);
  return std::sqrt(x.value());
}
inline Counted sin(Counted x) noexcept {
  MRM_FLOPS_COUNT(sin);
  return std::sin(x.value());
}
inline Counted cos(Counted x) noexcept {
  MRM_FLOPS_COUNT(cos);
  return std::cos(x.value());
}
inline Counted exp(Counted x) noexcept {
  MRM_FLOPS_COUNT(exp);
  return std::exp(x.value());
}
inline Counted tanh(Counted x) noexcept {
  MRM_FLOPS_COUNT(tanh);
  return std::tanh(x.value());
}
inline Counted pow(Counted x, Counted y) noexcept {
  MRM_FLOPS_COUNT(pow);
  return std::pow(x.value(), y.value());
}
inline Counted cbrt(Counted x) noexcept {
  MRM_FLOPS_COUNT(cbrt);
  return std::cbrt(x.value());
}
inline Counted log(Counted x) noexcept {
  MRM_FLOPS_COUNT(log);
  return std::log(x.value());
}
inline bool isfinite(Counted x) noexcept { return std::isfinite(x.value()); }
inline bool isnan(Counted x) noexcept { return std::isnan(x.value()); }
inline bool isinf(Counted x) noexcept { return std::isinf(x.value()); }

// Bitwise equality of the values (NaN equal to the same NaN; +0 and -0 different): not counted.
inline bool same_bits(Counted a, double b) noexcept {
  return std::bit_cast<std::uint64_t>(a.value()) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace mrm::flops

namespace std {  // NOLINT(cert-dcl58-cpp): bench/test-only, see the file comment
using mrm::flops::abs;
using mrm::flops::cbrt;
using mrm::flops::copysign;
using mrm::flops::cos;
using mrm::flops::exp;
using mrm::flops::fabs;
using mrm::flops::isfinite;
using mrm::flops::isinf;
using mrm::flops::isnan;
using mrm::flops::log;
using mrm::flops::pow;
using mrm::flops::sin;
using mrm::flops::sqrt;
using mrm::flops::tanh;

template <>
class numeric_limits<mrm::flops::Counted> {
  using C = mrm::flops::Counted;
  using D = numeric_limits<double>;

 public:
  static constexpr bool is_specialized = true;
  static constexpr bool is_signed = true;
  static constexpr bool is_integer = false;
  static constexpr bool is_exact = false;
  static constexpr bool has_infinity = true;
  static constexpr bool has_quiet_NaN = true;
  static constexpr int digits = D::digits;
  static constexpr int digits10 = D::digits10;
  static constexpr int max_digits10 = D::max_digits10;
  static constexpr int radix = D::radix;
  static constexpr C min() noexcept { return D::min(); }
  static constexpr C max() noexcept { return D::max(); }
  static constexpr C lowest() noexcept { return D::lowest(); }
  static constexpr C epsilon() noexcept { return D::epsilon(); }
  static constexpr C round_error() noexcept { return D::round_error(); }
  static constexpr C infinity() noexcept { return D::infinity(); }
  static constexpr C quiet_NaN() noexcept { return D::quiet_NaN(); }
  static constexpr C signaling_NaN() noexcept { return D::signaling_NaN(); }
  static constexpr C denorm_min() noexcept { return D::denorm_min(); }
};

}  // namespace std

namespace Eigen {
template <>
struct NumTraits<mrm::flops::Counted> : GenericNumTraits<mrm::flops::Counted> {
  using Real = mrm::flops::Counted;
  using NonInteger = mrm::flops::Counted;
  using Literal = mrm::flops::Counted;
  using Nested = mrm::flops::Counted;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 0,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1,
  };
  static inline Real epsilon() { return std::numeric_limits<double>::epsilon(); }
  static inline Real dummy_precision() { return 1e-12; }
  static inline Real highest() { return std::numeric_limits<double>::max(); }
  static inline Real lowest() { return std::numeric_limits<double>::lowest(); }
  static inline int digits10() { return std::numeric_limits<double>::digits10; }
};
}  // namespace Eigen

namespace mrm {
// The joint laws' precision-dependent constants: those of double (the values are double's).
template <>
struct Precision<flops::Counted> {
  static constexpr std::uint64_t kCbrtMagic = Precision<double>::kCbrtMagic;
  static constexpr flops::Counted kCbrtFastMin = Precision<double>::kCbrtFastMin;
  static constexpr flops::Counted kCbrtFastMax = Precision<double>::kCbrtFastMax;
  static constexpr flops::Counted kRbfRecurrenceExponentLimit = Precision<double>::kRbfRecurrenceExponentLimit;
  static constexpr flops::Counted kNegligibleNuTerm = Precision<double>::kNegligibleNuTerm;
};
}  // namespace mrm
