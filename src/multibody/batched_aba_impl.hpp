#pragma once
// Private to the batched articulated-body sources: the kernels of aba_kernels.hpp on one block of
// lanes, for one instruction set A (xsimd's architecture tag). Included only by the translation
// units of batched_aba_{sse2,avx2,avx512}.cpp, each compiled for its instruction set with
// -ffp-contract=off (CMakeLists.txt): without it GCC would fuse a * b + c into one FMA on
// AVX2/AVX-512 targets and a lane's bytes would differ from the scalar path's.
// Everything here is templated on A or in an unnamed namespace: nothing compiled for one
// instruction set can be linked in place of code of another (one definition rule).
#include <xsimd/xsimd.hpp>

#include <limits>

#include "aba_kernels.hpp"
#include "batched_aba_layout.hpp"

namespace mrm::lanes {
namespace {

template <class A>
struct LaneChain {
  using T = xsimd::batch<double, A>;
  LaneHeader<T>* h;
  LaneLink<T>* L;
  const KernelArgs* args;
  int n() const noexcept { return args->n; }
  int kind(int i) const noexcept { return args->kind[i]; }
  bool inertia_diagonal(int i) const noexcept { return args->diag[i] != 0; }
  const T* origin(int i) const noexcept { return L[i].origin; }
  const T* axis(int i) const noexcept { return L[i].axis; }
  const T* com(int i) const noexcept { return L[i].com; }
  T mass(int i) const noexcept { return L[i].mass; }
  T armature(int i) const noexcept { return L[i].armature; }
  T kappa(int i) const noexcept { return L[i].kappa; }
  T J(int i, int r, int c) const noexcept { return L[i].J[r + 3 * c]; }
  dynamics_kernels::M3T<T> Jm(int i) const noexcept {
    const T* p = L[i].J;
    return {{p[0], p[1], p[2]}, {p[3], p[4], p[5]}, {p[6], p[7], p[8]}};
  }
  dynamics_kernels::V3T<T> base_inertia_axis() const noexcept { return dynamics_kernels::load3(h->base_inertia_axis); }
  dynamics_kernels::V3T<T> gravity() const noexcept { return dynamics_kernels::load3(h->gravity); }
  T dq(int i) const noexcept { return L[i].dq; }
  void sin_cos(int i, T& s, T& c) const noexcept {
    s = L[i].sn;
    c = L[i].cs;
  }
  T* p(int i) const noexcept { return L[i].p; }
  T* z(int i) const noexcept { return L[i].z; }
  ArticulatedLinkT<T>& link(int i) const noexcept { return L[i].art; }
  // The scalar path stops at a pivot that is not positive and finite; a lane records D (the
  // caller checks it per lane) and goes on: the other lanes are not affected.
  bool pivot(ArticulatedLinkT<T>& art, const T& D, int i) const noexcept {
    L[i].D = D;
    art.inv_D = T(1.0) / D;
    return true;
  }
  T Q(int i) const noexcept { return L[i].Q; }
  void set_out(int i, const T& qdd, const T& tl) const noexcept {
    L[i].ddq = qdd;
    L[i].tau_link = tl;
  }
};

template <class A>
LaneChain<A> chain_of(const KernelArgs& a, int b) noexcept {
  using T = xsimd::batch<double, A>;
  double* base = a.buf + static_cast<std::size_t>(b) * a.block_doubles;
  auto* h = reinterpret_cast<LaneHeader<T>*>(base);
  auto* L = reinterpret_cast<LaneLink<T>*>(base + header_doubles * T::size);
  return {h, L, &a};
}

template <class A>
void factor_blocks(const KernelArgs& a) noexcept {
  using T = xsimd::batch<double, A>;
  for (int b = 0; b < a.blocks; ++b) {
    if (!a.block_active[b]) continue;
    LaneChain<A> c = chain_of<A>(a, b);
    if (a.coupled)
      dynamics_kernels::aba_factor_coupled_kernel(c);
    else
      dynamics_kernels::aba_factor_kernel(c);
    // store_inverse_pivot's test (articulated_body.cpp), D > 0 and finite, on every joint: for a
    // double, 0 < D < inf is the same test (false for NaN).
    const T zero(0.0), inf(std::numeric_limits<double>::infinity());
    auto ok = (c.L[0].D > zero) & (c.L[0].D < inf);
    for (int i = 1; i < a.n; ++i) ok = ok & (c.L[i].D > zero) & (c.L[i].D < inf);
    bool lane_ok[T::size];
    ok.store_unaligned(lane_ok);
    for (std::size_t j = 0; j < T::size; ++j) a.ok[static_cast<std::size_t>(b) * T::size + j] = lane_ok[j];
  }
}

template <class A>
void solve_blocks(const KernelArgs& a) noexcept {
  for (int b = 0; b < a.blocks; ++b) {
    if (!a.block_active[b]) continue;
    LaneChain<A> c = chain_of<A>(a, b);
    if (a.coupled)
      dynamics_kernels::aba_solve_coupled_kernel(c);
    else
      dynamics_kernels::aba_solve_kernel(c);
  }
}

}  // namespace
}  // namespace mrm::lanes
