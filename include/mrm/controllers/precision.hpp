#pragma once
// The constants of the joint laws that depend on the precision of their arithmetic, in one place:
// the laws are templates on their Scalar (double on the host and the Cortex-M7, float on the
// Cortex-M4F, docs/embedded.md), and a constant chosen for double's 53-bit significand and its
// exponent range is not automatically right for float's 24 bits and its range of 2^+-126.
// Tolerances written as multiples of std::numeric_limits<Scalar>::epsilon() scale by themselves
// and are not listed here. The double values are the ones the host always used (its outputs
// do not change); each float value says why it is what it is.
#include <cstdint>

namespace mrm {

template <class Scalar>
struct Precision;

template <>
struct Precision<double> {
  // fast_cbrt() (sliding_math.hpp): the bit-pattern first guess and the magnitudes it handles;
  // outside them std::cbrt (y^3 and 2 y^3 + x must stay finite and 1/(3x) normal).
  static constexpr std::uint64_t kCbrtMagic = 0x2A9F7893782DA1CEull;
  static constexpr double kCbrtFastMin = 0x1p-1000;
  static constexpr double kCbrtFastMax = 0x1p+1000;
  // RbfBasis (rbf_network.hpp): the recurrence is used while every exponent stays above -limit;
  // it then agrees with the direct formula to ~1e-14 relative (tests/test_ctl_fast_paths.cpp).
  static constexpr double kRbfRecurrenceExponentLimit = 40.0;
  // The c-equation's rational solver (nn_itsmc_parts.hpp): below this e_a = nu |w|^(a2-1) the nu
  // term is far below half an ulp of |w| (2^-53) and the root is |w|.
  static constexpr double kNegligibleNuTerm = 0x1p-60;
};

template <>
struct Precision<float> {
  // float's first guess is fdlibm's s_cbrtf.c constant B1 = 709958130 for the 32-bit pattern
  // (within a few % of the root, like double's). The range keeps y^3, 2 y^3 + x (< 3 x) below
  // FLT_MAX = 2^128 and 1/(3x) above FLT_MIN = 2^-126 with margin: 2^+-100.
  static constexpr std::uint32_t kCbrtMagic = 709958130u;
  static constexpr float kCbrtFastMin = 0x1p-100f;
  static constexpr float kCbrtFastMax = 0x1p+100f;
  // The same 40: every activation of the recurrence is then >= e^-40 = 4e-18, far above FLT_MIN
  // (e^-87), so nothing underflows; both the recurrence and the direct formula lose about
  // |exponent| x eps of relative accuracy (<= 40 x 6e-8 = 2.4e-6 in float), and a smaller limit
  // would only send more inputs to the 5-exp direct formula.
  static constexpr float kRbfRecurrenceExponentLimit = 40.0f;
  // Half an ulp of float is 2^-24; the same margin of 2^-7 below it as double's 2^-60 below 2^-53.
  static constexpr float kNegligibleNuTerm = 0x1p-31f;
};

}  // namespace mrm
