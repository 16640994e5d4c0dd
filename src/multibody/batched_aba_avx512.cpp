// The batched articulated-body kernels for avx512 (compiled with this instruction set and
// -ffp-contract=off: CMakeLists.txt; batched_aba_impl.hpp says why).
#include "batched_aba_impl.hpp"

namespace mrm::lanes::avx512 {

namespace {
void factor(const KernelArgs& a) noexcept { factor_blocks<xsimd::avx512f>(a); }
void solve(const KernelArgs& a) noexcept { solve_blocks<xsimd::avx512f>(a); }
}  // namespace

const Kernels kernels{static_cast<int>(xsimd::batch<double, xsimd::avx512f>::size), "avx512", &factor, &solve};

}  // namespace mrm::lanes::avx512
