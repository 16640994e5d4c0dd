// BatchedAba (batched_dynamics.hpp): the lane memory, the per-lane inputs (sin and cos by the
// scalar path's function), the dispatch to the widest instruction set the processor has, and the
// per-lane pivot check. A batch runs on the narrowest of them that holds it (lane_width_for).
#include <xsimd/xsimd.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <stdexcept>

#include "batched_aba_layout.hpp"
#include "dynamics_kernels.hpp"
#include "mrm/multibody/batched_dynamics.hpp"

namespace mrm {

namespace {

const lanes::Kernels* best_kernels() noexcept {
  const auto arch = xsimd::available_architectures();
  if (arch.avx512f) return &lanes::avx512::kernels;
  if (arch.avx2) return &lanes::avx2::kernels;
  return &lanes::sse2::kernels;
}

const lanes::Kernels*& chosen() noexcept {
  static const lanes::Kernels* k = best_kernels();
  return k;
}

// Whether a batch takes the narrowest of the dispatched instruction sets that holds it
// (lane_width_for); false while a test pins one (force_lane_isa_for_tests).
bool& fitting() noexcept {
  static bool f = true;
  return f;
}

// The kernels a batch of `lanes` lanes runs on: with fitting, the narrowest instruction set the
// processor has, no wider than chosen(), whose width holds the batch (chosen() when none does).
const lanes::Kernels* kernels_for(int lanes) noexcept {
  const lanes::Kernels* best = chosen();
  if (!fitting()) return best;
  const auto arch = xsimd::available_architectures();
  for (const lanes::Kernels* k : {&lanes::sse2::kernels, arch.avx2 ? &lanes::avx2::kernels : nullptr,
                                  arch.avx512f ? &lanes::avx512::kernels : nullptr})
    if (k != nullptr && k->width <= best->width && k->width >= lanes) return k;
  return best;
}

using LL = lanes::LaneLink<double>;
using LH = lanes::LaneHeader<double>;
constexpr std::size_t field(std::size_t byte_offset) noexcept { return byte_offset / sizeof(double); }

}  // namespace

int lane_width() noexcept { return chosen()->width; }
const char* lane_isa() noexcept { return chosen()->isa; }
int lane_width_for(int lanes) noexcept { return kernels_for(lanes)->width; }

bool force_lane_isa_for_tests(const char* isa) noexcept {
  const auto arch = xsimd::available_architectures();
  const lanes::Kernels* k = nullptr;
  if (std::strcmp(isa, "sse2") == 0) k = &lanes::sse2::kernels;
  if (std::strcmp(isa, "avx2") == 0 && arch.avx2) k = &lanes::avx2::kernels;
  if (std::strcmp(isa, "avx512") == 0 && arch.avx512f) k = &lanes::avx512::kernels;
  if (std::strcmp(isa, "best") == 0) k = best_kernels();
  if (k == nullptr) return false;
  chosen() = k;
  fitting() = std::strcmp(isa, "best") == 0;
  return true;
}

bool same_chain_structure(const Model& a, const Model& b) {
  if (a.dof() != b.dof() || a.rotor_coupling != b.rotor_coupling) return false;
  const DynamicsData da(a), db(b);
  return da.axis_kind == db.axis_kind && da.inertia_about_origin_diagonal == db.inertia_about_origin_diagonal;
}

void BatchedAba::Free::operator()(double* p) const noexcept { std::free(p); }

BatchedAba::BatchedAba(const std::vector<const Model*>& models, const std::vector<const Eigen::VectorXd*>& armature,
                       const std::vector<const Eigen::VectorXd*>& kappa) {
  if (models.empty() || armature.size() != models.size() || kappa.size() != models.size())
    throw std::invalid_argument("BatchedAba: one model, armature and kappa per lane");
  const lanes::Kernels* k = kernels_for(static_cast<int>(models.size()));
  kernels_ = k;
  width_ = k->width;
  lanes_ = static_cast<int>(models.size());
  n_ = models[0]->dof();
  coupled_ = models[0]->rotor_coupling;
  for (const Model* m : models)
    if (!same_chain_structure(*models[0], *m)) throw std::invalid_argument("BatchedAba: chains of another structure");
  blocks_ = (lanes_ + width_ - 1) / width_;
  link0_ = lanes::header_doubles;
  link_doubles_ = lanes::link_doubles;
  field_off_[static_cast<int>(Field::dq)] = field(offsetof(LL, dq));
  field_off_[static_cast<int>(Field::Q)] = field(offsetof(LL, Q));
  field_off_[static_cast<int>(Field::ddq)] = field(offsetof(LL, ddq));
  field_off_[static_cast<int>(Field::tau_link)] = field(offsetof(LL, tau_link));
  block_doubles_ =
      static_cast<std::size_t>(width_) * (lanes::header_doubles + static_cast<std::size_t>(n_) * lanes::link_doubles);
  const std::size_t bytes = static_cast<std::size_t>(blocks_) * block_doubles_ * sizeof(double);
  buf_.reset(static_cast<double*>(std::aligned_alloc(64, (bytes + 63) / 64 * 64)));
  if (!buf_) throw std::bad_alloc();
  std::fill(buf_.get(), buf_.get() + static_cast<std::size_t>(blocks_) * block_doubles_, 0.0);
  const DynamicsData d0(*models[0]);
  kind_ = d0.axis_kind;
  diag_ = d0.inertia_about_origin_diagonal;
  cells_.assign(static_cast<std::size_t>(lanes_) * static_cast<std::size_t>(n_),
                DynamicsData::AngleCell{std::numeric_limits<long>::min(), 0.0, 1.0});
  ok_.assign(static_cast<std::size_t>(blocks_) * static_cast<std::size_t>(width_), 1);
  block_active_.assign(static_cast<std::size_t>(blocks_), 0);
  // The padding lanes of the last block hold lane 0's chain (finite numbers, never read).
  for (int l = 0; l < blocks_ * width_; ++l) {
    const int src = l < lanes_ ? l : 0;
    const auto s = static_cast<std::size_t>(src);
    const Model& m = *models[s];
    const DynamicsData d(m);
    double* block = buf_.get() + static_cast<std::size_t>(l / width_) * block_doubles_;
    const auto w = static_cast<std::size_t>(width_);
    const auto lane = static_cast<std::size_t>(l % width_);
    auto hdr = [&](std::size_t off) -> double& { return block[off * w + lane]; };
    for (int c = 0; c < 3; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      hdr(field(offsetof(LH, base_inertia_axis)) + cc) = d.base_inertia_axis[c];
      hdr(field(offsetof(LH, gravity)) + cc) = m.gravity[c];
    }
    for (int i = 0; i < n_; ++i) {
      const auto ki = static_cast<std::size_t>(i);
      const JointModule& mod = m.modules[ki];
      auto at = [&](std::size_t off) -> double& {
        return block[(lanes::header_doubles + ki * lanes::link_doubles + off) * w + lane];
      };
      at(field(offsetof(LL, mass))) = mod.mass;
      at(field(offsetof(LL, armature))) = (*armature[s])[i];
      at(field(offsetof(LL, kappa))) = (*kappa[s])[i];
      at(field(offsetof(LL, cs))) = 1.0;
      for (std::size_t c = 0; c < 3; ++c) {
        at(field(offsetof(LL, origin)) + c) = mod.origin[static_cast<Eigen::Index>(c)];
        at(field(offsetof(LL, axis)) + c) = mod.axis[static_cast<Eigen::Index>(c)];
        at(field(offsetof(LL, com)) + c) = mod.com[static_cast<Eigen::Index>(c)];
      }
      for (std::size_t c = 0; c < 9; ++c) at(field(offsetof(LL, J)) + c) = d.inertia_about_origin[ki].data()[c];
    }
  }
}

BatchedAba::~BatchedAba() = default;

double* BatchedAba::slot_at(int lane, int i, std::size_t off) const noexcept {
  const auto w = static_cast<std::size_t>(width_);
  double* block = buf_.get() + static_cast<std::size_t>(lane / width_) * block_doubles_;
  return block + (lanes::header_doubles + static_cast<std::size_t>(i) * lanes::link_doubles + off) * w +
         static_cast<std::size_t>(lane % width_);
}

void BatchedAba::set_state(int lane, const double* q, const double* dq) noexcept {
  DynamicsData::AngleCell* cell = cells_.data() + static_cast<std::size_t>(lane) * static_cast<std::size_t>(n_);
  for (int i = 0; i < n_; ++i) {
    double s, c;
    dynamics_kernels::sin_cos(q[i], cell[i], s, c);
    *slot_at(lane, i, field(offsetof(LL, sn))) = s;
    *slot_at(lane, i, field(offsetof(LL, cs))) = c;
    *slot_at(lane, i, field(offsetof(LL, dq))) = dq[i];
  }
}

void BatchedAba::set_angles(int b, const double* q, std::size_t q_joint_stride, const unsigned char* live) noexcept {
  const auto w = static_cast<std::size_t>(width_);
  const int l0 = b * width_, l1 = std::min(lanes_, l0 + width_);
  double* sn = buf_.get() + static_cast<std::size_t>(b) * block_doubles_ + link0_ * w + field(offsetof(LL, sn)) * w;
  double* cs = buf_.get() + static_cast<std::size_t>(b) * block_doubles_ + link0_ * w + field(offsetof(LL, cs)) * w;
  for (int l = l0; l < l1; ++l) {
    if (!live[l]) continue;
    const auto j = static_cast<std::size_t>(l - l0);
    DynamicsData::AngleCell* cell = cells_.data() + static_cast<std::size_t>(l) * static_cast<std::size_t>(n_);
    for (int i = 0; i < n_; ++i) {
      const auto ki = static_cast<std::size_t>(i);
      dynamics_kernels::sin_cos(q[ki * q_joint_stride + j], cell[i], sn[ki * link_doubles_ * w + j],
                                cs[ki * link_doubles_ * w + j]);
    }
  }
}

void BatchedAba::set_joint_force(int lane, int i, double Q) noexcept { *slot_at(lane, i, field(offsetof(LL, Q))) = Q; }
double BatchedAba::ddq(int lane, int i) const noexcept { return *slot_at(lane, i, field(offsetof(LL, ddq))); }
double BatchedAba::tau_link(int lane, int i) const noexcept { return *slot_at(lane, i, field(offsetof(LL, tau_link))); }

void BatchedAba::factor(const unsigned char* active) noexcept {
  std::fill(block_active_.begin(), block_active_.end(), 0);
  for (int l = 0; l < lanes_; ++l)
    if (active[l]) block_active_[static_cast<std::size_t>(l / width_)] = 1;
  const lanes::KernelArgs a{buf_.get(),   block_doubles_, blocks_,   block_active_.data(), n_, kind_.data(),
                            diag_.data(), coupled_,       ok_.data()};
  kernels_->factor(a);  // ok_ too, for the lanes of the active blocks
}

void BatchedAba::solve() noexcept {
  const lanes::KernelArgs a{buf_.get(),   block_doubles_, blocks_,   block_active_.data(), n_, kind_.data(),
                            diag_.data(), coupled_,       ok_.data()};
  kernels_->solve(a);
}

void BatchedAba::swap_lanes_for_tests(int a, int b) noexcept {
  for (int i = 0; i < n_; ++i)
    std::swap(*slot_at(a, i, field(offsetof(LL, Q))), *slot_at(b, i, field(offsetof(LL, Q))));
}

}  // namespace mrm
