// The batched articulated-body kernels for avx2 (compiled with this instruction set and
// -ffp-contract=off: CMakeLists.txt; batched_aba_impl.hpp says why).
#include "batched_aba_impl.hpp"

namespace mrm::lanes::avx2 {

namespace {
void factor(const KernelArgs& a) noexcept { factor_blocks<xsimd::avx2>(a); }
void solve(const KernelArgs& a) noexcept { solve_blocks<xsimd::avx2>(a); }
}  // namespace

const Kernels kernels{static_cast<int>(xsimd::batch<double, xsimd::avx2>::size), "avx2", &factor, &solve};

}  // namespace mrm::lanes::avx2
