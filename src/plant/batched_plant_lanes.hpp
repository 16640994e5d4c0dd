#pragma once
// Private to the batched plant (batched_plant.cpp): the plant's per-lane arithmetic that has no
// transcendental call, on whole registers, one translation unit per instruction set
// (batched_plant_{sse2,avx2,avx512}.cpp, compiled as the articulated-body kernels are: with
// -ffp-contract=off, CMakeLists.txt). Each kernel performs, lane by lane, the IEEE operations
// of its scalar counterpart in dynamics_stage.hpp in the same order, so a lane's bits are the
// scalar path's (tests/test_lockstep.cpp).
//
// Memory: a field holds one register of W doubles (W = the kernels' width) per block of W lanes
// and joint; joint i of block b at rows.p + b * rows.block + i * rows.joint, lane j of the block
// at index j (the plant's own fields: block = n W, joint = W; the articulated-body algorithm's:
// BatchedAba::row). A kernel touches only the blocks whose block_active flag is set; a lane that
// is not live in an active block computes too, and its results are not used.
#include <cstddef>

namespace mrm::plant_lanes {

struct Rows {
  double* p = nullptr;
  std::size_t block = 0, joint = 0;
  double* at(int b, int i) const noexcept {
    return p + static_cast<std::size_t>(b) * block + static_cast<std::size_t>(i) * joint;
  }
};

struct Args {
  int blocks = 0, n = 0;
  const unsigned char* block_active = nullptr;  // blocks
  Rows xq, xdq;                                 // the state at the step's start (rk4_finish: the new state)
  Rows sq, sdq;                                 // RK4's next stage state
  Rows sum_q, sum_dq;                           // RK4's k1 + 2 k2 + 2 k3 + k4
  Rows last_q, last_dq;                         // the (q, dq) of the last factorization kept for reuse
  Rows tau, d, phi, fr;                         // the lanes' actuation and friction (motor side, N m)
  Rows gear, rotor;                             // gamma, I_m
  Rows Q, ddq, tau_link;                        // the articulated-body algorithm's input and outputs
};

struct Kernels {
  int width;
  const char* isa;
  // Q = joint_force_of(tau, d, fr, phi, gear, rotor) per lane and joint.
  void (*joint_force)(const Args&) noexcept;
  // rk4_accumulate(k, ...) with the stage's velocity dq = (k == 0 ? xdq : sdq) and a = its next
  // stage's c h (0 at k = 3).
  void (*rk4_accumulate)(const Args&, int k, double a) noexcept;
  // rk4_finish: xq, xdq become x0 + h6 sum; finite[l] (blocks x W) whether lane l's are all finite.
  void (*rk4_finish)(const Args&, double h6, unsigned char* finite) noexcept;
  // same[l] (blocks x W, padding lanes included): xq == last_q and xdq == last_dq on every joint
  // (Eigen's ==: IEEE equality).
  void (*same_state)(const Args&, unsigned char* same) noexcept;
  // finite[l] (blocks x W): every ddq of lane l finite.
  void (*ddq_finite)(const Args&, unsigned char* finite) noexcept;
};

// The kernels of the given width (2 sse2, 4 avx2, 8 avx512: BatchedAba::width()); null for another.
const Kernels* kernels_of_width(int width) noexcept;

namespace sse2 {
extern const Kernels kernels;
}
namespace avx2 {
extern const Kernels kernels;
}
namespace avx512 {
extern const Kernels kernels;
}

}  // namespace mrm::plant_lanes
