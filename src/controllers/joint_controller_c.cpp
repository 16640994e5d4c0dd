// The C interface (mrm/controllers/joint_controller.h): the four laws' templates in the
// precision of mrm_jc_real, in the caller's storage. Compiled into mrm::controllers (double) and
// into the firmware (float for the Cortex-M4F, double for the Cortex-M7: firmware/). No
// exceptions, no allocation, no RTTI, no std::string.
#include "mrm/controllers/joint_controller.h"

#include <cstdint>
#include <new>
#include <type_traits>

#include "../realtime_violation.hpp"
#include "mrm/controllers/c_config.hpp"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pd_jtf.hpp"
#include "mrm/controllers/pid_smc.hpp"

namespace {

using Real = mrm_jc_real;
constexpr std::uint32_t kReady = 0x4A4D524Du;  // "MRMJ": init() succeeded

// What mrm_jc_controller's storage holds: a tag, the law's type and the law.
struct State {
  std::uint32_t tag;
  std::int32_t type;
  union {
    mrm::NnItsmcJoint<Real> nn_itsmc;
    mrm::PidSmcJoint<Real> pid_smc;
    mrm::NftsmcJoint<Real> nftsmc;
    mrm::PdJtfJoint<Real> pd_jtf;
  };
  State() noexcept : tag(0), type(0) {}  // no law yet: init() constructs the one it sets up
};
static_assert(std::is_trivially_destructible_v<mrm::NnItsmcJoint<Real>> &&
              std::is_trivially_destructible_v<mrm::PidSmcJoint<Real>> &&
              std::is_trivially_destructible_v<mrm::NftsmcJoint<Real>> &&
              std::is_trivially_destructible_v<mrm::PdJtfJoint<Real>>);
static_assert(sizeof(State) <= MRM_JC_STORAGE_BYTES, "raise MRM_JC_STORAGE_BYTES (and MRM_JC_ABI_VERSION)");
static_assert(alignof(State) <= alignof(mrm_jc_controller), "mrm_jc_controller's storage is not aligned enough");
// The C statuses that mirror ControlStatus.
static_assert(MRM_JC_OK == static_cast<int>(mrm::ControlStatus::ok) &&
              MRM_JC_INVALID_PERIOD == static_cast<int>(mrm::ControlStatus::invalid_period) &&
              MRM_JC_NON_FINITE == static_cast<int>(mrm::ControlStatus::non_finite) &&
              MRM_JC_FAILED == static_cast<int>(mrm::ControlStatus::failed));
// The signals are read as the C++ struct of the same precision.
static_assert(sizeof(mrm_jc_signals) == sizeof(mrm::BasicJointSignals<Real>) &&
              std::is_standard_layout_v<mrm::BasicJointSignals<Real>>);

State* ready_state(mrm_jc_controller* c) noexcept {
  if (!c) return nullptr;
  State* st = std::launder(reinterpret_cast<State*>(c->bytes));
  return st->tag == kReady ? st : nullptr;
}

mrm::BasicJointSignals<Real> signals_of(const mrm_jc_signals& s) noexcept {
  mrm::BasicJointSignals<Real> j;
  j.t = s.t;
  j.q = s.q;
  j.dq = s.dq;
  j.tau_s = s.tau_s;
  j.q_ref = s.q_ref;
  j.dq_ref = s.dq_ref;
  j.ddq_ref = s.ddq_ref;
  j.u_prev = s.u_prev;
  return j;
}

mrm_jc_status fail(mrm_jc_status status, const mrm::GainCheck& check, mrm_jc_problem* problem) noexcept {
  if (problem) *problem = {check.gain, check.expected, check.other};
  return status;
}

// Constructs the law of `type` in st and initialises it from the config.
mrm::GainCheck set_up(State& st, const mrm_jc_config& c, bool& bad_config) noexcept {
  namespace cc = mrm::c_config;
  bad_config = true;
  switch (c.type) {
    case MRM_JC_NN_ITSMC: {
      mrm::NnItsmcOptions options;
      if (const mrm::GainCheck p = cc::from_c(c.law.nn_itsmc.options, options)) return p;
      bad_config = false;
      return (new (&st.nn_itsmc) mrm::NnItsmcJoint<Real>())->init(cc::from_c(c.law.nn_itsmc.gains), options);
    }
    case MRM_JC_PID_SMC: {
      mrm::Switching switching = mrm::Switching::sign;
      if (const mrm::GainCheck p = cc::from_c(c.switching, switching)) return p;
      bad_config = false;
      return (new (&st.pid_smc) mrm::PidSmcJoint<Real>())->init(cc::from_c(c.law.pid_smc), switching);
    }
    case MRM_JC_NFTSMC: {
      mrm::Switching switching = mrm::Switching::sign;
      if (const mrm::GainCheck p = cc::from_c(c.switching, switching)) return p;
      bad_config = false;
      return (new (&st.nftsmc) mrm::NftsmcJoint<Real>())->init(cc::from_c(c.law.nftsmc), switching);
    }
    case MRM_JC_PD_JTF:
      bad_config = false;
      return (new (&st.pd_jtf) mrm::PdJtfJoint<Real>())->init(cc::from_c(c.law.pd_jtf));
    default:
      return {"type", "MRM_JC_NN_ITSMC (1), MRM_JC_PID_SMC (2), MRM_JC_NFTSMC (3) or MRM_JC_PD_JTF (4)", ""};
  }
}

}  // namespace

extern "C" {

mrm_jc_status mrm_jc_init(mrm_jc_controller* controller, const mrm_jc_config* config, mrm_jc_problem* problem) {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  if (problem) *problem = {"", "", ""};
  if (!controller) return fail(MRM_JC_NOT_READY, {"controller", "a controller to initialise (not NULL)", ""}, problem);
  State* st = new (controller->bytes) State();  // not ready until the end
  if (!config) return fail(MRM_JC_BAD_CONFIG, {"config", "a config (not NULL)", ""}, problem);
  if (config->abi_version != MRM_JC_ABI_VERSION)
    return fail(MRM_JC_BAD_CONFIG, {"abi_version", "MRM_JC_ABI_VERSION of this library's header", ""}, problem);
  if (config->real_size != sizeof(Real))
    return fail(MRM_JC_BAD_CONFIG,
                {"real_size",
                 sizeof(Real) == 4 ? "4: this library computes in float (MRM_JC_SINGLE_PRECISION)"
                                   : "8: this library computes in double (no MRM_JC_SINGLE_PRECISION)",
                 ""},
                problem);
  bool bad_config = false;
  if (const mrm::GainCheck p = set_up(*st, *config, bad_config))
    return fail(bad_config ? MRM_JC_BAD_CONFIG : MRM_JC_BAD_GAIN, p, problem);
  st->type = config->type;
  st->tag = kReady;
  return MRM_JC_OK;
}

mrm_jc_status mrm_jc_reset(mrm_jc_controller* controller, const mrm_jc_signals* initial) {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  State* st = ready_state(controller);
  if (!st || !initial) return MRM_JC_NOT_READY;
  const mrm::BasicJointSignals<Real> s = signals_of(*initial);
  switch (st->type) {
    case MRM_JC_NN_ITSMC:
      st->nn_itsmc.reset(s);
      break;
    case MRM_JC_PID_SMC:
      st->pid_smc.reset(s);
      break;
    case MRM_JC_NFTSMC:
      st->nftsmc.reset(s);
      break;
    default:
      st->pd_jtf.reset(s);
      break;
  }
  return MRM_JC_OK;
}

mrm_jc_status mrm_jc_update(mrm_jc_controller* controller, const mrm_jc_signals* in, mrm_jc_real dt, mrm_jc_real* u) {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  State* st = ready_state(controller);
  if (!st || !in || !u) return MRM_JC_NOT_READY;
  const mrm::BasicJointSignals<Real> s = signals_of(*in);
  mrm::ControlStatus status;
  switch (st->type) {
    case MRM_JC_NN_ITSMC:
      status = st->nn_itsmc.update(s, dt, *u);
      break;
    case MRM_JC_PID_SMC:
      status = st->pid_smc.update(s, dt, *u);
      break;
    case MRM_JC_NFTSMC:
      status = st->nftsmc.update(s, dt, *u);
      break;
    default:
      status = st->pd_jtf.update(s, dt, *u);
      break;
  }
  return static_cast<mrm_jc_status>(status);
}

}  // extern "C"
