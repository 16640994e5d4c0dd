// The counting scalar of the roofline figure (bench/flop_count.hpp, docs/performance.md "Roofline
// of a closed-loop period"): known counts on small expressions, the convention (what is a FLOP,
// what is counted apart, what is not counted), that the counted instantiations of the library's
// kernels and laws give the double path's bits (so the count is of the real code path), and that
// a deliberately changed kernel changes the count while its values stay the same.
#include <gtest/gtest.h>

#include <cmath>

#include "flop_count.hpp"
#include "flop_count_plant.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pid_smc.hpp"
#include "mrm/io/robot_file.hpp"
#include "mrm/plant/plant.hpp"
#include "test_support.hpp"

using mrm::flops::Counted;
using mrm::flops::Counts;
using mrm::flops::StageScope;

namespace {

// Counts of f() alone.
template <class F>
Counts counts_of(F&& f) {
  Counts c;
  const StageScope scope(c);
  f();
  return c;
}

// A function the compiler may evaluate (constexpr) or the program runs.
constexpr Counted poly(Counted x) { return (x * x + 1.0) / (x - 3.0); }

}  // namespace

TEST(FlopCount, KnownCountsOnATinyExpression) {
  const Counted a = 1.5, b = 2.0, c = 3.0;
  Counted r;
  const Counts k = counts_of([&] { r = a * b + c / a - b; });
  EXPECT_EQ(k.mul, 1u);
  EXPECT_EQ(k.div, 1u);
  EXPECT_EQ(k.add, 1u);
  EXPECT_EQ(k.sub, 1u);
  EXPECT_EQ(k.flops(), 4u);
  EXPECT_EQ(k.cmp, 0u);
  EXPECT_EQ(k.calls(), 0u);
  EXPECT_EQ(r.value(), 1.5 * 2.0 + 3.0 / 1.5 - 2.0);
  // Compound assignment counts as its operation; a mixed double operand is a Counted operand.
  const Counts m = counts_of([&] {
    Counted s = a;
    s += 1.0;
    s *= b;
    s = 2.0 - s;
  });
  EXPECT_EQ(m.add, 1u);
  EXPECT_EQ(m.mul, 1u);
  EXPECT_EQ(m.sub, 1u);
  EXPECT_EQ(m.flops(), 3u);
}

TEST(FlopCount, TheConvention) {
  const Counted x = -0.25, y = 4.0;
  // sqrt is a FLOP (and counted by name); negation, abs and copysign are not counted.
  const Counts s = counts_of([&] {
    volatile double sink = (std::sqrt(y) + -x + std::abs(x) + std::copysign(y, x)).value();
    (void)sink;
  });
  EXPECT_EQ(s.sqrt, 1u);
  EXPECT_EQ(s.add, 3u);
  EXPECT_EQ(s.flops(), 4u);
  // Comparisons are counted apart, not as FLOPs; min and clamp count theirs.
  const Counts cmp = counts_of([&] {
    volatile bool b = x < y && !(x == y);
    volatile double m = std::min(x, y).value() + std::clamp(x, Counted(-1.0), Counted(1.0)).value();
    (void)b, (void)m;
  });
  EXPECT_EQ(cmp.flops(), 0u);
  EXPECT_EQ(cmp.cmp, 5u);  // <, ==, min's <, clamp's two
  // Transcendental calls are counted by name, one per call, and are not FLOPs.
  const Counts t = counts_of([&] {
    volatile double v =
        (std::sin(x) * std::cos(x) * std::exp(x) * std::tanh(x) * std::pow(y, x) * std::cbrt(y) * std::log(y)).value();
    (void)v;
  });
  EXPECT_EQ(t.sin, 1u);
  EXPECT_EQ(t.cos, 1u);
  EXPECT_EQ(t.exp, 1u);
  EXPECT_EQ(t.tanh, 1u);
  EXPECT_EQ(t.pow, 1u);
  EXPECT_EQ(t.cbrt, 1u);
  EXPECT_EQ(t.log, 1u);
  EXPECT_EQ(t.calls(), 7u);
  EXPECT_EQ(t.flops(), 6u);  // the six products only
  EXPECT_EQ(std::sin(x).value(), std::sin(-0.25));
  // What the compiler evaluates is not counted (the double path never executes it either)...
  const Counts ce = counts_of([] {
    constexpr Counted k = poly(Counted(2.0));
    volatile double v = k.value();
    (void)v;
  });
  EXPECT_EQ(ce.flops(), 0u);
  // ... and the same function at run time is.
  Counted arg = 2.0;
  const Counts rt = counts_of([&] {
    volatile double v = poly(arg).value();
    (void)v;
  });
  EXPECT_EQ(rt.flops(), 4u);
}

TEST(FlopCount, StagesNestAndRestore) {
  Counts outer, inner;
  const Counted a = 1.0;
  {
    const StageScope o(outer);
    volatile double v = (a + a).value();
    {
      const StageScope i(inner);
      v = (a * a * a).value();
    }
    v = (a - a).value();
    (void)v;
  }
  EXPECT_EQ(outer.flops(), 2u);
  EXPECT_EQ(inner.flops(), 2u);
  EXPECT_EQ(inner.mul, 2u);
}

TEST(FlopCount, KernelAlgebraCountsWhatItsSourceWrites) {
  using mrm::dynamics_kernels::V3T;
  const V3T<Counted> a{1.0, 2.0, 3.0}, b{-1.0, 0.5, 2.0};
  const Counts d = counts_of([&] { (void)mrm::dynamics_kernels::dot(a, b); });
  EXPECT_EQ(d.mul, 3u);
  EXPECT_EQ(d.add, 2u);
  const Counts x = counts_of([&] { (void)mrm::dynamics_kernels::cross(a, b); });
  EXPECT_EQ(x.mul, 6u);
  EXPECT_EQ(x.sub, 3u);
  EXPECT_EQ(x.flops(), 9u);
}

// The double-only stages that CountedPlant re-expresses give the library's bits.
TEST(FlopCount, ReexpressedStagesAreBitwiseTheLibrarys) {
  mrm::DynamicsData::AngleCell lib{std::numeric_limits<long>::min(), 0.0, 1.0}, ours = lib;
  for (int k = -2000; k <= 2000; ++k) {
    const double q = 0.00173 * k + 1e-7 * (k % 7);
    double s = 0, c = 0;
    Counted sc, cc;
    mrm::dynamics_kernels::sin_cos(q, lib, s, c);
    mrm::flops::counted_sin_cos(q, ours, sc, cc);
    ASSERT_TRUE(mrm::flops::same_bits(sc, s) && mrm::flops::same_bits(cc, c)) << "q = " << q;
  }
  mrm::Friction f;
  f.viscous = 0.02, f.coulomb = 0.1, f.stribeck = 0.05, f.stribeck_decay = 40.0, f.smoothing_velocity = 0.01;
  for (double dq : {-3.0, -0.02, -1e-5, 0.0, 1e-4, 0.3, 5.0})
    ASSERT_TRUE(mrm::flops::same_bits(mrm::flops::counted_friction_of(f, 2, dq), mrm::friction_torque(f, dq)));
}

// The counted RK4 step (the library's kernels on Counted) gives plant_step's bits, on chains of
// every path of the kernels: symmetric and coupled, axis kinds 0..5 and the general (Rodrigues)
// one, with a disturbance and a fault (the actuation is the library's, in double).
TEST(FlopCount, CountedStepIsBitwisePlantStep) {
  const std::vector<mrm::Model> chains = {mrm::test_support::viscous_fixture(), mrm::test_support::mrm3(),
                                          mrm::test_support::skewed_chain(7, false),
                                          mrm::test_support::skewed_chain(7, true)};
  for (const mrm::Model& model : chains) {
    // With a disturbance and an acceleration-domain fault, so that d and phi are not zero.
    mrm::PlantModel pm{model, {}, {}};
    pm.disturbance.given = true;
    for (int i = 0; i < model.dof(); ++i) pm.disturbance.torque.push_back("0.3*sin(7*t) + 0.05");
    mrm::FaultSpec fault;
    fault.joint = 0;
    fault.at = 0.01;
    fault.kind = mrm::AdditiveFault{mrm::FaultDomain::acceleration, "0.5*sin(t) + 0.2"};
    pm.faults.push_back(fault);
    mrm::PlantData pd(pm);
    mrm::flops::CountedPlant counted(pm);
    const int n = model.dof();
    mrm::PlantState x{mrm::test_support::random_vector(n, 1.0, 3u), mrm::test_support::random_vector(n, 0.5, 4u)};
    mrm::PlantState y = x;
    const Eigen::VectorXd u = mrm::test_support::random_vector(n, 0.3, 5u);
    for (int k = 0; k < 50; ++k) {
      const double t = 1e-3 * k;
      ASSERT_EQ(mrm::plant_step(pm, pd, x, t, 1e-3, u, mrm::Integrator::rk4), mrm::PlantStatus::ok);
      ASSERT_TRUE(counted.step(y, t, 1e-3, u));
      for (int i = 0; i < n; ++i)
        ASSERT_TRUE(mrm::flops::same_bits(Counted(y.q[i]), x.q[i]) && mrm::flops::same_bits(Counted(y.dq[i]), x.dq[i]))
            << "n = " << n << ", step " << k << ", joint " << i;
    }
    const mrm::flops::PlantCounts& c = counted.counts();
    EXPECT_GT(c.factor.flops(), 0u);
    EXPECT_GT(c.solve.flops(), 0u);
    EXPECT_GT(c.sin_cos.flops(), 0u);
  }
}

namespace {
// A deliberately changed kernel: the chain's mass(i) multiplies by 1.0, which leaves every value
// as it is (x * 1.0 == x exactly) and adds one multiplication per call.
struct ChangedChain : mrm::flops::CountedChain {
  using CountedChain::CountedChain;
  Counted mass(int i) const noexcept { return CountedChain::mass(i) * 1.0; }
};
}  // namespace

TEST(FlopCount, AChangedKernelChangesTheCountNotTheValues) {
  const mrm::Model model = mrm::test_support::mrm3();
  mrm::PlantModel pm{model, {}, {}};
  mrm::PlantData pd(pm);
  const mrm::detail::PlantInternal& in = mrm::detail::internal(pd);
  mrm::flops::PlantCounts ca, cb;
  mrm::flops::CountedChain a(model, pd.dyn, in, ca);
  ChangedChain b(model, pd.dyn, in, cb);
  const int n = model.dof();
  for (int i = 0; i < n; ++i) {
    const auto s = static_cast<std::size_t>(i);
    a.q_[s] = b.q_[s] = 0.3 * i - 0.2;
    a.dq_[s] = b.dq_[s] = 0.1 * i + 0.05;
  }
  Counts fa, fb;
  {
    const StageScope scope(fa);
    ASSERT_TRUE(mrm::dynamics_kernels::aba_factor_coupled_kernel(a));
  }
  {
    const StageScope scope(fb);
    ASSERT_TRUE(mrm::dynamics_kernels::aba_factor_coupled_kernel(b));
  }
  for (int i = 0; i < n; ++i) ASSERT_TRUE(mrm::flops::same_bits(a.link(i).inv_D, b.link(i).inv_D.value()));
  // mass() is read twice per link: in the velocity pass and in the articulated-inertia pass.
  EXPECT_EQ(fb.mul, fa.mul + 2u * static_cast<unsigned>(n));
  EXPECT_EQ(fb.flops(), fa.flops() + 2u * static_cast<unsigned>(n));
}

// The laws on Counted are the laws on double: the same commands, bit for bit, over a run of
// synthetic signals; the count is deterministic (two identical updates count the same).
TEST(FlopCount, CountedLawsAreBitwiseTheDoubleLaws) {
  mrm::NnItsmcGains g;
  mrm::NnItsmcJoint<double> ld;
  mrm::NnItsmcJoint<Counted> lc, lc2;
  ASSERT_FALSE(ld.init(g, {}));
  ASSERT_FALSE(lc.init(g, {}));
  ASSERT_FALSE(lc2.init(g, {}));
  mrm::PidSmcJoint<double> pd;
  mrm::PidSmcJoint<Counted> pc;
  ASSERT_FALSE(pd.init(mrm::PidSmcGains{}, mrm::Switching::sign));
  ASSERT_FALSE(pc.init(mrm::PidSmcGains{}, mrm::Switching::sign));
  const auto sig = [](double t) {
    mrm::JointSignals s;
    s.t = t;
    s.q = 0.4 * std::sin(3.0 * t) + 0.01;
    s.dq = 1.2 * std::cos(3.0 * t);
    s.tau_s = 2.0 * std::sin(t);
    s.q_ref = 0.5 * std::sin(2.0 * t);
    s.dq_ref = std::cos(2.0 * t);
    s.ddq_ref = -2.0 * std::sin(2.0 * t);
    return s;
  };
  const auto counted = [](const mrm::JointSignals& s) {
    mrm::BasicJointSignals<Counted> c;
    c.t = s.t, c.q = s.q, c.dq = s.dq, c.tau_s = s.tau_s, c.q_ref = s.q_ref, c.dq_ref = s.dq_ref;
    c.ddq_ref = s.ddq_ref, c.u_prev = s.u_prev;
    return c;
  };
  ld.reset(sig(0.0));
  lc.reset(counted(sig(0.0)));
  lc2.reset(counted(sig(0.0)));
  pd.reset(sig(0.0));
  pc.reset(counted(sig(0.0)));
  Counts first, second;
  for (int k = 0; k < 3000; ++k) {
    const mrm::JointSignals s = sig(1e-3 * k);
    double ud = 0, vd = 0;
    Counted uc, uc2, vc;
    ASSERT_EQ(ld.update(s, 1e-3, ud), mrm::ControlStatus::ok);
    {
      const StageScope scope(first);
      ASSERT_EQ(lc.update(counted(s), 1e-3, uc), mrm::ControlStatus::ok);
    }
    {
      const StageScope scope(second);
      ASSERT_EQ(lc2.update(counted(s), 1e-3, uc2), mrm::ControlStatus::ok);
    }
    ASSERT_TRUE(mrm::flops::same_bits(uc, ud)) << "nn_itsmc, period " << k;
    ASSERT_EQ(pd.update(s, 1e-3, vd), mrm::ControlStatus::ok);
    ASSERT_EQ(pc.update(counted(s), 1e-3, vc), mrm::ControlStatus::ok);
    ASSERT_TRUE(mrm::flops::same_bits(vc, vd)) << "pid_smc, period " << k;
  }
  EXPECT_GT(first.flops(), 3000u * 100u);
  EXPECT_EQ(first.flops(), second.flops());
  EXPECT_EQ(first.exp, second.exp);
  EXPECT_GT(first.exp, 0u);
}
