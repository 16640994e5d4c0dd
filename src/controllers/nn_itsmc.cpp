#include "mrm/controllers/nn_itsmc.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "../realtime_violation.hpp"
#include "mrm/controllers/command.hpp"

namespace mrm {

namespace {

constexpr std::array<const char*, 10> kDiagnostics = {"s",     "chi",       "chi_dot_cmd", "omega_hat", "f_hat",
                                                      "p_hat", "gamma_hat", "eps_hat",     "xi",        "integral"};

bool positive_finite(double x) { return x > 0.0 && std::isfinite(x); }
bool non_negative_finite(double x) { return x >= 0.0 && std::isfinite(x); }

}  // namespace

const std::array<GainField<NnItsmcGains>, 26>& NnItsmcGains::fields() {
  using G = NnItsmcGains;
  static const std::array<GainField<G>, 26> f = {{
      {"lambda", &G::lambda, "1/s"},
      {"mu", &G::mu, ""},
      {"nu", &G::nu, ""},
      {"alpha1", &G::alpha1, ""},
      {"alpha2", &G::alpha2, ""},
      {"sigma", &G::sigma, "1/s"},
      {"k1", &G::k1, ""},
      {"k2", &G::k2, ""},
      {"rbf_width", &G::rbf_width, ""},
      {"rbf_centre_min", &G::rbf_centre_min, ""},
      {"rbf_centre_max", &G::rbf_centre_max, ""},
      {"p_width", &G::p_width, "rad/s"},
      {"p_centre_min", &G::p_centre_min, "rad/s"},
      {"p_centre_max", &G::p_centre_max, "rad/s"},
      {"xi_f", &G::xi_f, ""},
      {"xi_p", &G::xi_p, ""},
      {"xi_gamma", &G::xi_gamma, ""},
      {"psi", &G::psi, ""},
      {"rotor_inertia", &G::rotor_inertia, "kg m^2"},
      {"gear_ratio", &G::gear_ratio, ""},
      {"leakage", &G::leakage, "1/s"},
      {"w_f_max", &G::w_f_max, "rad/s^2"},
      {"w_p_max", &G::w_p_max, "rad/s^2"},
      {"w_gamma_max", &G::w_gamma_max, "N m"},
      {"eps_max", &G::eps_max, "rad/s^2"},
      {"boundary_layer", &G::boundary_layer, "rad/s"},
  }};
  return f;
}

NnItsmcGains NnItsmcGains::paper() {
  constexpr double kNoBound = std::numeric_limits<double>::infinity();
  NnItsmcGains g;
  g.alpha1 = 3.0;
  g.p_width = 3.0;  // the one layout of all three networks: centres [-2 -1 0 1 2], width 3
  g.p_centre_min = -2.0;
  g.p_centre_max = 2.0;
  g.xi_f = 0.003;
  g.xi_p = 500.0;
  g.leakage = 0.0;
  g.w_f_max = g.w_p_max = g.w_gamma_max = g.eps_max = kNoBound;
  return g;
}

GainProblem NnItsmcGains::validate() const {
  struct Named {
    const char* name;
    double value;
  };
  const Named positives[] = {{"lambda", lambda},
                             {"mu", mu},
                             {"nu", nu},
                             {"sigma", sigma},
                             {"k1", k1},
                             {"k2", k2},
                             {"rbf_width", rbf_width},
                             {"p_width", p_width},
                             {"rotor_inertia", rotor_inertia},
                             {"gear_ratio", gear_ratio},
                             {"boundary_layer", boundary_layer}};
  for (const auto& p : positives)
    if (!positive_finite(p.value)) return {p.name, "a finite number > 0", ""};
  const Named rates[] = {{"xi_f", xi_f}, {"xi_p", xi_p}, {"xi_gamma", xi_gamma}, {"psi", psi}, {"leakage", leakage}};
  for (const auto& r : rates)
    if (!non_negative_finite(r.value)) return {r.name, "a finite number >= 0", ""};
  if (!(alpha2 > 1.0 && alpha2 < 2.0)) return {"alpha2", "1 < alpha2 < 2 (Eq. 9)", ""};
  if (!positive_finite(alpha1)) return {"alpha1", "a finite number > 0", ""};
  if (!std::isfinite(rbf_centre_min)) return {"rbf_centre_min", "a finite number", ""};
  if (!(rbf_centre_max > rbf_centre_min) || !std::isfinite(rbf_centre_max))
    return {"rbf_centre_max", "a finite number > rbf_centre_min", "rbf_centre_min"};
  if (!std::isfinite(p_centre_min)) return {"p_centre_min", "a finite number", ""};
  if (!(p_centre_max > p_centre_min) || !std::isfinite(p_centre_max))
    return {"p_centre_max", "a finite number > p_centre_min", "p_centre_min"};
  const Named bounds[] = {
      {"w_f_max", w_f_max}, {"w_p_max", w_p_max}, {"w_gamma_max", w_gamma_max}, {"eps_max", eps_max}};
  for (const auto& b : bounds)  // +inf (no projection) passes
    if (!(b.value > 0.0)) return {b.name, "a number > 0 (for no bound: preset paper, and leave the gain out)", ""};
  return {};
}

namespace {
const NnItsmcGains& checked(const NnItsmcGains& g) {
  if (const GainProblem p = g.validate()) throw std::invalid_argument("nn_itsmc: gain " + p.gain + ": " + p.expected);
  return g;
}
}  // namespace

NnItsmcJointController::NnItsmcJointController(const NnItsmcGains& gains, const NnItsmcOptions& options)
    : gains_(checked(gains)),
      options_(options),
      B_(1.0 / (gains.rotor_inertia * gains.gear_ratio)),
      alpha1_(gains.alpha1),
      alpha2_(gains.alpha2),
      switching_{options.switching, gains.boundary_layer},
      f_net_(RbfBasis<2>::diagonal(gains.rbf_centre_min, gains.rbf_centre_max, gains.rbf_width)),
      p_net_(RbfBasis<1>::diagonal(gains.p_centre_min, gains.p_centre_max, gains.p_width)),
      gamma_net_(RbfBasis<2>::diagonal(gains.rbf_centre_min, gains.rbf_centre_max, gains.rbf_width)),
      observer_(gains.sigma),
      twisting_(gains.k1, gains.k2) {}

void NnItsmcJointController::reset(const JointSignals& initial) noexcept {
  surface_.reset();
  f_net_.reset();
  p_net_.reset();
  gamma_net_.reset();
  twisting_.reset();
  eps_hat_ = 0.0;
  chi_ = itsmc::filtered_error_eq7(initial.q - initial.q_ref, initial.dq - initial.dq_ref, gains_.lambda);
  s_ = surface_.sliding_variable(chi_);
  // Omega_hat(0) = 0; non-finite initial signals must not poison the observer state for good.
  observer_.reset(std::isfinite(s_) ? s_ : 0.0);
  chi_dot_cmd_ = f_hat_ = p_hat_ = gamma_hat_ = omega_hat_ = 0.0;
}

ControlStatus NnItsmcJointController::update(const JointSignals& in, double dt, double& u) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  if (!(std::isfinite(dt) && dt > 0.0)) return ControlStatus::invalid_period;
  const NnItsmcGains& g = gains_;

  // 1. Surface and estimates from the signals and states at t_k.
  const double e = in.q - in.q_ref;
  const double de = in.dq - in.dq_ref;
  chi_ = itsmc::filtered_error_eq7(e, de, g.lambda);
  s_ = surface_.sliding_variable(chi_);
  const double sw_s = switching_(s_);
  f_hat_ = options_.f_network ? f_net_.estimate(Eigen::Vector2d(in.q, in.dq)) : 0.0;
  p_hat_ = options_.p_network ? p_net_.estimate(Eigen::Matrix<double, 1, 1>(std::abs(s_))) : 0.0;
  gamma_hat_ = options_.compensator ? gamma_net_.estimate(Eigen::Vector2d(in.q_ref, in.dq_ref)) : 0.0;
  omega_hat_ = options_.observer ? observer_.estimate(s_) : 0.0;
  const double eps_hat = options_.eps_adaptation ? eps_hat_ : 0.0;
  const double twisting = options_.super_twisting ? twisting_.term(s_) : 0.0;

  // 2. The chi_dot the law asks for, and the command (Eq. 25-27, decisions (a), (b)).
  const double sig_a1_chi = alpha1_.sig(chi_);                 // sig^a1(chi), shared by w, Eq. 9 and Eq. 17
  const double robust = (p_hat_ + eps_hat) * sw_s + twisting;  // rad/s^2
  double command = 0.0;
  itsmc::ChiDotCommand cmd;
  if (options_.loop_resolution == LoopResolution::manifold) {
    cmd = itsmc::solve_chi_dot_command(itsmc::chi_dot_demand_from_power(sig_a1_chi, 0.0, 0.0, 0.0, 0.0, g.mu), g.nu,
                                       alpha2_);
    chi_dot_cmd_ = cmd.c;
    command = itsmc::control_law_eq25_manifold(B_, in.tau_s, g.gear_ratio, gamma_hat_, in.ddq_ref, g.lambda, de,
                                               chi_dot_cmd_, f_hat_, omega_hat_, robust);
  } else {
    cmd = itsmc::solve_chi_dot_command(
        itsmc::chi_dot_demand_from_power(sig_a1_chi, sw_s, p_hat_, eps_hat, twisting, g.mu), g.nu, alpha2_);
    chi_dot_cmd_ = cmd.c;
    command = itsmc::control_law_eq25(B_, in.tau_s, g.gear_ratio, gamma_hat_, in.ddq_ref, g.lambda, de, chi_dot_cmd_,
                                      f_hat_, omega_hat_);
  }
  // sig^a2(c), from the solver (Eq. 9 and 17 use the same c).
  const itsmc::SurfacePowers powers{sig_a1_chi, std::copysign(cmd.abs_pow_a2, cmd.c)};
  if (!accept_command(command, u)) return ControlStatus::non_finite;

  // 3. Advance every enabled state to t_{k+1} (explicit Euler, values at t_k, the command u).
  surface_.advance(dt, itsmc::surface_integrand_eq9(powers, g.mu, g.nu));
  if (options_.observer) {
    // Decision (c): B tau with tau = u + Gamma_hat, the controller's own command plus its own
    // saturation estimate (the applied torque is not measured).
    const double bracket = itsmc::observer_bracket_eq17(B_, u + gamma_hat_, p_hat_, sw_s, in.tau_s, g.gear_ratio,
                                                        f_hat_, in.ddq_ref, g.lambda, de, g.mu, g.nu, powers);
    observer_.advance(dt, bracket, omega_hat_);
  }
  if (options_.f_network)
    f_net_.adapt(itsmc::weight_rate_f_eq29(g.xi_f, s_, f_net_.activations()), g.leakage, g.w_f_max, dt);
  if (options_.p_network)
    p_net_.adapt(itsmc::weight_rate_p_eq30(g.xi_p, s_, p_net_.activations()), g.leakage, g.w_p_max, dt);
  if (options_.compensator)
    gamma_net_.adapt(itsmc::weight_rate_gamma_eq31(g.xi_gamma, B_, s_, gamma_net_.activations()), g.leakage,
                     g.w_gamma_max, dt);
  if (options_.eps_adaptation)
    eps_hat_ =
        itsmc::euler_step_with_leakage(eps_hat_, itsmc::switching_bound_rate_eq32(g.psi, s_), g.leakage, g.eps_max, dt);
  if (options_.super_twisting) twisting_.advance(dt, sw_s);
  return ControlStatus::ok;
}

int NnItsmcJointController::diagnostic_count() const noexcept { return static_cast<int>(kDiagnostics.size()); }

const char* NnItsmcJointController::diagnostic_name(int k) const noexcept {
  return k >= 0 && k < diagnostic_count() ? kDiagnostics[static_cast<std::size_t>(k)] : "";
}

double NnItsmcJointController::diagnostic(int k) const noexcept {
  switch (k) {
    case 0:
      return s_;
    case 1:
      return chi_;
    case 2:
      return chi_dot_cmd_;
    case 3:
      return omega_hat_;
    case 4:
      return f_hat_;
    case 5:
      return p_hat_;
    case 6:
      return gamma_hat_;
    case 7:
      return options_.eps_adaptation ? eps_hat_ : 0.0;
    case 8:
      return options_.super_twisting ? twisting_.xi() : 0.0;
    case 9:
      return surface_.integral();
    default:
      return 0.0;
  }
}

}  // namespace mrm
