// The batched plant's lane arithmetic for avx512 (compiled with this instruction set and
// -ffp-contract=off: CMakeLists.txt; batched_plant_impl.hpp says why).
#include "batched_plant_impl.hpp"

namespace mrm::plant_lanes::avx512 {

const Kernels kernels = kernels_for<xsimd::avx512f>("avx512");

}  // namespace mrm::plant_lanes::avx512
