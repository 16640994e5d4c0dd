// BatchedPlant (batched_plant.hpp): plant_forward and plant_step for K lanes. The dynamics stage
// and the arithmetic around it lanes wide (batched_dynamics.hpp, batched_plant_lanes.hpp) on
// the lanes' fields kept as rows of W lanes; the actuation, friction and sin/cos per lane with
// the scalar path's own functions (dynamics_stage.hpp), their inputs and outputs through the rows.
#include "mrm/plant/batched_plant.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <new>
#include <stdexcept>

#include "../realtime_violation.hpp"
#include "actuation.hpp"
#include "batched_plant_lanes.hpp"
#include "dynamics_stage.hpp"
#include "expression_lanes.hpp"
#include "expression_memo.hpp"
#include "internal.hpp"

namespace mrm {

namespace plant_lanes {
const Kernels* kernels_of_width(int width) noexcept {
  switch (width) {
    case 2:
      return &sse2::kernels;
    case 4:
      return &avx2::kernels;
    case 8:
      return &avx512::kernels;
    default:
      return nullptr;
  }
}
}  // namespace plant_lanes

namespace {

using plant_lanes::Rows;

// Lane l's place at joint 0 in rows of W = 2^shift lanes: lane l % W of block l / W.
double* lane0(const Rows& r, int shift, int l) noexcept { return r.at(l >> shift, 0) + (l & ((1 << shift) - 1)); }

// Lane l's n values from src into rows, and back.
void put(const Rows& r, int shift, int l, int n, const double* src) noexcept {
  double* p = lane0(r, shift, l);
  for (int i = 0; i < n; ++i) p[static_cast<std::size_t>(i) * r.joint] = src[i];
}
void get(const Rows& r, int shift, int l, int n, double* dst) noexcept {
  const double* p = lane0(r, shift, l);
  for (int i = 0; i < n; ++i) dst[i] = p[static_cast<std::size_t>(i) * r.joint];
}

}  // namespace

bool same_plant_structure(const PlantModel& a, const PlantModel& b) { return same_chain_structure(a.model, b.model); }

void BatchedPlant::Free::operator()(double* p) const noexcept { std::free(p); }

// The fault and disturbance expressions of the lanes, slot by slot (joint i's disturbance, a
// lane's e-th fault expression), each slot evaluated lanes wide (expression_lanes.hpp).
struct BatchedPlant::Expressions {
  // One slot's expression in one lane: its memo, where its value goes, and whether the stage
  // reads it (nullptr: always; a fault's flag in PlantInternal::fault_expr_wanted).
  struct Place {
    detail::ExpressionMemo* memo = nullptr;  // nullptr: the lane has no expression in this slot
    double* value = nullptr;
    const unsigned char* wanted = nullptr;
    bool memo_first = false;  // the lane's memo may hold the value (see evaluate_expressions)
  };
  std::vector<detail::ExpressionLanes> slot;        // the disturbance's joints, then the fault expressions
  std::vector<Place> place;                         // [slot * K + lane]
  std::vector<unsigned char> acted, pending, want;  // per lane
  std::vector<double> value;                        // per lane
};

BatchedPlant::BatchedPlant(const std::vector<const PlantModel*>& models, const std::vector<PlantData*>& data)
    : pm_(models), pd_(data) {
  if (models.empty() || models.size() != data.size())
    throw std::invalid_argument("BatchedPlant: one model and one workspace per lane");
  std::vector<const Model*> m;
  std::vector<const Eigen::VectorXd*> arm, kappa;
  for (std::size_t l = 0; l < models.size(); ++l) {
    m.push_back(&models[l]->model);
    arm.push_back(&detail::internal(*data[l]).armature);
    kappa.push_back(&detail::internal(*data[l]).kappa);
  }
  aba_ = std::make_unique<BatchedAba>(m, arm, kappa);
  kernels_ = plant_lanes::kernels_of_width(aba_->width());
  if (kernels_ == nullptr) throw std::logic_error("BatchedPlant: no lane kernels of the dispatched width");
  const auto k = models.size();
  const int n = aba_->dof(), w = aba_->width(), blocks = aba_->blocks();
  shift_ = w == 2 ? 1 : w == 4 ? 2 : 3;  // kernels_of_width: 2, 4 or 8
  // The plant's own fields: 14 of them, each blocks x n rows of w doubles, 64-byte aligned.
  constexpr std::size_t fields = 14;
  const std::size_t field_doubles =
      static_cast<std::size_t>(blocks) * static_cast<std::size_t>(n) * static_cast<std::size_t>(w);
  const std::size_t bytes = (fields * field_doubles * sizeof(double) + 63) / 64 * 64;
  rows_.reset(static_cast<double*>(std::aligned_alloc(64, std::max<std::size_t>(bytes, 64))));
  if (!rows_) throw std::bad_alloc();
  std::fill(rows_.get(), rows_.get() + fields * field_doubles, 0.0);
  args_ = std::make_unique<plant_lanes::Args>();
  plant_lanes::Args& a = *args_;
  a.blocks = blocks;
  a.n = n;
  std::size_t next = 0;
  const auto own = [&]() {
    Rows r{rows_.get() + next * field_doubles, static_cast<std::size_t>(n) * static_cast<std::size_t>(w),
           static_cast<std::size_t>(w)};
    ++next;
    return r;
  };
  for (Rows* r : {&a.xq, &a.xdq, &a.sq, &a.sdq, &a.sum_q, &a.sum_dq, &a.last_q, &a.last_dq, &a.tau, &a.d, &a.phi, &a.fr,
                  &a.gear, &a.rotor})
    *r = own();
  const auto of_aba = [&](BatchedAba::Field f) {
    return Rows{aba_->row(0, 0, f), aba_->block_stride(), aba_->joint_stride()};
  };
  a.Q = of_aba(BatchedAba::Field::Q);
  a.ddq = of_aba(BatchedAba::Field::ddq);
  a.tau_link = of_aba(BatchedAba::Field::tau_link);
  for (std::size_t l = 0; l < k; ++l) {
    const detail::PlantInternal& in = detail::internal(*data[l]);
    put(a.gear, shift_, static_cast<int>(l), n, in.gear.data());
    put(a.rotor, shift_, static_cast<int>(l), n, in.rotor.data());
    actuates_later_.push_back(detail::later_stage_actuates(*models[l], *data[l]));
  }
  expr_ = std::make_unique<Expressions>();
  std::size_t fault_slots = 0;
  for (std::size_t l = 0; l < k; ++l) fault_slots = std::max(fault_slots, detail::internal(*data[l]).fault_expr.size());
  const std::size_t slots = static_cast<std::size_t>(n) + fault_slots;
  expr_->place.resize(slots * k);
  for (std::size_t s = 0; s < slots; ++s) {
    std::vector<const Expression*> lanes_of_slot(k, nullptr);
    for (std::size_t l = 0; l < k; ++l) {
      detail::PlantInternal& in = detail::internal(*data[l]);
      Expressions::Place& p = expr_->place[s * k + l];
      if (s < static_cast<std::size_t>(n)) {
        if (in.disturbance_expr.empty()) continue;
        lanes_of_slot[l] = &in.disturbance_expr[s];
        p = {&in.disturbance_memo[s], &in.disturbance_value[s], nullptr, in.expressions_read_state};
      } else if (const std::size_t e = s - static_cast<std::size_t>(n); e < in.fault_expr.size()) {
        lanes_of_slot[l] = &in.fault_expr[e];
        p = {&in.fault_memo[e], &in.fault_value[e], &in.fault_expr_wanted[e], in.expressions_read_state};
      }
    }
    expr_->slot.emplace_back(lanes_of_slot);
  }
  expr_->acted.assign(k, 0);
  expr_->pending.assign(k, 0);
  expr_->want.assign(k, 0);
  expr_->value.assign(k, 0.0);
  live_.assign(k, 0);
  factored_.assign(k, 0);
  block_active_.assign(static_cast<std::size_t>(blocks), 0);
  flags_.assign(static_cast<std::size_t>(blocks) * static_cast<std::size_t>(w), 0);
  a.block_active = block_active_.data();
}

BatchedPlant::~BatchedPlant() = default;

void BatchedPlant::mark_blocks() noexcept {
  std::fill(block_active_.begin(), block_active_.end(), 0);
  for (int l = 0; l < lanes(); ++l)
    if (live_[static_cast<std::size_t>(l)]) block_active_[static_cast<std::size_t>(l >> shift_)] = 1;
}

void BatchedPlant::evaluate(double t, const Eigen::VectorXd* const* u, bool first_stage, bool last,
                            PlantStatus* status) noexcept {
  const int K = lanes();
  const int n = aba_->dof();
  const int ws = shift_;
  const plant_lanes::Args& a = *args_;
  const Rows& qr = first_stage ? a.xq : a.sq;
  const Rows& dqr = first_stage ? a.xdq : a.sdq;
  unsigned char* live = live_.data();
  // The actuation (plant_forward's, or a later RK4 stage's when it needs one: then at the stage
  // state, which plant_actuate reads from the lane's PlantData), in plant_actuate's two halves
  // per lane around the expressions of all lanes, then into the rows.
  Expressions& ex = *expr_;
  // The state lane l actuates at: the step's at the first stage, else the stage state in its
  // PlantData (copied there from the rows below).
  const auto state_q = [&](int l) -> const Eigen::VectorXd& {
    return first_stage ? x_[l]->q : detail::internal(*pd_[static_cast<std::size_t>(l)]).stage.q;
  };
  const auto state_dq = [&](int l) -> const Eigen::VectorXd& {
    return first_stage ? x_[l]->dq : detail::internal(*pd_[static_cast<std::size_t>(l)]).stage.dq;
  };
  for (int l = 0; l < K; ++l) {
    const auto ul = static_cast<std::size_t>(l);
    ex.acted[ul] = 0;
    ex.pending[ul] = 0;
    if (!live[l] || (!first_stage && !actuates_later_[ul])) continue;
    PlantData& pd = *pd_[ul];
    if (!first_stage) {
      detail::PlantInternal& in = detail::internal(pd);
      get(a.sq, ws, l, n, in.stage.q.data());
      get(a.sdq, ws, l, n, in.stage.dq.data());
    }
    ex.pending[ul] = detail::plant_actuate_begin(*pm_[ul], pd, t, state_q(l), state_dq(l), *u[l], false);
    ex.acted[ul] = 1;
  }
  evaluate_expressions();
  for (int l = 0; l < K; ++l) {
    const auto ul = static_cast<std::size_t>(l);
    if (!ex.acted[ul]) continue;
    PlantData& pd = *pd_[ul];
    if (ex.pending[ul]) detail::plant_actuate_end(*pm_[ul], pd, t, state_q(l), state_dq(l), *u[l], false);
    put(a.tau, ws, l, n, pd.tau.data());
    put(a.d, ws, l, n, pd.d.data());
    put(a.phi, ws, l, n, pd.phi.data());
  }
  // Whether every live lane may reuse the factorization of the last forward() (dynamics_state's
  // reuse with remember, at the first stage: the same (q, dq) as then, nothing factored since).
  bool reuse = first_stage;
  for (int l = 0; l < K && reuse; ++l) reuse = !live[l] || factored_[static_cast<std::size_t>(l)];
  if (reuse) {
    kernels_->same_state(a, flags_.data());
    for (int l = 0; l < K && reuse; ++l) reuse = !live[l] || flags_[static_cast<std::size_t>(l)];
  }
  if (!reuse) {
    for (int l = 0; l < K; ++l) {
      if (!live[l]) continue;
      const PlantModel& pm = *pm_[static_cast<std::size_t>(l)];
      PlantData& pd = *pd_[static_cast<std::size_t>(l)];
      const detail::PlantInternal& in = detail::internal(pd);
      const double* dqp = lane0(dqr, ws, l);
      double* frp = lane0(a.fr, ws, l);
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        frp[k * a.fr.joint] =
            detail::friction_of(pm.model.modules[k].friction, in.friction_kind[k], dqp[k * dqr.joint]);
      }
    }
    for (int b = 0; b < aba_->blocks(); ++b) {
      if (!block_active_[static_cast<std::size_t>(b)]) continue;
      aba_->set_angles(b, qr.at(b, 0), qr.joint, live);
      for (int i = 0; i < n; ++i)
        std::memcpy(aba_->row(b, i, BatchedAba::Field::dq), dqr.at(b, i), dqr.joint * sizeof(double));  // W doubles
    }
    aba_->factor(live);
    for (int l = 0; l < K; ++l) {
      const auto ul = static_cast<std::size_t>(l);
      if (!live[l]) {
        // A masked lane's block may not be solved with the factorization it keeps: should it
        // come back, it factors anew (the same bits).
        factored_[ul] = 0;
        continue;
      }
      factored_[ul] = first_stage && aba_->ok(l);
      if (factored_[ul]) {  // this lane's own only
        double* lq = lane0(a.last_q, ws, l);
        double* ldq = lane0(a.last_dq, ws, l);
        const double* xq = lane0(a.xq, ws, l);
        const double* xdq = lane0(a.xdq, ws, l);
        for (int i = 0; i < n; ++i) {
          const auto k = static_cast<std::size_t>(i) * a.xq.joint;
          lq[k] = xq[k];
          ldq[k] = xdq[k];
        }
      }
      if (!aba_->ok(l)) {
        // As the scalar path stops: its friction is this stage's, its joint force and solve's
        // outputs the last solved stage's (still in the rows, or already in the PlantData).
        PlantData& pd = *pd_[ul];
        if (!first_stage) publish_solve(l, pd);
        get(a.fr, ws, l, n, pd.friction.data());
        status[l] = PlantStatus::singular;
        live[l] = 0;
      }
    }
    mark_blocks();
  }
  kernels_->joint_force(a);
  // A lane mix-up for tests: the solve gets two lanes' joint forces exchanged; the rows get them
  // back (each PlantData its own joint force).
  if (mix_a_ >= 0) aba_->swap_lanes_for_tests(mix_a_, mix_b_);
  aba_->solve();
  if (mix_a_ >= 0) aba_->swap_lanes_for_tests(mix_a_, mix_b_);
  kernels_->ddq_finite(a, flags_.data());
  bool dropped = false;
  for (int l = 0; l < K; ++l) {
    if (!live[l]) continue;
    const bool finite = flags_[static_cast<std::size_t>(l)] != 0;
    if (last || !finite) {  // the PlantData's outputs: the scalar path's of its last stage
      PlantData& pd = *pd_[static_cast<std::size_t>(l)];
      publish_solve(l, pd);
      get(a.fr, ws, l, n, pd.friction.data());
    }
    if (!finite) {
      status[l] = PlantStatus::non_finite;
      live[l] = 0;
      dropped = true;
    }
  }
  if (dropped) mark_blocks();
}

void BatchedPlant::evaluate_expressions() noexcept {
  Expressions& ex = *expr_;
  const auto K = static_cast<std::size_t>(lanes());
  // Per slot: the pending lanes that have its expression and read it get its value, lanes wide.
  // A lane's memo is consulted only when some expression of it reads the state: otherwise a stage
  // that plant_actuate_begin does not reuse has a new t or tau for its expressions (a memo lookup
  // would miss, at the cost of its loads); with state-reading expressions a stage at the same t
  // (RK4's second and third) actuates again, and the memos of those reading only t hold. The
  // memos are updated either way: the control instant's plant_actuate, per lane, reuses them.
  for (std::size_t s = 0; s < ex.slot.size(); ++s) {
    const Expressions::Place* place = ex.place.data() + s * K;
    bool any = false;
    for (std::size_t l = 0; l < K; ++l) {
      const Expressions::Place& p = place[l];
      const bool want = ex.pending[l] && p.memo != nullptr && (p.wanted == nullptr || *p.wanted) &&
                        !(p.memo_first && detail::memo_holds(*p.memo, *p.value));
      ex.want[l] = want ? 1 : 0;
      any = any || want;
    }
    if (!any) continue;
    ex.slot[s].eval(ex.want.data(), ex.value.data());
    for (std::size_t l = 0; l < K; ++l) {
      if (!ex.want[l]) continue;
      *place[l].value = ex.value[l];
      detail::memo_store(*place[l].memo, ex.value[l]);
    }
  }
}

void BatchedPlant::publish_solve(int l, PlantData& pd) const noexcept {
  const int n = aba_->dof();
  const int ws = shift_;
  get(args_->Q, ws, l, n, pd.joint_force.data());
  get(args_->ddq, ws, l, n, pd.ddq.data());
  get(args_->tau_link, ws, l, n, pd.tau_s.data());
}

void BatchedPlant::bind_lanes(PlantState* const* x, const unsigned char* active, PlantStatus* status) noexcept {
  const int n = aba_->dof();
  const int ws = shift_;
  x_ = x;
  for (int l = 0; l < lanes(); ++l) {
    live_[static_cast<std::size_t>(l)] = active[l];
    if (!active[l]) continue;
    status[l] = PlantStatus::ok;
    put(args_->xq, ws, l, n, x[l]->q.data());
    put(args_->xdq, ws, l, n, x[l]->dq.data());
  }
  mark_blocks();
}

void BatchedPlant::forward(double t, PlantState* const* x, const Eigen::VectorXd* const* u, const unsigned char* active,
                           PlantStatus* status) noexcept {
  bind_lanes(x, active, status);
  evaluate(t, u, true, true, status);
}

void BatchedPlant::step(PlantState* const* x, double t, double h, const Eigen::VectorXd* const* u,
                        Integrator integrator, const unsigned char* active, PlantStatus* status) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  const int K = lanes();
  const int n = aba_->dof();
  const int ws = shift_;
  bind_lanes(x, active, status);
  if (integrator == Integrator::semi_implicit_euler) {  // plant_step's, per lane
    evaluate(t, u, true, true, status);
    for (int l = 0; l < K; ++l) {
      if (!live_[static_cast<std::size_t>(l)]) continue;
      PlantState& xl = *x[l];
      xl.dq.noalias() += h * pd_[static_cast<std::size_t>(l)]->ddq;
      xl.q.noalias() += h * xl.dq;
    }
    return;
  }
  // Classical RK4 on the rows (plant_step's rk4_accumulate and rk4_finish, lanes wide).
  for (int k = 0; k < 4; ++k) {
    evaluate(t + detail::rk4_stage_c[k] * h, u, k == 0, k == 3, status);
    kernels_->rk4_accumulate(*args_, k, k < 3 ? detail::rk4_stage_c[k + 1] * h : 0.0);
  }
  kernels_->rk4_finish(*args_, h / 6.0, flags_.data());
  for (int l = 0; l < K; ++l) {
    const auto ul = static_cast<std::size_t>(l);
    if (!live_[ul]) continue;
    get(args_->xq, ws, l, n, x[l]->q.data());
    get(args_->xdq, ws, l, n, x[l]->dq.data());
    if (!flags_[ul]) status[l] = PlantStatus::non_finite;
  }
}

}  // namespace mrm
