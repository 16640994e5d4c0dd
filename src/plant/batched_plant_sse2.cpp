// The batched plant's lane arithmetic for sse2 (compiled with this instruction set and
// -ffp-contract=off: CMakeLists.txt; batched_plant_impl.hpp says why).
#include "batched_plant_impl.hpp"

namespace mrm::plant_lanes::sse2 {

const Kernels kernels = kernels_for<xsimd::sse2>("sse2");

}  // namespace mrm::plant_lanes::sse2
