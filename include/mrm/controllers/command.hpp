#pragma once
// The last step every joint law shares.
#include <cmath>

namespace mrm {

// A controller's last step: a finite command is issued; a non-finite one becomes 0 and false.
inline bool accept_command(double command, double& u) noexcept {
  const bool finite = std::isfinite(command);
  u = finite ? command : 0.0;
  return finite;
}

}  // namespace mrm
