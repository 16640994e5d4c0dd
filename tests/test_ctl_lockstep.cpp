// nn_itsmc joints updated in lockstep (NnItsmcJoint::update_lockstep, which DecentralizedController
// uses when every joint runs nn_itsmc) give the same bits as the same joints updated one at a
// time: every command, every diagnostic, every status, over periods with transients, a
// non-finite signal and an invalid period, for every c-equation solver (alpha2 = 5/3, 4/3, 3/2 and
// the generic one), both loop resolutions, the paper's gains and mixes of them in one arm, more
// joints than one lockstep chunk, in double and in float.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pid_smc.hpp"

using namespace mrm;

namespace {

template <class Scalar>
auto bits(Scalar x) {
  using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
  return std::bit_cast<Bits>(x);
}

// One joint's gains, varied by index: the solver kinds, the paper's values, other widths.
NnItsmcGains gains_for(int i) {
  NnItsmcGains g = i % 5 == 4 ? NnItsmcGains::paper() : NnItsmcGains{};
  switch (i % 5) {
    case 1:
      g.alpha2 = 4.0 / 3.0;
      break;
    case 2:
      g.alpha2 = 1.5;
      break;
    case 3:
      g.alpha2 = 1.7;  // the generic solver
      g.nu = 0.4;
      break;
    default:
      break;
  }
  g.lambda += 0.5 * i;
  return g;
}

NnItsmcOptions options_for(int i, bool full) {
  NnItsmcOptions o;
  if (full) o.loop_resolution = LoopResolution::full;
  if (i % 3 == 2) o.switching = Switching::saturation;
  return o;
}

// Joint i's signals at period k: a reference with errors that grow into a transient.
template <class Scalar>
BasicJointSignals<Scalar> signals(int i, int k) {
  const double t = 1e-4 * k, scale = 1e-4 * (1 + i) * (1.0 + 200.0 * (k % 97 == 0)) * (k > 300 ? 50.0 : 1.0);
  BasicJointSignals<Scalar> s;
  s.t = static_cast<Scalar>(t);
  s.q_ref = static_cast<Scalar>(0.6 * std::sin(1.5 * t + i) + 0.5 * std::sin(0.5 * t));
  s.dq_ref = static_cast<Scalar>(0.9 * std::cos(1.5 * t + i) + 0.25 * std::cos(0.5 * t));
  s.ddq_ref = static_cast<Scalar>(-1.35 * std::sin(1.5 * t + i));
  s.q = s.q_ref + static_cast<Scalar>(scale * std::sin(700.0 * t + i));
  s.dq = s.dq_ref + static_cast<Scalar>(10.0 * scale * std::cos(700.0 * t));
  s.tau_s = static_cast<Scalar>(2.0 + 0.5 * std::sin(3.0 * t + i));
  return s;
}

// n joints, two copies: `alone` updated one by one with update(), `together` with
// update_lockstep(); every output compared bit for bit.
template <class Scalar>
void expect_lockstep_same(int n, bool full, int periods) {
  using Joint = NnItsmcJoint<Scalar>;
  std::vector<Joint> alone(static_cast<std::size_t>(n)), together(static_cast<std::size_t>(n));
  std::vector<Joint*> ptrs;
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ASSERT_FALSE(alone[k].init(gains_for(i), options_for(i, full)));
    ASSERT_FALSE(together[k].init(gains_for(i), options_for(i, full)));
    alone[k].reset(signals<Scalar>(i, 0));
    together[k].reset(signals<Scalar>(i, 0));
    ptrs.push_back(&together[k]);
  }
  std::vector<BasicJointSignals<Scalar>> in(static_cast<std::size_t>(n));
  std::vector<Scalar> u_alone(static_cast<std::size_t>(n), Scalar(0)),
      u_together(static_cast<std::size_t>(n), Scalar(0));
  std::vector<ControlStatus> st(static_cast<std::size_t>(n));
  int non_ok = 0;
  for (int p = 1; p <= periods; ++p) {
    for (int i = 0; i < n; ++i) in[static_cast<std::size_t>(i)] = signals<Scalar>(i, p);
    if (p == 50) in[1].q = std::numeric_limits<Scalar>::quiet_NaN();  // joint 1: non_finite
    const Scalar dt = p == 60 ? Scalar(0) : Scalar(1e-4);             // every joint: invalid_period
    Joint::update_lockstep(ptrs.data(), in.data(), n, dt, u_together.data(), st.data());
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const ControlStatus expected = alone[k].update(in[k], dt, u_alone[k]);
      ASSERT_EQ(st[k], expected) << "period " << p << ", joint " << i;
      non_ok += expected != ControlStatus::ok;
      ASSERT_EQ(bits(u_together[k]), bits(u_alone[k])) << "period " << p << ", joint " << i;
      for (int d = 0; d < Joint::diagnostic_count(); ++d)
        ASSERT_EQ(bits(together[k].diagnostic(d)), bits(alone[k].diagnostic(d)))
            << "period " << p << ", joint " << i << ", " << Joint::diagnostic_name(d);
    }
  }
  EXPECT_EQ(non_ok, 1 + n);  // the cases above happened
}

}  // namespace

TEST(CtlLockstep, SameBitsAsOneByOneManifold) { expect_lockstep_same<double>(5, false, 600); }
TEST(CtlLockstep, SameBitsAsOneByOneFull) { expect_lockstep_same<double>(5, true, 600); }
TEST(CtlLockstep, SameBitsBeyondOneChunk) { expect_lockstep_same<double>(19, false, 200); }
TEST(CtlLockstep, SameBitsInFloat) {
  expect_lockstep_same<float>(5, false, 600);
  expect_lockstep_same<float>(11, true, 200);
}

// DecentralizedController: an arm of nn_itsmc joints (lockstep) against the same joint controllers
// updated one by one, and an arm with one other controller (no lockstep) still correct.
TEST(CtlLockstep, DecentralizedControllerSameBits) {
  for (const bool mixed : {false, true}) {
    constexpr int n = 4;
    std::vector<std::unique_ptr<JointController>> arm_joints, single;
    for (int i = 0; i < n; ++i) {
      if (mixed && i == 2) {
        arm_joints.push_back(std::make_unique<PidSmcJointController>(PidSmcGains{}, Switching::sign));
        single.push_back(std::make_unique<PidSmcJointController>(PidSmcGains{}, Switching::sign));
        continue;
      }
      arm_joints.push_back(std::make_unique<NnItsmcJointController>(gains_for(i), options_for(i, false)));
      single.push_back(std::make_unique<NnItsmcJointController>(gains_for(i), options_for(i, false)));
    }
    DecentralizedController arm(std::move(arm_joints));
    Eigen::VectorXd v[6];
    for (auto& x : v) x = Eigen::VectorXd::Zero(n);
    auto fill = [&](int p) {
      for (int i = 0; i < n; ++i) {
        const JointSignals s = signals<double>(i, p);
        v[0][i] = s.q, v[1][i] = s.dq, v[2][i] = s.tau_s, v[3][i] = s.q_ref, v[4][i] = s.dq_ref, v[5][i] = s.ddq_ref;
      }
    };
    const ArmSignals in{0.0, v[0], v[1], v[2], v[3], v[4], v[5]};
    fill(0);
    arm.reset(in);
    std::vector<double> u_single(n, 0.0);
    for (int i = 0; i < n; ++i) single[static_cast<std::size_t>(i)]->reset(joint_signals_of(in, i, 0.0));
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    for (int p = 1; p <= 400; ++p) {
      fill(p);
      if (p == 70) v[0][3] = std::nan("");
      const ControlStatus st = arm.update(in, 1e-4, u);
      ControlStatus worst = ControlStatus::ok;
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const ControlStatus s = single[k]->update(joint_signals_of(in, i, u_single[k]), 1e-4, u_single[k]);
        if (s != ControlStatus::ok && worst == ControlStatus::ok) worst = s;
        ASSERT_EQ(bits(u[i]), bits(u_single[k])) << "mixed " << mixed << ", period " << p << ", joint " << i;
        for (int d = 0; d < single[k]->diagnostic_count(); ++d)
          ASSERT_EQ(bits(arm.diagnostic(d, i)), bits(single[k]->diagnostic(d))) << "period " << p << ", joint " << i;
      }
      ASSERT_EQ(st, worst) << "period " << p;
    }
  }
}
