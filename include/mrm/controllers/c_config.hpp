#pragma once
// The C interface's structs (joint_controller.h) from and to the C++ Gains and options: one list
// of field names per law (so the two directions cannot disagree), for the implementation of the
// C interface (src/controllers/joint_controller_c.cpp) and for what writes configs (the
// firmware exporter, the processor-in-the-loop link).
#include <cstddef>

#include "mrm/controllers/gains.hpp"
#include "mrm/controllers/joint_controller.h"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pd_jtf.hpp"
#include "mrm/controllers/pid_smc.hpp"

namespace mrm::c_config {

// The gains' field names, in the C structs' order (each also a name of Gains::fields()).
// clang-format off
#define MRM_NN_ITSMC_GAINS(X) \
  X(lambda) X(mu) X(nu) X(alpha1) X(alpha2) X(sigma) X(k1) X(k2) \
  X(rbf_width) X(rbf_centre_min) X(rbf_centre_max) X(p_width) X(p_centre_min) X(p_centre_max) \
  X(xi_f) X(xi_p) X(xi_gamma) X(psi) X(rotor_inertia) X(gear_ratio) \
  X(leakage) X(w_f_max) X(w_p_max) X(w_gamma_max) X(eps_max) X(boundary_layer)
#define MRM_PID_SMC_GAINS(X) X(kp) X(ki) X(kd) X(k_switch) X(boundary_layer) X(rotor_inertia) X(gear_ratio)
#define MRM_NFTSMC_GAINS(X) X(beta) X(p) X(q) X(lambda) X(alpha) X(k) X(boundary_layer) X(rotor_inertia) X(gear_ratio)
#define MRM_PD_JTF_GAINS(X) X(kp) X(kd) X(rotor_inertia) X(gear_ratio)
// clang-format on

#define MRM_C_CONFIG_COPY(name) to.name = from.name;
// Counts a list's fields: each adds one entry to an array (sizeof / 1 byte each).
#define MRM_C_CONFIG_COUNT(name) char{},
template <std::size_t N>
constexpr std::size_t count_fields(const char (&)[N]) {
  return N;
}

static_assert(count_fields({MRM_NN_ITSMC_GAINS(MRM_C_CONFIG_COUNT)}) == 26 &&
              sizeof(mrm_jc_nn_itsmc_gains) == 26 * sizeof(double));
static_assert(count_fields({MRM_PID_SMC_GAINS(MRM_C_CONFIG_COUNT)}) == 7 &&
              sizeof(mrm_jc_pid_smc_gains) == 7 * sizeof(double));
static_assert(count_fields({MRM_NFTSMC_GAINS(MRM_C_CONFIG_COUNT)}) == 9 &&
              sizeof(mrm_jc_nftsmc_gains) == 9 * sizeof(double));
static_assert(count_fields({MRM_PD_JTF_GAINS(MRM_C_CONFIG_COUNT)}) == 4 &&
              sizeof(mrm_jc_pd_jtf_gains) == 4 * sizeof(double));
// The byte layout the processor-in-the-loop link relies on (no padding, the same on every target).
static_assert(offsetof(mrm_jc_config, law) == 16 && sizeof(mrm_jc_config) == 16 + 26 * 8 + 8 * 4);

inline mrm_jc_nn_itsmc_gains to_c(const NnItsmcGains& from) noexcept {
  mrm_jc_nn_itsmc_gains to{};
  MRM_NN_ITSMC_GAINS(MRM_C_CONFIG_COPY)
  return to;
}
inline NnItsmcGains from_c(const mrm_jc_nn_itsmc_gains& from) noexcept {
  NnItsmcGains to;
  MRM_NN_ITSMC_GAINS(MRM_C_CONFIG_COPY)
  return to;
}
inline mrm_jc_pid_smc_gains to_c(const PidSmcGains& from) noexcept {
  mrm_jc_pid_smc_gains to{};
  MRM_PID_SMC_GAINS(MRM_C_CONFIG_COPY)
  return to;
}
inline PidSmcGains from_c(const mrm_jc_pid_smc_gains& from) noexcept {
  PidSmcGains to;
  MRM_PID_SMC_GAINS(MRM_C_CONFIG_COPY)
  return to;
}
inline mrm_jc_nftsmc_gains to_c(const NftsmcGains& from) noexcept {
  mrm_jc_nftsmc_gains to{};
  MRM_NFTSMC_GAINS(MRM_C_CONFIG_COPY)
  return to;
}
inline NftsmcGains from_c(const mrm_jc_nftsmc_gains& from) noexcept {
  NftsmcGains to;
  MRM_NFTSMC_GAINS(MRM_C_CONFIG_COPY)
  return to;
}
inline mrm_jc_pd_jtf_gains to_c(const PdJtfGains& from) noexcept {
  mrm_jc_pd_jtf_gains to{};
  MRM_PD_JTF_GAINS(MRM_C_CONFIG_COPY)
  return to;
}
inline PdJtfGains from_c(const mrm_jc_pd_jtf_gains& from) noexcept {
  PdJtfGains to;
  MRM_PD_JTF_GAINS(MRM_C_CONFIG_COPY)
  return to;
}

inline std::int32_t to_c(Switching s) noexcept {
  return s == Switching::sign ? MRM_JC_SWITCHING_SIGN : MRM_JC_SWITCHING_SATURATION;
}
inline mrm_jc_nn_itsmc_options to_c(const NnItsmcOptions& o) noexcept {
  mrm_jc_nn_itsmc_options c{};
  c.observer = o.observer;
  c.f_network = o.f_network;
  c.p_network = o.p_network;
  c.compensator = o.compensator;
  c.super_twisting = o.super_twisting;
  c.eps_adaptation = o.eps_adaptation;
  c.switching = to_c(o.switching);
  c.loop_resolution = o.loop_resolution == LoopResolution::manifold ? MRM_JC_LOOP_MANIFOLD : MRM_JC_LOOP_FULL;
  return c;
}

// The C options back, or a problem naming the field that holds a value the C header does not define.
inline GainCheck from_c(std::int32_t c, Switching& s) noexcept {
  if (c != MRM_JC_SWITCHING_SIGN && c != MRM_JC_SWITCHING_SATURATION)
    return {"switching", "MRM_JC_SWITCHING_SIGN (0) or MRM_JC_SWITCHING_SATURATION (1)", ""};
  s = c == MRM_JC_SWITCHING_SIGN ? Switching::sign : Switching::saturation;
  return {};
}
inline GainCheck from_c(const mrm_jc_nn_itsmc_options& c, NnItsmcOptions& o) noexcept {
  const struct {
    const char* name;
    std::int32_t value;
    bool NnItsmcOptions::*member;
  } flags[] = {{"options.observer", c.observer, &NnItsmcOptions::observer},
               {"options.f_network", c.f_network, &NnItsmcOptions::f_network},
               {"options.p_network", c.p_network, &NnItsmcOptions::p_network},
               {"options.compensator", c.compensator, &NnItsmcOptions::compensator},
               {"options.super_twisting", c.super_twisting, &NnItsmcOptions::super_twisting},
               {"options.eps_adaptation", c.eps_adaptation, &NnItsmcOptions::eps_adaptation}};
  for (const auto& f : flags) {
    if (f.value != 0 && f.value != 1) return {f.name, "0 (off) or 1 (on)", ""};
    o.*f.member = f.value == 1;
  }
  if (const GainCheck p = from_c(c.switching, o.switching)) return {"options.switching", p.expected, ""};
  if (c.loop_resolution != MRM_JC_LOOP_MANIFOLD && c.loop_resolution != MRM_JC_LOOP_FULL)
    return {"options.loop_resolution", "MRM_JC_LOOP_MANIFOLD (0) or MRM_JC_LOOP_FULL (1)", ""};
  o.loop_resolution = c.loop_resolution == MRM_JC_LOOP_MANIFOLD ? LoopResolution::manifold : LoopResolution::full;
  return {};
}

// A config of this header's ABI for a law: real_size is the caller's sizeof(mrm_jc_real), i.e.
// the target's precision (4: float, 8: double).
inline mrm_jc_config config_header(std::int32_t type, std::uint32_t real_size) noexcept {
  mrm_jc_config c{};
  c.abi_version = MRM_JC_ABI_VERSION;
  c.real_size = real_size;
  c.type = type;
  return c;
}

}  // namespace mrm::c_config
