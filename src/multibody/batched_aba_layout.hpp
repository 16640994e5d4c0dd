#pragma once
// Private to the batched articulated-body sources: the memory of a BatchedAba and the kernels'
// entry points, one per instruction set (batched_aba_sse2.cpp, _avx2.cpp, _avx512.cpp).
//
// The lanes are cut into blocks of W (the dispatched width). A block is a LaneHeader<T> followed
// by n LaneLink<T>, T = W doubles (one SIMD register; a batch in the kernels, lane l of the block
// at index l). Every field is a T, so a field's place in doubles is its place in
// LaneLink<double> times W: the baseline code (batched_aba.cpp) writes lane values there, and the
// kernels read the same memory as batches.
#include <cstddef>

#include "mrm/multibody/dynamics.hpp"

namespace mrm::lanes {

template <class T>
struct LaneHeader {
  T base_inertia_axis[3];  // DynamicsData::base_inertia_axis
  T gravity[3];            // Model::gravity
};

template <class T>
struct LaneLink {
  // Inputs (per step): sin and cos of q (the scalar path's sin_cos, per lane), dq, Q.
  T sn, cs, dq, Q;
  // Constants of the lane's model.
  T mass, armature, kappa;
  T origin[3], axis[3], com[3];
  T J[9];  // inertia about the joint origin, own frame, column-major (DynamicsData::inertia_about_origin)
  // Outputs and workspace.
  T ddq, tau_link, D;
  T p[3], z[3];
  ArticulatedLinkT<T> art;
};

constexpr std::size_t header_doubles = sizeof(LaneHeader<double>) / sizeof(double);
constexpr std::size_t link_doubles = sizeof(LaneLink<double>) / sizeof(double);
static_assert(sizeof(LaneHeader<double>) % sizeof(double) == 0 && sizeof(LaneLink<double>) % sizeof(double) == 0);

struct KernelArgs {
  double* buf;  // blocks of block_doubles, 64-byte aligned
  std::size_t block_doubles;
  int blocks;
  const unsigned char* block_active;  // blocks
  int n;
  const signed char* kind;    // n
  const unsigned char* diag;  // n: inertia_about_origin_diagonal
  bool coupled;
  unsigned char* ok;  // blocks x W: factor's pivot checks per lane (of the active blocks)
};

struct Kernels {
  int width;
  const char* isa;
  void (*factor)(const KernelArgs&) noexcept;
  void (*solve)(const KernelArgs&) noexcept;
};

namespace sse2 {
extern const Kernels kernels;
}
namespace avx2 {
extern const Kernels kernels;
}
namespace avx512 {
extern const Kernels kernels;
}

}  // namespace mrm::lanes
