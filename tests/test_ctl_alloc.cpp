// After construction, reset() and update() of every controller allocate nothing. This file
// replaces the global operator new/delete to count allocations (its own executable, so the
// other tests are not affected).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "mrm/controllers/factory.hpp"
#include "test_ctl_support.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t align) { return operator new(size, align); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

using namespace mrm;
using namespace mrm::ctl_test;

namespace {

// Runs reset() and `steps` updates (with valid, invalid-period and non-finite inputs) while
// counting allocations.
long allocations_while_running(ArmController& c, int steps) {
  const int n = c.dof();
  Eigen::VectorXd q(n), dq(n), tau_s(n), qr(n), dqr(n), ddqr(n), u(n);
  q.setConstant(0.1);
  dq.setZero();
  tau_s.setConstant(0.5);
  qr.setZero();
  dqr.setZero();
  ddqr.setZero();
  g_allocations = 0;
  g_counting = true;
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
  g_counting = false;
  return g_allocations.load();
}

}  // namespace

TEST(CtlAlloc, CounterWorks) {
  g_allocations = 0;
  g_counting = true;
  auto* p = new std::vector<double>(100);
  g_counting = false;
  delete p;
  EXPECT_GE(g_allocations.load(), 2);
}

TEST(CtlAlloc, NoControllerAllocatesInResetOrUpdate) {
  const Model model = three_joint_arm(true);
  for (const char* type : {"nn_itsmc", "pid_smc", "nftsmc", "pd_jtf", "computed_torque"}) {
    SCOPED_TRACE(type);
    auto c = make_controller(spec_of(type), ControllerContext{model, 1e-4, true});
    EXPECT_EQ(allocations_while_running(*c, 2000), 0);
  }
  // Variants: every ablation off, boundary layer, projection and leakage.
  ControllerSpec s = spec_of("nn_itsmc");
  for (const char* part : {"observer", "f_network", "p_network", "compensator", "super_twisting", "eps_adaptation"})
    add_option(s, part, "false");
  add_option(s, "switching", "saturation");
  auto c = make_controller(s, ControllerContext{model, 1e-4, true});
  EXPECT_EQ(allocations_while_running(*c, 500), 0);
  ControllerSpec s2 = spec_of("nn_itsmc");
  add_gain(s2, "leakage", {0.1});
  add_gain(s2, "eps_max", {1.0});
  add_gain(s2, "w_p_max", {1.0});
  auto c2 = make_controller(s2, ControllerContext{model, 1e-4, true});
  EXPECT_EQ(allocations_while_running(*c2, 500), 0);
}

TEST(CtlAlloc, DiagnosticValuesDoNotAllocate) {
  const Model model = three_joint_arm();
  auto c = make_controller(spec_of("nn_itsmc"), ControllerContext{model, 1e-4, true});
  const int count = static_cast<int>(c->diagnostic_names().size());  // names may allocate (not real time)
  allocations_while_running(*c, 10);
  g_allocations = 0;
  g_counting = true;
  double sum = 0.0;
  for (int k = 0; k < count; ++k)
    for (int j = 0; j < 3; ++j) sum += c->diagnostic(k, j);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(sum));
}
