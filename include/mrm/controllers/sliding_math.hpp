#pragma once
// Scalar helpers shared by the sliding-mode controllers. All noexcept, no allocation; NaN in,
// NaN out (so that a non-finite signal is never silently turned into a 0 and reaches the
// controller's finiteness check).
#include <cmath>

namespace mrm {

// Paper Eq. (28): sgn(x) = 1 if x > 0, 0 if x = 0, -1 if x < 0 (NaN stays NaN).
inline double sgn(double x) noexcept { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : x); }

// sig^a(x) = |x|^a sgn(x): the odd extension of a fractional power, used wherever the paper
// writes x^a for a signed x (Eq. 9, 10, 17, 26, 27), so that no fractional power ever meets a
// negative number.
inline double sig(double x, double a) noexcept { return std::copysign(std::pow(std::abs(x), a), x); }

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
