#pragma once
// A memo of the pure one-argument math functions that user expressions call (sin, cos, exp,
// tanh, ...), shared by every expression evaluated on the calling thread: the disturbance and
// fault expressions of every joint, the reference's samples, and every lane of a lockstep batch
// (all at the same t) compute sin(t) once per distinct t instead of once per expression.
//
// A pure-function cache: an entry is keyed on the function and the argument's 64 bits (not its
// value: -0.0 and 0.0, NaNs of other payloads are other arguments), and a miss computes the same
// C library call as muParser's built-in (std::sin for sin, ...), so every value is bitwise what the
// built-in gives. Direct-mapped, kMathMemoEntries entries indexed by a hash of (function, bits): a
// collision only costs a call.
//
// Real-time: a lookup never allocates, locks, throws or prints. The table is thread_local with the
// initial-exec TLS model: in a shared object (the Python module) the default model would reach it
// through __tls_get_addr, which allocates a thread's block at its first access; initial-exec puts
// it in the static TLS block that every thread gets at creation (a dlopened library has a few
// hundred bytes of it, hence the small table: kMathMemoBytes).
#include <cstddef>
#include <cstdint>

namespace mu {
class Parser;
}

namespace mrm::detail {

// muParser's built-ins that are one call of a C library function of one argument. Not memoised:
// sqrt (one instruction), abs, sign, rint (arithmetic), log2, asinh, acosh, atanh (muParser
// computes them from several calls), atan2 and the functions of several arguments.
// (log and ln are muParser's one function, std::log: one entry serves both names.)
enum class MathFunction : std::uint8_t { none = 0, sin, cos, tan, asin, acos, atan, sinh, cosh, tanh, exp, log, log10 };

inline constexpr int kMathMemoEntries = 32;  // a power of two
// The thread-local bytes: the arguments' bits, the values, the functions (none: empty).
inline constexpr std::size_t kMathMemoBytes = kMathMemoEntries * (sizeof(std::uint64_t) + sizeof(double) + 1);

// The C library's value, std::sin(x) for MathFunction::sin etc.: what muParser's built-in returns.
double math_direct(MathFunction f, double x) noexcept;

// The same bits as math_direct(F, x): from the calling thread's memo when it holds (F, x's bits),
// else computed and stored. Instantiated for every function but none (math_memo.cpp).
template <MathFunction F>
double math_memo(double x) noexcept;

// Whether the calling thread's memo holds (f, x's bits) (tests: that expressions go through it).
bool math_memo_holds(MathFunction f, double x) noexcept;
// Empties the calling thread's memo (tests).
void clear_math_memo() noexcept;

// Redefines muParser's built-ins of the memoised functions in `parser` by the memo's (same names,
// constant folding kept). Defined in expression.cpp, beside the parser that every Expression copies.
void define_math_memo_functions(mu::Parser& parser);

}  // namespace mrm::detail
