#pragma once
// Private to batched_plant_{sse2,avx2,avx512}.cpp: the kernels of batched_plant_lanes.hpp for one
// instruction set A (xsimd's architecture tag). Compiled with -ffp-contract=off (CMakeLists.txt):
// without it GCC would fuse a * b + c into one FMA on AVX2/AVX-512 targets, and a lane's bits
// would differ from the scalar path's. Each expression is its scalar counterpart's
// (dynamics_stage.hpp) with the same association, written out with explicit parentheses.
// Everything is templated on A or in an unnamed namespace (one definition rule).
#include <xsimd/xsimd.hpp>

#include <limits>

#include "batched_plant_lanes.hpp"

namespace mrm::plant_lanes {
namespace {

template <class A>
using B = xsimd::batch<double, A>;

template <class A>
B<A> ld(const Rows& r, int b, int i) noexcept {
  return B<A>::load_aligned(r.at(b, i));
}
template <class A>
void st(const Rows& r, int b, int i, const B<A>& v) noexcept {
  v.store_aligned(r.at(b, i));
}

template <class A, class M>
void store_mask(const M& m, unsigned char* out, int b) noexcept {
  bool lane[B<A>::size];
  m.store_unaligned(lane);
  for (std::size_t j = 0; j < B<A>::size; ++j) out[static_cast<std::size_t>(b) * B<A>::size + j] = lane[j];
}

// joint_force_of: motor_side = tau - d - fr + Im * g * phi; Q = g * motor_side.
template <class A>
void joint_force(const Args& a) noexcept {
  for (int b = 0; b < a.blocks; ++b) {
    if (!a.block_active[b]) continue;
    for (int i = 0; i < a.n; ++i) {
      const B<A> g = ld<A>(a.gear, b, i), Im = ld<A>(a.rotor, b, i);
      const B<A> motor_side =
          ((ld<A>(a.tau, b, i) - ld<A>(a.d, b, i)) - ld<A>(a.fr, b, i)) + ((Im * g) * ld<A>(a.phi, b, i));
      st<A>(a.Q, b, i, g * motor_side);
    }
  }
}

// rk4_accumulate: sum = v (k = 0) or sum + weight v; the next stage's state x + a v.
template <class A>
void rk4_accumulate(const Args& a, int k, double ah) noexcept {
  constexpr double weight[4] = {1.0, 2.0, 2.0, 1.0};
  const Rows& v_rows = k == 0 ? a.xdq : a.sdq;
  const B<A> w(weight[k]), c(ah);
  for (int b = 0; b < a.blocks; ++b) {
    if (!a.block_active[b]) continue;
    for (int i = 0; i < a.n; ++i) {
      const B<A> vi = ld<A>(v_rows, b, i), ai = ld<A>(a.ddq, b, i);
      if (k == 0) {
        st<A>(a.sum_q, b, i, vi);
        st<A>(a.sum_dq, b, i, ai);
      } else {
        st<A>(a.sum_q, b, i, ld<A>(a.sum_q, b, i) + (w * vi));
        st<A>(a.sum_dq, b, i, ld<A>(a.sum_dq, b, i) + (w * ai));
      }
      if (k < 3) {
        st<A>(a.sq, b, i, ld<A>(a.xq, b, i) + (c * vi));
        st<A>(a.sdq, b, i, ld<A>(a.xdq, b, i) + (c * ai));
      }
    }
  }
}

// |v| < inf: std::isfinite for a double (false for NaN).
template <class A>
auto finite(const B<A>& v) noexcept {
  return xsimd::abs(v) < B<A>(std::numeric_limits<double>::infinity());
}

// rk4_finish: x = x0 + h6 sum, and whether every q and dq is finite.
template <class A>
void rk4_finish(const Args& a, double h6, unsigned char* out) noexcept {
  const B<A> c(h6);
  for (int b = 0; b < a.blocks; ++b) {
    if (!a.block_active[b]) continue;
    auto ok = B<A>(0.0) == B<A>(0.0);
    for (int i = 0; i < a.n; ++i) {
      const B<A> qi = ld<A>(a.xq, b, i) + (c * ld<A>(a.sum_q, b, i));
      const B<A> dqi = ld<A>(a.xdq, b, i) + (c * ld<A>(a.sum_dq, b, i));
      st<A>(a.xq, b, i, qi);
      st<A>(a.xdq, b, i, dqi);
      ok = ok & finite<A>(qi) & finite<A>(dqi);
    }
    store_mask<A>(ok, out, b);
  }
}

template <class A>
void same_state(const Args& a, unsigned char* out) noexcept {
  for (int b = 0; b < a.blocks; ++b) {
    if (!a.block_active[b]) continue;
    auto same = B<A>(0.0) == B<A>(0.0);
    for (int i = 0; i < a.n; ++i)
      same = same & (ld<A>(a.xq, b, i) == ld<A>(a.last_q, b, i)) & (ld<A>(a.xdq, b, i) == ld<A>(a.last_dq, b, i));
    store_mask<A>(same, out, b);
  }
}

template <class A>
void ddq_finite(const Args& a, unsigned char* out) noexcept {
  for (int b = 0; b < a.blocks; ++b) {
    if (!a.block_active[b]) continue;
    auto ok = B<A>(0.0) == B<A>(0.0);
    for (int i = 0; i < a.n; ++i) ok = ok & finite<A>(ld<A>(a.ddq, b, i));
    store_mask<A>(ok, out, b);
  }
}

template <class A>
constexpr Kernels kernels_for(const char* isa) noexcept {
  return Kernels{static_cast<int>(B<A>::size),
                 isa,
                 &joint_force<A>,
                 &rk4_accumulate<A>,
                 &rk4_finish<A>,
                 &same_state<A>,
                 &ddq_finite<A>};
}

}  // namespace
}  // namespace mrm::plant_lanes
