// After construction, reset() and update() of every controller allocate nothing, lock nothing,
// print nothing and throw nothing. "Every controller" is the factory's list (controller_types()):
// a new controller type is covered without editing this file. Counted at the C library level
// (realtime_counter.hpp: malloc and friends, so Eigen's allocations are seen; mutexes; writes;
// throws). scripts/check_realtime_tests.sh shows these tests fail when an allocation is added.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "mrm/controllers/c_config.hpp"
#include "mrm/controllers/joint_controller.h"
#include "mrm/core/input_error.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "realtime_counter.hpp"
#include "test_ctl_support.hpp"

namespace rt = mrm::test_support::rt;

using namespace mrm;
using namespace mrm::ctl_test;

namespace {

// A spec make_controller() can build for `type` with its default gains (open_loop has no
// defaults: it needs its torque expressions).
ControllerSpec buildable_spec(const std::string& type) {
  ControllerSpec s = spec_of(type);
  if (type == "open_loop") s.torque = {"0.05*sin(3*t)", "0.08*sin(2*t+1.5708)", "0.03*sin(5*t+0.5)"};
  if (type == "plugin") {  // the plugin tests' library, in build/plugins beside mrm-ftc (tests/CMakeLists.txt)
    const std::string cli = MRM_CLI;
    s.library = cli.substr(0, cli.rfind('/')) + "/plugins/libmrm_test_plugin.so";
  }
  return s;
}

// Runs reset() and `steps` updates (with valid, invalid-period and non-finite inputs) inside a
// counted region.
rt::Counts counts_while_running(ArmController& c, int steps) {
  const int n = c.dof();
  Eigen::VectorXd q(n), dq(n), tau_s(n), qr(n), dqr(n), ddqr(n), u(n);
  q.setConstant(0.1);
  dq.setZero();
  tau_s.setConstant(0.5);
  qr.setZero();
  dqr.setZero();
  ddqr.setZero();
  rt::start();
  {
    ArmSignals in{0.0, q, dq, tau_s, qr, dqr, ddqr};
    c.reset(in);
    for (int k = 0; k < steps; ++k) {
      const double t = k * 1e-4;
      for (int i = 0; i < n; ++i) {
        qr[i] = 0.5 * std::sin(t + i);
        dqr[i] = 0.5 * std::cos(t + i);
        ddqr[i] = -qr[i];
        q[i] = qr[i] + 0.01 * std::cos(7 * t);
        dq[i] = dqr[i] - 0.02 * std::sin(5 * t);
        tau_s[i] = 0.3 * std::sin(3 * t);
      }
      ArmSignals s{t, q, dq, tau_s, qr, dqr, ddqr};
      c.update(s, 1e-4, u);
      if (k == steps / 2) {
        c.update(s, 0.0, u);  // invalid period
        q[0] = std::nan("");
        ArmSignals bad{t, q, dq, tau_s, qr, dqr, ddqr};
        c.update(bad, 1e-4, u);  // non-finite
        c.reset(bad);            // a reset with bad signals must not poison the states either
        q[0] = qr[0];
        c.reset(s);
      }
    }
  }
  return rt::stop();
}

}  // namespace

class EveryController : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryController, ResetAndUpdateNeverAllocateLockPrintOrThrow) {
  for (bool coupling : {false, true}) {
    SCOPED_TRACE(coupling ? "rotor coupling" : "no rotor coupling");
    const Model model = three_joint_arm(coupling);
    auto c = make_controller(buildable_spec(GetParam()), ControllerContext{model, 1e-4, true});
    const rt::Counts counts = counts_while_running(*c, 2000);
    EXPECT_TRUE(counts.none()) << counts;
  }
}

INSTANTIATE_TEST_SUITE_P(Factory, EveryController, ::testing::ValuesIn(mrm::controller_types()),
                         [](const ::testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(CtlAlloc, TheFactorysListIsExactlyWhatItBuilds) {
  const std::vector<std::string> types = controller_types();
  EXPECT_EQ(std::set<std::string>(types.begin(), types.end()).size(), types.size()) << "a type listed twice";
  const Model model = three_joint_arm();
  for (const auto& type : types)
    EXPECT_NO_THROW(make_controller(buildable_spec(type), ControllerContext{model, 1e-4, true})) << type;
  // Anything else is refused, and the message offers exactly the list.
  std::string list;
  for (const auto& t : types) list += (list.empty() ? "" : ", ") + t;
  for (const char* other : {"", "nn-itsmc", "PID_SMC", "open_loop ", "lqr"}) {
    try {
      make_controller(spec_of(other), ControllerContext{model, 1e-4, true});
      ADD_FAILURE() << "built an unlisted type \"" << other << "\"";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "controller.type");
      EXPECT_NE(std::string(e.what()).find("one of " + list + " (got"), std::string::npos) << e.what();
    }
  }
}

TEST(CtlAlloc, NnItsmcVariantsNeverAllocateLockPrintOrThrow) {
  const Model model = three_joint_arm(true);
  // Every ablation off, boundary layer, projection and leakage.
  ControllerSpec s = spec_of("nn_itsmc");
  for (const char* part : {"observer", "f_network", "p_network", "compensator", "super_twisting", "eps_adaptation"})
    add_option(s, part, "false");
  add_option(s, "switching", "saturation");
  auto c = make_controller(s, ControllerContext{model, 1e-4, true});
  const rt::Counts ablated = counts_while_running(*c, 500);
  EXPECT_TRUE(ablated.none()) << ablated;
  ControllerSpec s2 = spec_of("nn_itsmc");
  add_gain(s2, "leakage", {0.1});
  add_gain(s2, "eps_max", {1.0});
  add_gain(s2, "w_p_max", {1.0});
  auto c2 = make_controller(s2, ControllerContext{model, 1e-4, true});
  const rt::Counts bounded = counts_while_running(*c2, 500);
  EXPECT_TRUE(bounded.none()) << bounded;
}

TEST(CtlAlloc, DiagnosticValuesNeverAllocateLockPrintOrThrow) {
  const Model model = three_joint_arm();
  auto c = make_controller(spec_of("nn_itsmc"), ControllerContext{model, 1e-4, true});
  const int count = static_cast<int>(c->diagnostic_names().size());  // names may allocate (not real time)
  counts_while_running(*c, 10);
  rt::start();
  double sum = 0.0;
  for (int k = 0; k < count; ++k)
    for (int j = 0; j < 3; ++j) sum += c->diagnostic(k, j);
  const rt::Counts counts = rt::stop();
  EXPECT_TRUE(counts.none()) << counts;
  EXPECT_TRUE(std::isfinite(sum));
}

// The C interface (joint_controller.h), what a module's firmware calls: init, reset and update
// of every law in the caller's storage allocate, lock, print and throw nothing.
TEST(CtlAlloc, CInterfaceNeverAllocatesLocksPrintsOrThrows) {
  mrm_jc_config configs[4];
  configs[0] = c_config::config_header(MRM_JC_NN_ITSMC, sizeof(mrm_jc_real));
  configs[0].law.nn_itsmc.gains = c_config::to_c(NnItsmcGains{});
  configs[0].law.nn_itsmc.options = c_config::to_c(NnItsmcOptions{});
  configs[1] = c_config::config_header(MRM_JC_PID_SMC, sizeof(mrm_jc_real));
  configs[1].law.pid_smc = c_config::to_c(PidSmcGains{});
  configs[2] = c_config::config_header(MRM_JC_NFTSMC, sizeof(mrm_jc_real));
  configs[2].law.nftsmc = c_config::to_c(NftsmcGains{});
  configs[3] = c_config::config_header(MRM_JC_PD_JTF, sizeof(mrm_jc_real));
  configs[3].law.pd_jtf = c_config::to_c(PdJtfGains{});
  for (const mrm_jc_config& config : configs) {
    SCOPED_TRACE(config.type);
    mrm_jc_controller c;
    rt::start();
    mrm_jc_problem problem;
    const mrm_jc_status init = mrm_jc_init(&c, &config, &problem);
    mrm_jc_signals s{};
    s.q = 0.1;
    s.tau_s = 0.5;
    mrm_jc_reset(&c, &s);
    double u = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const double t = k * 1e-4;
      s.t = t;
      s.q_ref = 0.5 * std::sin(t);
      s.dq_ref = 0.5 * std::cos(t);
      s.ddq_ref = -s.q_ref;
      s.q = s.q_ref + 0.01 * std::cos(7 * t);
      s.dq = s.dq_ref - 0.02 * std::sin(5 * t);
      s.u_prev = u;
      mrm_jc_update(&c, &s, 1e-4, &u);
    }
    const rt::Counts counts = rt::stop();
    EXPECT_EQ(init, MRM_JC_OK);
    EXPECT_TRUE(counts.none()) << counts;
  }
}
