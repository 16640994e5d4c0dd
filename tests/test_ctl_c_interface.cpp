// The C interface (mrm/controllers/joint_controller.h) on the host, where it computes in double:
// the same commands as the C++ JointControllers bit for bit, and every way init(), reset() and
// update() refuse what they must (a status, and for init a problem naming the field).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "mrm/controllers/c_config.hpp"
#include "mrm/controllers/joint_controller.h"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pd_jtf.hpp"
#include "mrm/controllers/pid_smc.hpp"

using namespace mrm;

namespace {

mrm_jc_signals signals_at(int k) {
  const double t = k * 1e-4;
  mrm_jc_signals s{};
  s.t = t;
  s.q_ref = 0.6 * std::sin(1.5 * t) + 0.5 * std::sin(0.5 * t);
  s.dq_ref = 0.9 * std::cos(1.5 * t) + 0.25 * std::cos(0.5 * t);
  s.ddq_ref = -1.35 * std::sin(1.5 * t) - 0.125 * std::sin(0.5 * t);
  s.q = s.q_ref + 1e-3 * std::sin(70.0 * t);
  s.dq = s.dq_ref + 1e-2 * std::cos(70.0 * t);
  s.tau_s = 2.0 + 0.5 * std::sin(3.0 * t);
  return s;
}

JointSignals cpp(const mrm_jc_signals& s) {
  JointSignals j;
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

// Runs the C interface and the C++ controller side by side; every command must be equal.
void expect_same_commands(const mrm_jc_config& config, JointController& reference) {
  mrm_jc_controller c;
  mrm_jc_problem problem;
  ASSERT_EQ(mrm_jc_init(&c, &config, &problem), MRM_JC_OK) << problem.gain << ": " << problem.expected;
  double u_c = 0.0, u_cpp = 0.0;
  for (int k = 0; k < 5000; ++k) {
    mrm_jc_signals s = signals_at(k);
    s.u_prev = u_c;
    if (k == 0) {
      ASSERT_EQ(mrm_jc_reset(&c, &s), MRM_JC_OK);
      reference.reset(cpp(s));
    }
    ASSERT_EQ(mrm_jc_update(&c, &s, 1e-4, &u_c), MRM_JC_OK);
    ASSERT_EQ(reference.update(cpp(s), 1e-4, u_cpp), ControlStatus::ok);
    ASSERT_EQ(u_c, u_cpp) << "step " << k;
  }
}

mrm_jc_config nn_itsmc_config(const NnItsmcGains& g, const NnItsmcOptions& o) {
  mrm_jc_config c = c_config::config_header(MRM_JC_NN_ITSMC, sizeof(mrm_jc_real));
  c.law.nn_itsmc.gains = c_config::to_c(g);
  c.law.nn_itsmc.options = c_config::to_c(o);
  return c;
}

std::string init_problem(const mrm_jc_config& config, mrm_jc_status expected_status) {
  mrm_jc_controller c;
  mrm_jc_problem problem;
  EXPECT_EQ(mrm_jc_init(&c, &config, &problem), expected_status);
  mrm_jc_signals s = signals_at(0);
  double u = 7.0;
  EXPECT_EQ(mrm_jc_update(&c, &s, 1e-4, &u), MRM_JC_NOT_READY);  // a failed init leaves it not ready
  EXPECT_EQ(u, 7.0);
  return std::string(problem.gain) + ": " + problem.expected;
}

}  // namespace

TEST(CtlCInterface, GivesTheCppControllersCommandsBitForBit) {
  {
    NnItsmcOptions o;
    o.switching = Switching::saturation;
    NnItsmcJointController ref(NnItsmcGains{}, o);
    expect_same_commands(nn_itsmc_config(NnItsmcGains{}, o), ref);
  }
  {
    NnItsmcOptions o;
    o.loop_resolution = LoopResolution::full;
    o.observer = false;
    NnItsmcJointController ref(NnItsmcGains::paper(), o);
    expect_same_commands(nn_itsmc_config(NnItsmcGains::paper(), o), ref);
  }
  {
    PidSmcJointController ref(PidSmcGains{}, Switching::saturation);
    mrm_jc_config c = c_config::config_header(MRM_JC_PID_SMC, sizeof(mrm_jc_real));
    c.switching = MRM_JC_SWITCHING_SATURATION;
    c.law.pid_smc = c_config::to_c(PidSmcGains{});
    expect_same_commands(c, ref);
  }
  {
    NftsmcJointController ref(NftsmcGains::paper(), Switching::sign);
    mrm_jc_config c = c_config::config_header(MRM_JC_NFTSMC, sizeof(mrm_jc_real));
    c.law.nftsmc = c_config::to_c(NftsmcGains::paper());
    expect_same_commands(c, ref);
  }
  {
    PdJtfJointController ref(PdJtfGains{});
    mrm_jc_config c = c_config::config_header(MRM_JC_PD_JTF, sizeof(mrm_jc_real));
    c.law.pd_jtf = c_config::to_c(PdJtfGains{});
    expect_same_commands(c, ref);
  }
}

TEST(CtlCInterface, TheStructsHoldEveryGainByName) {
  // Every gain of a Gains struct survives to_c and from_c with its own value (distinct values,
  // so that two swapped fields would show).
  NnItsmcGains g;
  double v = 1.0;
  for (const auto& f : NnItsmcGains::fields()) g.*f.member = (v += 0.25);
  const NnItsmcGains back = c_config::from_c(c_config::to_c(g));
  for (const auto& f : NnItsmcGains::fields()) EXPECT_EQ(back.*f.member, g.*f.member) << f.name;
  // And each field sits where its name says: the C struct's lambda is the first double, etc.
  const mrm_jc_nn_itsmc_gains c = c_config::to_c(g);
  EXPECT_EQ(c.lambda, g.lambda);
  EXPECT_EQ(c.alpha2, g.alpha2);
  EXPECT_EQ(c.boundary_layer, g.boundary_layer);
  EXPECT_EQ(c.eps_max, g.eps_max);
  PidSmcGains p;
  v = 1.0;
  for (const auto& f : PidSmcGains::fields()) p.*f.member = (v += 0.5);
  const PidSmcGains pb = c_config::from_c(c_config::to_c(p));
  for (const auto& f : PidSmcGains::fields()) EXPECT_EQ(pb.*f.member, p.*f.member) << f.name;
  NftsmcGains n;
  v = 1.0;
  for (const auto& f : NftsmcGains::fields()) n.*f.member = (v += 0.5);
  const NftsmcGains nb = c_config::from_c(c_config::to_c(n));
  for (const auto& f : NftsmcGains::fields()) EXPECT_EQ(nb.*f.member, n.*f.member) << f.name;
  PdJtfGains d;
  v = 1.0;
  for (const auto& f : PdJtfGains::fields()) d.*f.member = (v += 0.5);
  const PdJtfGains db = c_config::from_c(c_config::to_c(d));
  for (const auto& f : PdJtfGains::fields()) EXPECT_EQ(db.*f.member, d.*f.member) << f.name;
}

TEST(CtlCInterface, InitRefusesWhatItMust) {
  const mrm_jc_config good = nn_itsmc_config(NnItsmcGains{}, NnItsmcOptions{});
  {
    mrm_jc_controller c;
    EXPECT_EQ(mrm_jc_init(&c, &good, nullptr), MRM_JC_OK);  // problem may be NULL
  }
  mrm_jc_config bad = good;
  bad.abi_version = MRM_JC_ABI_VERSION + 1;
  EXPECT_EQ(init_problem(bad, MRM_JC_BAD_CONFIG), "abi_version: MRM_JC_ABI_VERSION of this library's header");
  bad = good;
  bad.real_size = 4;
  EXPECT_EQ(init_problem(bad, MRM_JC_BAD_CONFIG),
            "real_size: 8: this library computes in double (no MRM_JC_SINGLE_PRECISION)");
  bad = good;
  bad.type = 9;
  EXPECT_EQ(init_problem(bad, MRM_JC_BAD_CONFIG).substr(0, 6), "type: ");
  bad = good;
  bad.law.nn_itsmc.options.observer = 2;
  EXPECT_EQ(init_problem(bad, MRM_JC_BAD_CONFIG), "options.observer: 0 (off) or 1 (on)");
  bad = good;
  bad.law.nn_itsmc.options.switching = 5;
  EXPECT_EQ(init_problem(bad, MRM_JC_BAD_CONFIG).substr(0, 19), "options.switching: ");
  bad = good;
  bad.law.nn_itsmc.options.loop_resolution = -1;
  EXPECT_EQ(init_problem(bad, MRM_JC_BAD_CONFIG).substr(0, 25), "options.loop_resolution: ");
  bad = good;
  bad.law.nn_itsmc.gains.alpha2 = 2.5;
  EXPECT_EQ(init_problem(bad, MRM_JC_BAD_GAIN), "alpha2: 1 < alpha2 < 2 (Eq. 9)");
  mrm_jc_config pid = c_config::config_header(MRM_JC_PID_SMC, sizeof(mrm_jc_real));
  pid.law.pid_smc = c_config::to_c(PidSmcGains{});
  pid.switching = 3;
  EXPECT_EQ(init_problem(pid, MRM_JC_BAD_CONFIG).substr(0, 11), "switching: ");
  pid.switching = MRM_JC_SWITCHING_SIGN;
  pid.law.pid_smc.kd = 0.0;
  EXPECT_EQ(init_problem(pid, MRM_JC_BAD_GAIN), "kd: a finite number > 0 (the law divides by kd)");
  mrm_jc_config nft = c_config::config_header(MRM_JC_NFTSMC, sizeof(mrm_jc_real));
  nft.law.nftsmc = c_config::to_c(NftsmcGains{});
  nft.law.nftsmc.q = 1.0;  // p/q = 5
  EXPECT_EQ(init_problem(nft, MRM_JC_BAD_GAIN), "p: 1 < p/q < 2");
  mrm_jc_controller c;
  mrm_jc_problem problem;
  EXPECT_EQ(mrm_jc_init(&c, nullptr, &problem), MRM_JC_BAD_CONFIG);
  EXPECT_EQ(std::string(problem.gain), "config");
  EXPECT_EQ(mrm_jc_init(nullptr, &good, &problem), MRM_JC_NOT_READY);
}

TEST(CtlCInterface, ResetAndUpdateNeedAReadyController) {
  mrm_jc_controller zeroed;
  std::memset(&zeroed, 0, sizeof zeroed);  // a static, never initialised
  mrm_jc_signals s = signals_at(0);
  double u = 1.0;
  EXPECT_EQ(mrm_jc_reset(&zeroed, &s), MRM_JC_NOT_READY);
  EXPECT_EQ(mrm_jc_update(&zeroed, &s, 1e-4, &u), MRM_JC_NOT_READY);
  EXPECT_EQ(mrm_jc_update(nullptr, &s, 1e-4, &u), MRM_JC_NOT_READY);
  mrm_jc_controller c;
  const mrm_jc_config config = nn_itsmc_config(NnItsmcGains{}, NnItsmcOptions{});
  ASSERT_EQ(mrm_jc_init(&c, &config, nullptr), MRM_JC_OK);
  EXPECT_EQ(mrm_jc_update(&c, nullptr, 1e-4, &u), MRM_JC_NOT_READY);
  EXPECT_EQ(mrm_jc_update(&c, &s, 1e-4, nullptr), MRM_JC_NOT_READY);
  EXPECT_EQ(mrm_jc_reset(&c, &s), MRM_JC_OK);
  // The laws' own statuses come through: a bad period leaves u as it was, NaN gives 0.
  EXPECT_EQ(mrm_jc_update(&c, &s, 0.0, &u), MRM_JC_INVALID_PERIOD);
  EXPECT_EQ(u, 1.0);
  s.q = std::nan("");
  EXPECT_EQ(mrm_jc_update(&c, &s, 1e-4, &u), MRM_JC_NON_FINITE);
  EXPECT_EQ(u, 0.0);
}
