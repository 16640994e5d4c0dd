// The batched plant's lane arithmetic (src/plant/batched_plant_lanes.hpp) on every instruction set
// the processor has: RK4's stage sums and final combination, the link-side joint force, the reuse
// and finite checks, lane by lane bitwise their scalar counterparts (src/plant/dynamics_stage.hpp),
// on values of wide range, over two blocks of lanes (docs/performance.md, "Episodes in lockstep").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "plant/batched_plant_lanes.hpp"
#include "plant/dynamics_stage.hpp"

using namespace mrm;
using plant_lanes::Args;
using plant_lanes::Rows;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The lane kernels this processor can run.
std::vector<const plant_lanes::Kernels*> kernels() {
  std::vector<const plant_lanes::Kernels*> out{&plant_lanes::sse2::kernels};
  if (__builtin_cpu_supports("avx2")) out.push_back(&plant_lanes::avx2::kernels);
  if (__builtin_cpu_supports("avx512f")) out.push_back(&plant_lanes::avx512::kernels);
  return out;
}

// K lanes of n joints in rows of w, every field the kernels use, all blocks active.
struct Lanes {
  int w, K, n, blocks;
  std::unique_ptr<double[], void (*)(void*)> buf{nullptr, &std::free};
  std::vector<unsigned char> active;
  Args a;
  Lanes(int w_, int K_, int n_) : w(w_), K(K_), n(n_), blocks((K_ + w_ - 1) / w_) {
    const std::size_t field =
        static_cast<std::size_t>(blocks) * static_cast<std::size_t>(n) * static_cast<std::size_t>(w);
    constexpr std::size_t fields = 17;
    buf.reset(static_cast<double*>(std::aligned_alloc(64, (fields * field * sizeof(double) + 63) / 64 * 64)));
    std::fill(buf.get(), buf.get() + fields * field, 0.0);
    active.assign(static_cast<std::size_t>(blocks), 1);
    a.blocks = blocks;
    a.n = n;
    a.block_active = active.data();
    std::size_t next = 0;
    for (Rows* r : {&a.xq, &a.xdq, &a.sq, &a.sdq, &a.sum_q, &a.sum_dq, &a.last_q, &a.last_dq, &a.tau, &a.d, &a.phi,
                    &a.fr, &a.gear, &a.rotor, &a.Q, &a.ddq, &a.tau_link})
      *r = Rows{buf.get() + field * next++, static_cast<std::size_t>(n) * static_cast<std::size_t>(w),
                static_cast<std::size_t>(w)};
  }
  double& at(const Rows& r, int l, int i) const { return r.at(l / w, i)[l % w]; }
};

// Values of wide range and both signs: +-[1e-3, 1e3) with random mantissas.
double wide(std::mt19937_64& g) {
  std::uniform_real_distribution<double> m(-1.0, 1.0), e(-3.0, 3.0);
  return m(g) * std::pow(10.0, e(g));
}

}  // namespace

TEST(LaneKernels, Rk4SumsAndFinishAreBitwiseTheScalarIntegrators) {
  for (const plant_lanes::Kernels* k : kernels()) {
    const int w = k->width, K = w + 1, n = 6;  // two blocks, the second with padding lanes
    Lanes L(w, K, n);
    std::mt19937_64 g(11u + static_cast<unsigned>(w));
    const double h = 1e-3 * (1.0 + wide(g) * 1e-3);
    // The scalar path's arrays per lane (plant_step's: x, the sums, the stage state).
    std::vector<std::vector<double>> xq(K, std::vector<double>(n)), xdq = xq, sum_q = xq, sum_dq = xq, sq = xq,
                                                                    sdq = xq, ddq = xq;
    for (int l = 0; l < K; ++l)
      for (int i = 0; i < n; ++i) {
        L.at(L.a.xq, l, i) = xq[l][i] = wide(g);
        L.at(L.a.xdq, l, i) = xdq[l][i] = wide(g);
      }
    for (int s = 0; s < 4; ++s) {
      for (int l = 0; l < K; ++l)
        for (int i = 0; i < n; ++i) L.at(L.a.ddq, l, i) = ddq[l][i] = wide(g) * 1e3;
      if (s == 2) L.at(L.a.ddq, 1, 3) = ddq[1][3] = std::numeric_limits<double>::infinity();  // lane 1 diverges
      const double a = s < 3 ? detail::rk4_stage_c[s + 1] * h : 0.0;
      k->rk4_accumulate(L.a, s, a);
      for (int l = 0; l < K; ++l) {
        detail::rk4_accumulate(s, n, h, xq[l].data(), xdq[l].data(), s == 0 ? xdq[l].data() : sdq[l].data(),
                               ddq[l].data(), sum_q[l].data(), sum_dq[l].data(), sq[l].data(), sdq[l].data());
        for (int i = 0; i < n; ++i) {
          const std::string where = std::string(k->isa) + " stage " + std::to_string(s) + " lane " + std::to_string(l) +
                                    " joint " + std::to_string(i);
          ASSERT_TRUE(same_bits(L.at(L.a.sum_q, l, i), sum_q[l][i])) << where;
          ASSERT_TRUE(same_bits(L.at(L.a.sum_dq, l, i), sum_dq[l][i])) << where;
          if (s < 3) {
            ASSERT_TRUE(same_bits(L.at(L.a.sq, l, i), sq[l][i])) << where;
            ASSERT_TRUE(same_bits(L.at(L.a.sdq, l, i), sdq[l][i])) << where;
          }
        }
      }
    }
    std::vector<unsigned char> finite(static_cast<std::size_t>(L.blocks * w), 7);
    k->rk4_finish(L.a, h / 6.0, finite.data());
    for (int l = 0; l < K; ++l) {
      PlantState x{Eigen::VectorXd(n), Eigen::VectorXd(n)};
      const bool ok = detail::rk4_finish(n, h, xq[l].data(), xdq[l].data(), sum_q[l].data(), sum_dq[l].data(), x);
      EXPECT_EQ(finite[static_cast<std::size_t>(l)] != 0, ok) << k->isa << " lane " << l;
      EXPECT_EQ(ok, l != 1) << "lane 1 diverged, the others not";
      for (int i = 0; i < n; ++i) {
        ASSERT_TRUE(same_bits(L.at(L.a.xq, l, i), x.q[i])) << k->isa << " lane " << l << " joint " << i;
        ASSERT_TRUE(same_bits(L.at(L.a.xdq, l, i), x.dq[i])) << k->isa << " lane " << l << " joint " << i;
      }
    }
  }
}

TEST(LaneKernels, JointForceIsBitwiseJointForceOf) {
  for (const plant_lanes::Kernels* k : kernels()) {
    const int w = k->width, K = w + 1, n = 6;
    Lanes L(w, K, n);
    std::mt19937_64 g(5u + static_cast<unsigned>(w));
    for (int l = 0; l < K; ++l)
      for (int i = 0; i < n; ++i)
        for (const Rows* r : {&L.a.tau, &L.a.d, &L.a.fr, &L.a.phi, &L.a.gear, &L.a.rotor}) L.at(*r, l, i) = wide(g);
    k->joint_force(L.a);
    for (int l = 0; l < K; ++l)
      for (int i = 0; i < n; ++i) {
        const double Q = detail::joint_force_of(L.at(L.a.tau, l, i), L.at(L.a.d, l, i), L.at(L.a.fr, l, i),
                                                L.at(L.a.phi, l, i), L.at(L.a.gear, l, i), L.at(L.a.rotor, l, i));
        ASSERT_TRUE(same_bits(L.at(L.a.Q, l, i), Q)) << k->isa << " lane " << l << " joint " << i;
      }
  }
}

TEST(LaneKernels, ReuseAndFiniteChecksAreTheScalarOnes) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
  for (const plant_lanes::Kernels* k : kernels()) {
    const int w = k->width, K = 12, n = 3;  // several blocks, the last maybe with padding
    Lanes L(w, K, n);
    // Lane l's (q, dq) against its last: equal, or differing at one joint by what each lane says.
    const double other[] = {0.0, -0.0, nan, std::nextafter(0.5, 1.0), inf, 1e-300};
    for (int l = 0; l < K; ++l)
      for (int i = 0; i < n; ++i) {
        L.at(L.a.xq, l, i) = L.at(L.a.last_q, l, i) = 0.5;
        L.at(L.a.xdq, l, i) = L.at(L.a.last_dq, l, i) = 0.0;
        L.at(L.a.ddq, l, i) = 1.0;
      }
    for (int l = 1; l < K; ++l) {
      const double v = other[l % 6];
      (l % 2 ? L.at(L.a.xq, l, l % n) : L.at(L.a.last_dq, l, l % n)) = v;
      L.at(L.a.ddq, l, l % n) = l % 3 == 0 ? v : (l % 3 == 1 ? -inf : std::numeric_limits<double>::max());
    }
    // blocks x W flags: the kernels write the padding lanes' too (as BatchedPlant's flags_ holds).
    const auto flags = static_cast<std::size_t>(L.blocks) * static_cast<std::size_t>(w);
    std::vector<unsigned char> same(flags, 7), finite(flags, 7);
    k->same_state(L.a, same.data());
    k->ddq_finite(L.a, finite.data());
    int seen_same = 0, seen_finite = 0;
    for (int l = 0; l < K; ++l) {
      bool s = true, f = true;
      for (int i = 0; i < n; ++i) {
        s = s && L.at(L.a.xq, l, i) == L.at(L.a.last_q, l, i) && L.at(L.a.xdq, l, i) == L.at(L.a.last_dq, l, i);
        f = f && std::isfinite(L.at(L.a.ddq, l, i));
      }
      EXPECT_EQ(same[static_cast<std::size_t>(l)] != 0, s) << k->isa << " lane " << l;
      EXPECT_EQ(finite[static_cast<std::size_t>(l)] != 0, f) << k->isa << " lane " << l;
      seen_same += s;
      seen_finite += f;
    }
    EXPECT_GT(seen_same, 0);  // both answers of both checks occur
    EXPECT_LT(seen_same, K);
    EXPECT_GT(seen_finite, 0);
    EXPECT_LT(seen_finite, K);
  }
}
