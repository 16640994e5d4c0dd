// The math memo (src/plant/math_memo.cpp) in a shared object of its own, for
// tests/test_math_memo_realtime.cpp: a first lookup on a fresh thread in a dlopened library.
#include "plant/math_memo.hpp"

extern "C" __attribute__((visibility("default"))) double mrm_test_math_memo_sin(double x) {
  return mrm::detail::math_memo<mrm::detail::MathFunction::sin>(x);
}
