// The thread-local memo of the expressions' math functions (math_memo.hpp).
#include "math_memo.hpp"

#include <cmath>
#include <cstring>

#include "../realtime_violation.hpp"

// The TLS model (tests build the memo into a dlopened library with the default model as well, to
// show that their allocation counter sees what __tls_get_addr allocates).
#ifndef MRM_MATH_MEMO_TLS_MODEL
#define MRM_MATH_MEMO_TLS_MODEL "initial-exec"
#endif

namespace mrm::detail {

namespace {

constexpr int kLog2Entries = 5;
static_assert(1 << kLog2Entries == kMathMemoEntries);

// Zero-initialised (.tbss, no constructor): every entry empty (MathFunction::none).
struct MathMemoTable {
  std::uint64_t argument[kMathMemoEntries];
  double value[kMathMemoEntries];
  MathFunction function[kMathMemoEntries];
};
static_assert(sizeof(MathMemoTable) == kMathMemoBytes);

[[gnu::tls_model(MRM_MATH_MEMO_TLS_MODEL)]] thread_local MathMemoTable tl_memo;

std::uint64_t bits_of(double x) noexcept {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Fibonacci hashing of the bits, offset by the function, so that sin(t) and cos(t) of one t
// usually take different entries.
unsigned slot(MathFunction f, std::uint64_t bits) noexcept {
  const std::uint64_t h = (bits + static_cast<std::uint64_t>(f) * 0x632BE59BD9B4E019ULL) * 0x9E3779B97F4A7C15ULL;
  return static_cast<unsigned>(h >> (64 - kLog2Entries));
}

template <MathFunction F>
double direct(double x) noexcept {
  if constexpr (F == MathFunction::sin) return std::sin(x);
  if constexpr (F == MathFunction::cos) return std::cos(x);
  if constexpr (F == MathFunction::tan) return std::tan(x);
  if constexpr (F == MathFunction::asin) return std::asin(x);
  if constexpr (F == MathFunction::acos) return std::acos(x);
  if constexpr (F == MathFunction::atan) return std::atan(x);
  if constexpr (F == MathFunction::sinh) return std::sinh(x);
  if constexpr (F == MathFunction::cosh) return std::cosh(x);
  if constexpr (F == MathFunction::tanh) return std::tanh(x);
  if constexpr (F == MathFunction::exp) return std::exp(x);
  if constexpr (F == MathFunction::log) return std::log(x);
  if constexpr (F == MathFunction::log10) return std::log10(x);
  static_assert(F != MathFunction::none);
}

}  // namespace

double math_direct(MathFunction f, double x) noexcept {
  switch (f) {
    case MathFunction::sin:
      return direct<MathFunction::sin>(x);
    case MathFunction::cos:
      return direct<MathFunction::cos>(x);
    case MathFunction::tan:
      return direct<MathFunction::tan>(x);
    case MathFunction::asin:
      return direct<MathFunction::asin>(x);
    case MathFunction::acos:
      return direct<MathFunction::acos>(x);
    case MathFunction::atan:
      return direct<MathFunction::atan>(x);
    case MathFunction::sinh:
      return direct<MathFunction::sinh>(x);
    case MathFunction::cosh:
      return direct<MathFunction::cosh>(x);
    case MathFunction::tanh:
      return direct<MathFunction::tanh>(x);
    case MathFunction::exp:
      return direct<MathFunction::exp>(x);
    case MathFunction::log:
      return direct<MathFunction::log>(x);
    case MathFunction::log10:
      return direct<MathFunction::log10>(x);
    case MathFunction::none:
      break;
  }
  return std::nan("");
}

namespace {
// A miss: computes and stores. Out of line, so that a hit saves no registers.
template <MathFunction F>
[[gnu::noinline]] double fill(double x, std::uint64_t bits, unsigned i) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  MathMemoTable& m = tl_memo;
  const double v = direct<F>(x);
  m.argument[i] = bits;
  m.value[i] = v;
  m.function[i] = F;
  return v;
}

}  // namespace

template <MathFunction F>
double math_memo(double x) noexcept {
  const std::uint64_t bits = bits_of(x);
  const MathMemoTable& m = tl_memo;
  const unsigned i = slot(F, bits);
  // One branch on both keys (not two): whether an entry of another function or another argument
  // is in the way varies from call to call, and a branch on that would be mispredicted often.
  const std::uint64_t differs =
      (m.argument[i] ^ bits) | (static_cast<std::uint64_t>(m.function[i]) ^ static_cast<std::uint64_t>(F));
  if (differs == 0) return m.value[i];
  return fill<F>(x, bits, i);
}

template double math_memo<MathFunction::sin>(double) noexcept;
template double math_memo<MathFunction::cos>(double) noexcept;
template double math_memo<MathFunction::tan>(double) noexcept;
template double math_memo<MathFunction::asin>(double) noexcept;
template double math_memo<MathFunction::acos>(double) noexcept;
template double math_memo<MathFunction::atan>(double) noexcept;
template double math_memo<MathFunction::sinh>(double) noexcept;
template double math_memo<MathFunction::cosh>(double) noexcept;
template double math_memo<MathFunction::tanh>(double) noexcept;
template double math_memo<MathFunction::exp>(double) noexcept;
template double math_memo<MathFunction::log>(double) noexcept;
template double math_memo<MathFunction::log10>(double) noexcept;

bool math_memo_holds(MathFunction f, double x) noexcept {
  const std::uint64_t bits = bits_of(x);
  const unsigned i = slot(f, bits);
  return f != MathFunction::none && tl_memo.function[i] == f && tl_memo.argument[i] == bits;
}

void clear_math_memo() noexcept {
  for (MathFunction& f : tl_memo.function) f = MathFunction::none;
}

}  // namespace mrm::detail
