#pragma once
// The Scalar of the joint laws' arithmetic: double on the host and a Cortex-M7, float on a
// Cortex-M4F (docs/embedded.md), and later perhaps a SIMD lane type; never an integer. A law's
// free function deduces its Scalar from its first argument and converts the others to it
// (Same<Scalar>), as the double-only functions accepted an int argument before.
#include <type_traits>

namespace mrm {

template <class T>
concept LawScalar = !std::is_integral_v<T>;

template <class T>
using Same = std::type_identity_t<T>;

}  // namespace mrm
