#pragma once
// The plant functions' door to PlantData's private state (not installed).
#include "mrm/plant/plant.hpp"

namespace mrm::detail {

struct PlantAccess {
  static PlantInternal& of(PlantData& pd) noexcept { return pd.internal_; }
};

inline PlantInternal& internal(PlantData& pd) noexcept { return PlantAccess::of(pd); }

}  // namespace mrm::detail
