#pragma once
// The articulated-body algorithm (aba_factor/aba_solve and their coupled variant, dynamics.hpp)
// for K chains of the same structure at once, one SIMD lane per chain: the batched plant's
// dynamics (docs/performance.md, "Episodes in lockstep"). The lane width is chosen at run time
// from the processor (lane_width()): 8 doubles with AVX-512, 4 with AVX2, 2 on baseline x86-64
// (SSE2), one binary; a narrower batch takes a narrower set the processor has (lane_width_for).
// The kernels are those of the scalar path, one template source (src/multibody/aba_kernels.hpp),
// and sin/cos of the joint angles come from the scalar path's function per lane, so lane l's
// outputs are bitwise those of aba_factor/aba_solve on chain l.
//
// After construction nothing allocates, throws, locks or prints.
#include <cstddef>
#include <memory>
#include <vector>

#include "mrm/multibody/dynamics.hpp"
#include "mrm/multibody/model.hpp"

namespace mrm {
namespace lanes {
struct Kernels;
}

// Doubles per SIMD register of the instruction set the dispatch picked on this processor (2, 4
// or 8), and its name ("sse2", "avx2" or "avx512").
int lane_width() noexcept;
const char* lane_isa() noexcept;
// The width a batch of `lanes` lanes runs at (BatchedAba::width()): the narrowest of the
// instruction sets the processor has, up to lane_width()'s, whose width holds it (a batch of 3
// or 4 in AVX2's 4 lanes on an AVX-512 processor, of 2 in SSE2's), so that a part-filled batch
// does not pay for a wide block's empty lanes; lane_width() when none holds it (blocks of that
// width). The bytes are the same at every width.
int lane_width_for(int lanes) noexcept;
// For tests: use the kernels of isa ("sse2", "avx2", "avx512") for every batch from now on, or
// "best" for the dispatch's choice (with lane_width_for's narrower sets for narrower batches);
// false when the processor lacks it. BatchedAba objects take the width at construction: set it
// before building one.
bool force_lane_isa_for_tests(const char* isa) noexcept;

// True when chains a and b can share a batch: same joint count, axis kinds, diagonal inertias
// and rotor coupling (the values may differ).
bool same_chain_structure(const Model& a, const Model& b);

class BatchedAba {
 public:
  // One chain per lane (models outlive nothing: their values are copied); all of the same
  // structure (throws std::invalid_argument otherwise). armature and kappa per lane as in
  // aba_factor / aba_factor_coupled (kappa is read only with rotor_coupling true).
  BatchedAba(const std::vector<const Model*>& lanes, const std::vector<const Eigen::VectorXd*>& armature,
             const std::vector<const Eigen::VectorXd*>& kappa);
  ~BatchedAba();
  BatchedAba(const BatchedAba&) = delete;
  BatchedAba& operator=(const BatchedAba&) = delete;

  int lanes() const noexcept { return lanes_; }
  int dof() const noexcept { return n_; }

  // The lane memory as whole registers, for callers that write and read the fields of all lanes
  // at once (the batched plant): the lanes are cut into blocks() blocks of width() lanes (lane l
  // is lane l % width() of block l / width(); the last block's padding lanes are never read), and
  // field f of joint i of block b is width() contiguous doubles at row(b, i, f), 64-byte aligned.
  // dq, Q: inputs (as set_state and set_joint_force); ddq, tau_link: solve()'s outputs.
  enum class Field : unsigned char { dq, Q, ddq, tau_link };
  int width() const noexcept { return width_; }
  int blocks() const noexcept { return blocks_; }
  double* row(int b, int i, Field f) const noexcept {
    return buf_.get() + static_cast<std::size_t>(b) * block_doubles_ +
           (link0_ + static_cast<std::size_t>(i) * link_doubles_ + field_off_[static_cast<int>(f)]) *
               static_cast<std::size_t>(width_);
  }
  // Doubles from one block's row of a field to the next block's, and from one joint's row of a field to the next
  // joint's (row(b, i + 1, f) - row(b, i, f)).
  std::size_t block_stride() const noexcept { return block_doubles_; }
  std::size_t joint_stride() const noexcept { return link_doubles_ * static_cast<std::size_t>(width_); }
  // sin and cos of the joint angles of block b's lanes whose live flag is set (live: lanes()
  // flags), by the scalar path's function with each lane's cell memo: lane j's q_i is
  // q[i * q_joint_stride + j].
  void set_angles(int b, const double* q, std::size_t q_joint_stride, const unsigned char* live) noexcept;

  // Inputs of lane l, joint i: q, dq for factor(), Q (link side, N m) for solve() (one lane and
  // joint at a time; the batched plant uses row() and set_angles()).
  void set_state(int lane, const double* q, const double* dq) noexcept;
  void set_joint_force(int lane, int i, double Q) noexcept;
  // factor(): aba_factor (or _coupled) on every lane whose active flag is set; ok(l) is its
  // return value (its pivot checks: one vector compare per block and joint). solve(): aba_solve on the same lanes; ddq
  // and tau_link are its outputs.
  void factor(const unsigned char* active) noexcept;
  bool ok(int lane) const noexcept { return ok_[static_cast<std::size_t>(lane)] != 0; }
  void solve() noexcept;
  double ddq(int lane, int i) const noexcept;
  double tau_link(int lane, int i) const noexcept;

  // For tests: exchange the joint forces Q of two lanes (a deliberate lane mix-up; the
  // batch-independence tests must then fail).
  void swap_lanes_for_tests(int a, int b) noexcept;

 private:
  double* slot_at(int lane, int i, std::size_t field) const noexcept;
  int lanes_ = 0, n_ = 0, width_ = 0, blocks_ = 0;
  bool coupled_ = false;
  std::size_t block_doubles_ = 0, link0_ = 0, link_doubles_ = 0;
  std::size_t field_off_[4] = {};  // per Field: its place in a link, in registers
  struct Free {
    void operator()(double* p) const noexcept;
  };
  std::unique_ptr<double[], Free> buf_;
  std::vector<signed char> kind_;
  std::vector<unsigned char> diag_;
  std::vector<DynamicsData::AngleCell> cells_;  // lanes x n
  std::vector<unsigned char> ok_;               // blocks x width (the kernels' pivot checks)
  std::vector<unsigned char> block_active_;
  const lanes::Kernels* kernels_ = nullptr;  // the dispatch's choice at construction
};

}  // namespace mrm
