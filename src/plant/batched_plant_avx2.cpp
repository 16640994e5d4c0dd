// The batched plant's lane arithmetic for avx2 (compiled with this instruction set and
// -ffp-contract=off: CMakeLists.txt; batched_plant_impl.hpp says why).
#include "batched_plant_impl.hpp"

namespace mrm::plant_lanes::avx2 {

const Kernels kernels = kernels_for<xsimd::avx2>("avx2");

}  // namespace mrm::plant_lanes::avx2
