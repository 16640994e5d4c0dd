#include "mrm/controllers/nftsmc.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "mrm/controllers/jtf_model.hpp"

namespace mrm {

const std::array<GainField<NftsmcGains>, 9>& NftsmcGains::fields() {
  using G = NftsmcGains;
  static const std::array<GainField<G>, 9> f = {{
      {"beta", &G::beta, ""},
      {"p", &G::p, ""},
      {"q", &G::q, ""},
      {"lambda", &G::lambda, ""},
      {"alpha", &G::alpha, ""},
      {"k", &G::k, "rad/s^2"},
      {"boundary_layer", &G::boundary_layer, "rad"},
      {"rotor_inertia", &G::rotor_inertia, "kg m^2"},
      {"gear_ratio", &G::gear_ratio, ""},
  }};
  return f;
}

GainProblem NftsmcGains::validate() const {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(beta)) return {"beta", "a finite number > 0", ""};
  if (!positive(p)) return {"p", "a finite number > 0", ""};
  if (!positive(q)) return {"q", "a finite number > 0", ""};
  // 1 < p/q < 2: the surface is terminal (p/q > 1 gives finite-time convergence on s = 0) and
  // the equivalent control has the nonnegative power 2 - p/q of de (nonsingular).
  if (!(p / q > 1.0 && p / q < 2.0)) return {"p", "1 < p/q < 2", "q"};
  if (!(std::isfinite(lambda) && lambda >= 1.0))
    return {"lambda", "a finite number >= 1 (|e|^(lambda-1) must not be singular at e = 0)", ""};
  if (!positive(alpha)) return {"alpha", "a finite number > 0", ""};
  if (!(std::isfinite(k) && k >= 0.0)) return {"k", "a finite number >= 0", ""};
  if (!positive(boundary_layer)) return {"boundary_layer", "a finite number > 0", ""};
  if (!positive(rotor_inertia)) return {"rotor_inertia", "a finite number > 0", ""};
  if (!positive(gear_ratio)) return {"gear_ratio", "a finite number > 0", ""};
  return {};
}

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

NftsmcJointController::NftsmcJointController(const NftsmcGains& gains, Switching switching)
    : gains_(gains), B_(jtf_input_gain(gains.rotor_inertia, gains.gear_ratio)), switching_{switching, gains.boundary_layer} {
  if (const GainProblem p = gains.validate()) throw std::invalid_argument("nftsmc: gain " + p.gain + ": " + p.expected);
}

void NftsmcJointController::reset(const JointSignals& initial) noexcept {
  s_ = nftsmc_surface(gains_, initial.q - initial.q_ref, initial.dq - initial.dq_ref);
}

ControlStatus NftsmcJointController::update(const JointSignals& in, double dt, double& u) noexcept {
  if (!(std::isfinite(dt) && dt > 0.0)) return ControlStatus::invalid_period;
  const double e = in.q - in.q_ref;
  const double de = in.dq - in.dq_ref;
  s_ = nftsmc_surface(gains_, e, de);
  const double a = in.ddq_ref + nftsmc_error_acceleration(gains_, e, de, switching_(s_));
  const double command = jtf_command(B_, in.tau_s, gains_.gear_ratio, a);
  if (!std::isfinite(command)) {
    u = 0.0;
    return ControlStatus::non_finite;
  }
  u = command;
  return ControlStatus::ok;
}

std::unique_ptr<ArmController> make_nftsmc_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  require_reference(spec, ctx.has_reference);
  const int n = ctx.model.dof();
  GainReader reader(spec, "nftsmc", n);
  std::vector<NftsmcGains> gains = defaults_with_module_motor<NftsmcGains>(ctx.model);
  reader.apply(NftsmcGains::fields(), gains);
  const Switching switching =
      reader.read_word("switching", {"sign", "saturation"}, "sign") == "sign" ? Switching::sign : Switching::saturation;
  reader.reject_unknown();
  for (int i = 0; i < n; ++i)
    if (const GainProblem p = gains[static_cast<std::size_t>(i)].validate()) reader.fail(p, i);
  std::vector<std::unique_ptr<JointController>> joints;
  for (int i = 0; i < n; ++i)
    joints.push_back(std::make_unique<NftsmcJointController>(gains[static_cast<std::size_t>(i)], switching));
  return std::make_unique<DecentralizedController>(std::move(joints));
}

}  // namespace mrm
