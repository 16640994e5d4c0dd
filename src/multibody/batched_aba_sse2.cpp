// The batched articulated-body kernels for sse2 (compiled with this instruction set and
// -ffp-contract=off: CMakeLists.txt; batched_aba_impl.hpp says why).
#include "batched_aba_impl.hpp"

namespace mrm::lanes::sse2 {

namespace {
void factor(const KernelArgs& a) noexcept { factor_blocks<xsimd::sse2>(a); }
void solve(const KernelArgs& a) noexcept { solve_blocks<xsimd::sse2>(a); }
}  // namespace

const Kernels kernels{static_cast<int>(xsimd::batch<double, xsimd::sse2>::size), "sse2", &factor, &solve};

}  // namespace mrm::lanes::sse2
