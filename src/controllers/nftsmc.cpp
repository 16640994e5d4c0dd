// The host's nftsmc JointController: NftsmcJoint<double> (nftsmc.hpp) behind the virtual
// interface; the literal formulas of the surface and the law (the fast path's reference).
#include "mrm/controllers/nftsmc.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "../realtime_violation.hpp"

namespace mrm {

double nftsmc_surface(const NftsmcGains& g, double e, double de) noexcept {
  return e + sig(e, g.lambda) / g.alpha + sig(de, g.p / g.q) / g.beta;
}

double nftsmc_error_acceleration(const NftsmcGains& g, double e, double de, double sw_s) noexcept {
  const double r = g.p / g.q;
  // Only nonnegative powers: 2 - r > 0 and lambda - 1 >= 0, so de = 0 or e = 0 give finite values
  // (std::pow(0, 0) = 1 covers lambda = 1).
  const double e_weight = 1.0 + (g.lambda / g.alpha) * std::pow(std::abs(e), g.lambda - 1.0);
  return -(g.beta / r) * sig(de, 2.0 - r) * e_weight - g.k * sw_s;
}

NftsmcJointController::NftsmcJointController(const NftsmcGains& gains, Switching switching) {
  if (const GainProblem p = gains.validate()) throw std::invalid_argument("nftsmc: gain " + p.gain + ": " + p.expected);
  if (const GainCheck c = joint_.init(gains, switching))
    throw std::invalid_argument(std::string("nftsmc: gain ") + c.gain + ": " + c.expected);
}

void NftsmcJointController::reset(const JointSignals& initial) noexcept { joint_.reset(initial); }

ControlStatus NftsmcJointController::update(const JointSignals& in, double dt, double& u) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  return joint_.update(in, dt, u);
}

}  // namespace mrm
