// BatchedPlant (batched_plant.hpp): plant_forward and plant_step for K lanes, the dynamics stage
// lanes wide, the rest per lane with the scalar path's own functions (dynamics_stage.hpp).
#include "mrm/plant/batched_plant.hpp"

#include <stdexcept>

#include "../realtime_violation.hpp"
#include "dynamics_stage.hpp"
#include "internal.hpp"

namespace mrm {

bool same_plant_structure(const PlantModel& a, const PlantModel& b) { return same_chain_structure(a.model, b.model); }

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
  const auto k = models.size();
  const int n = models[0]->model.dof();
  live_.assign(k, 0);
  factored_.assign(k, 0);
  last_q_.assign(k, Eigen::VectorXd::Zero(n));
  last_dq_.assign(k, Eigen::VectorXd::Zero(n));
  sq_.assign(k, nullptr);
  sdq_.assign(k, nullptr);
}

void BatchedPlant::evaluate(double t, const Eigen::VectorXd* const* q, const Eigen::VectorXd* const* dq,
                            const Eigen::VectorXd* const* u, bool first_stage, unsigned char* live,
                            PlantStatus* status) noexcept {
  const int K = lanes();
  const int n = aba_->dof();
  // The actuation per lane (plant_forward's, or a later RK4 stage's when it needs one), and
  // whether every live lane may reuse the factorization of the last forward() (dynamics_state's
  // reuse with remember, at the first stage: the same (q, dq) as then, nothing factored since).
  bool reuse = first_stage;
  for (int l = 0; l < K; ++l) {
    if (!live[l]) continue;
    const PlantModel& pm = *pm_[static_cast<std::size_t>(l)];
    PlantData& pd = *pd_[static_cast<std::size_t>(l)];
    if (first_stage || detail::later_stage_actuates(pm, pd)) plant_actuate(pm, pd, t, *q[l], *dq[l], *u[l]);
    const auto ul = static_cast<std::size_t>(l);
    reuse = reuse && factored_[ul] && *q[l] == last_q_[ul] && *dq[l] == last_dq_[ul];
  }
  if (!reuse) {
    for (int l = 0; l < K; ++l) {
      if (!live[l]) continue;
      const PlantModel& pm = *pm_[static_cast<std::size_t>(l)];
      PlantData& pd = *pd_[static_cast<std::size_t>(l)];
      const detail::PlantInternal& in = detail::internal(pd);
      const double* dqp = dq[l]->data();
      double* fr = pd.friction.data();
      for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        fr[i] = detail::friction_of(pm.model.modules[k].friction, in.friction_kind[k], dqp[i]);
      }
      aba_->set_state(l, q[l]->data(), dq[l]->data());
    }
    aba_->factor(live);
  }
  for (int l = 0; l < K; ++l) {
    if (!live[l]) continue;
    const auto ul = static_cast<std::size_t>(l);
    if (!reuse) {
      factored_[ul] = first_stage && aba_->ok(l);
      if (factored_[ul]) {
        last_q_[ul] = *q[l];  // no allocation: sized at construction
        last_dq_[ul] = *dq[l];
      }
      if (!aba_->ok(l)) {
        status[l] = PlantStatus::singular;
        live[l] = 0;
        continue;
      }
    }
    PlantData& pd = *pd_[ul];
    const detail::PlantInternal& in = detail::internal(pd);
    for (int i = 0; i < n; ++i) {
      const double Q = detail::joint_force_of(pd.tau[i], pd.d[i], pd.friction[i], pd.phi[i], in.gear[i], in.rotor[i]);
      pd.joint_force[i] = Q;
      aba_->set_joint_force(l, i, Q);
    }
  }
  if (mix_a_ >= 0) aba_->swap_lanes_for_tests(mix_a_, mix_b_);
  aba_->solve();
  for (int l = 0; l < K; ++l) {
    if (!live[l]) continue;
    PlantData& pd = *pd_[static_cast<std::size_t>(l)];
    bool finite = true;
    for (int i = 0; i < n; ++i) {
      const double a = aba_->ddq(l, i);
      pd.ddq[i] = a;
      pd.tau_s[i] = aba_->tau_link(l, i);
      finite = finite && std::isfinite(a);
    }
    if (!finite) {
      status[l] = PlantStatus::non_finite;
      live[l] = 0;
    }
  }
}

void BatchedPlant::bind_lanes(PlantState* const* x, const unsigned char* active, PlantStatus* status) noexcept {
  for (int l = 0; l < lanes(); ++l) {
    const auto ul = static_cast<std::size_t>(l);
    live_[ul] = active[l];
    if (active[l]) status[l] = PlantStatus::ok;
    sq_[ul] = active[l] ? &x[l]->q : nullptr;
    sdq_[ul] = active[l] ? &x[l]->dq : nullptr;
  }
}

void BatchedPlant::forward(double t, PlantState* const* x, const Eigen::VectorXd* const* u, const unsigned char* active,
                           PlantStatus* status) noexcept {
  bind_lanes(x, active, status);
  evaluate(t, sq_.data(), sdq_.data(), u, true, live_.data(), status);
}

void BatchedPlant::step(PlantState* const* x, double t, double h, const Eigen::VectorXd* const* u,
                        Integrator integrator, const unsigned char* active, PlantStatus* status) noexcept {
  MRM_REALTIME_VIOLATION_FOR_TESTS();
  const int K = lanes();
  const int n = aba_->dof();
  bind_lanes(x, active, status);
  if (integrator == Integrator::semi_implicit_euler) {  // plant_step's, per lane
    evaluate(t, sq_.data(), sdq_.data(), u, true, live_.data(), status);
    for (int l = 0; l < K; ++l) {
      if (!live_[static_cast<std::size_t>(l)]) continue;
      PlantState& xl = *x[l];
      xl.dq.noalias() += h * pd_[static_cast<std::size_t>(l)]->ddq;
      xl.q.noalias() += h * xl.dq;
    }
    return;
  }
  for (int k = 0; k < 4; ++k) {
    if (k == 1)
      for (int l = 0; l < K; ++l) {
        const auto ul = static_cast<std::size_t>(l);
        if (!live_[ul]) continue;
        detail::PlantInternal& in = detail::internal(*pd_[ul]);
        sq_[ul] = &in.stage.q;
        sdq_[ul] = &in.stage.dq;
      }
    evaluate(t + detail::rk4_stage_c[k] * h, sq_.data(), sdq_.data(), u, k == 0, live_.data(), status);
    for (int l = 0; l < K; ++l) {
      const auto ul = static_cast<std::size_t>(l);
      if (!live_[ul]) continue;
      PlantData& pd = *pd_[ul];
      detail::PlantInternal& in = detail::internal(pd);
      const double* xdq = x[l]->dq.data();
      detail::rk4_accumulate(k, n, h, x[l]->q.data(), xdq, k == 0 ? xdq : in.stage.dq.data(), pd.ddq.data(),
                             in.rk4_sum_q.data(), in.rk4_sum_dq.data(), in.stage.q.data(), in.stage.dq.data());
    }
  }
  for (int l = 0; l < K; ++l) {
    const auto ul = static_cast<std::size_t>(l);
    if (!live_[ul]) continue;
    detail::PlantInternal& in = detail::internal(*pd_[ul]);
    PlantState& xl = *x[l];
    if (!detail::rk4_finish(n, h, xl.q.data(), xl.dq.data(), in.rk4_sum_q.data(), in.rk4_sum_dq.data(), xl))
      status[l] = PlantStatus::non_finite;
  }
}

}  // namespace mrm
