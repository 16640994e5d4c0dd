#pragma once
// The last step every joint law shares.
#include <cmath>

#include "mrm/controllers/scalar.hpp"

namespace mrm {

// A controller's last step: a finite command is issued; a non-finite one becomes 0 and false.
template <LawScalar Scalar>
inline bool accept_command(Scalar command, Scalar& u) noexcept {
  const bool finite = std::isfinite(command);
  u = finite ? command : Scalar(0);
  return finite;
}

}  // namespace mrm
