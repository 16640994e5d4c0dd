#pragma once
// Bench- and test-only: one RK4 plant step (plant_step, src/plant/integrator.cpp) with its
// floating-point operations counted by stage (flop_count.hpp).
//
// What runs, and how faithfully:
//   - the articulated-body algorithm (factorization and solve, both variants): the library's own
//     kernel templates of src/multibody/aba_kernels.hpp, instantiated for flops::Counted through
//     CountedChain (the counterpart of articulated_body.cpp's ScalarChain): the real code;
//   - sin/cos of the joint angles (dynamics_kernels::sin_cos), friction (friction_of,
//     friction_torque), the link-side joint force (joint_force_of), RK4's sums (rk4_accumulate,
//     rk4_finish) and the stage times: double-only functions of the library, re-expressed here on
//     Counted operation by operation, in the library's order. They are checked bitwise against the
//     library (CountedPlant's caller compares the state after each step with plant_step's, and
//     the test compares sin_cos and friction directly), which a different operation or order would
//     almost surely fail;
//   - the actuation (saturation, faults, the disturbance's muParser expressions): the library's
//     plant_actuate in double, not counted (callgrind instructions instead; docs/performance.md).
#include <array>
#include <stdexcept>
#include <vector>

#include "flop_count.hpp"
#include "multibody/aba_kernels.hpp"
#include "plant/dynamics_stage.hpp"  // rk4_stage_c; includes internal.hpp

namespace mrm::flops {

struct PlantCounts {
  Counts sin_cos, friction, factor, joint_force, solve, rk4, sample_solve;
  Counts total() const noexcept {
    Counts t;
    t += sin_cos, t += friction, t += factor, t += joint_force, t += solve, t += rk4, t += sample_solve;
    return t;
  }
};

// dynamics_kernels::sin_cos on Counted, operation by operation.
inline void counted_sin_cos(Counted q, DynamicsData::AngleCell& memo, Counted& s, Counted& c) noexcept {
  if (!(std::abs(q) < 1e6)) {
    s = std::sin(q);
    c = std::cos(q);
    return;
  }
  const long cell = static_cast<long>((q * 256.0).value());
  const Counted g = Counted(static_cast<double>(cell)) * (1.0 / 256.0);
  if (cell != memo.cell) {
    memo.cell = cell;
    memo.sin = std::sin(g).value();
    memo.cos = std::cos(g).value();
  }
  const Counted e = q - g, e2 = e * e;
  const Counted se = e * (1.0 - e2 * (1.0 / 6.0 - e2 * (1.0 / 120.0)));
  const Counted ce = 1.0 - e2 * (0.5 - e2 * (1.0 / 24.0 - e2 * (1.0 / 720.0)));
  s = Counted(memo.sin) * ce + Counted(memo.cos) * se;
  c = Counted(memo.cos) * ce - Counted(memo.sin) * se;
}

// friction_torque (src/multibody/model.cpp) and friction_of (src/plant/dynamics_stage.hpp) on Counted.
inline Counted counted_friction_torque(const Friction& f, Counted dq) noexcept {
  const Counted breakaway = Counted(f.coulomb) + Counted(f.stribeck) * std::exp(Counted(-f.stribeck_decay) * dq * dq);
  return Counted(f.viscous) * dq + breakaway * std::tanh(dq / Counted(f.smoothing_velocity));
}
inline Counted counted_friction_of(const Friction& f, unsigned char kind, Counted dq) noexcept {
  switch (kind) {
    case 0:
      return Counted(f.viscous) * dq;
    case 1:
      return Counted(f.viscous) * dq + Counted(f.coulomb) * std::tanh(dq / Counted(f.smoothing_velocity));
    default:
      return counted_friction_torque(f, dq);
  }
}

// The kernels' chain (aba_kernels.hpp's contract) on Counted lanes of one episode.
struct CountedChain {
  using T = Counted;
  using V = dynamics_kernels::V3T<Counted>;
  const Model* model = nullptr;
  const DynamicsData* d = nullptr;
  PlantCounts* counts = nullptr;
  std::vector<std::array<Counted, 3>> origin_, axis_, com_, p_, z_;
  std::vector<Counted> mass_, armature_, kappa_, q_, dq_, Q_, ddq_, tau_link_;
  std::vector<std::array<Counted, 9>> J_;
  std::vector<ArticulatedLinkT<Counted>> art_;
  std::vector<DynamicsData::AngleCell> cells_;

  CountedChain(const Model& m, const DynamicsData& dd, const detail::PlantInternal& in, PlantCounts& c)
      : model(&m), d(&dd), counts(&c) {
    const auto n = static_cast<std::size_t>(dd.n);
    origin_.resize(n), axis_.resize(n), com_.resize(n), p_.resize(n), z_.resize(n), J_.resize(n), art_.resize(n);
    mass_.resize(n), armature_.resize(n), kappa_.resize(n), q_.resize(n), dq_.resize(n), Q_.resize(n);
    ddq_.resize(n), tau_link_.resize(n);
    cells_ = dd.angle_cell;  // DynamicsData's start: no cell remembered
    for (std::size_t i = 0; i < n; ++i) {
      const JointModule& jm = m.modules[i];
      for (int k = 0; k < 3; ++k) {
        origin_[i][static_cast<std::size_t>(k)] = jm.origin[k];
        axis_[i][static_cast<std::size_t>(k)] = jm.axis[k];
        com_[i][static_cast<std::size_t>(k)] = jm.com[k];
      }
      for (int k = 0; k < 9; ++k) J_[i][static_cast<std::size_t>(k)] = dd.inertia_about_origin[i].data()[k];
      mass_[i] = jm.mass;
      armature_[i] = in.armature[static_cast<Eigen::Index>(i)];
      kappa_[i] = in.kappa[static_cast<Eigen::Index>(i)];
    }
  }
  static std::size_t u(int i) noexcept { return static_cast<std::size_t>(i); }
  int n() const noexcept { return d->n; }
  int kind(int i) const noexcept { return d->axis_kind[u(i)]; }
  bool inertia_diagonal(int i) const noexcept { return d->inertia_about_origin_diagonal[u(i)] != 0; }
  const Counted* origin(int i) const noexcept { return origin_[u(i)].data(); }
  const Counted* axis(int i) const noexcept { return axis_[u(i)].data(); }
  const Counted* com(int i) const noexcept { return com_[u(i)].data(); }
  Counted mass(int i) const noexcept { return mass_[u(i)]; }
  Counted armature(int i) const noexcept { return armature_[u(i)]; }
  Counted kappa(int i) const noexcept { return kappa_[u(i)]; }
  Counted J(int i, int r, int c) const noexcept { return J_[u(i)][u(r + 3 * c)]; }
  dynamics_kernels::M3T<Counted> Jm(int i) const noexcept {
    const auto& p = J_[u(i)];
    return {{p[0], p[1], p[2]}, {p[3], p[4], p[5]}, {p[6], p[7], p[8]}};
  }
  V base_inertia_axis() const noexcept {
    return {d->base_inertia_axis[0], d->base_inertia_axis[1], d->base_inertia_axis[2]};
  }
  V gravity() const noexcept { return {model->gravity[0], model->gravity[1], model->gravity[2]}; }
  Counted dq(int i) const noexcept { return dq_[u(i)]; }
  void sin_cos(int i, Counted& s, Counted& c) noexcept {
    const StageScope scope(counts->sin_cos);
    counted_sin_cos(q_[u(i)], cells_[u(i)], s, c);
  }
  Counted* p(int i) noexcept { return p_[u(i)].data(); }
  Counted* z(int i) noexcept { return z_[u(i)].data(); }
  ArticulatedLinkT<Counted>& link(int i) noexcept { return art_[u(i)]; }
  // articulated_body.cpp's store_inverse_pivot.
  static bool pivot(ArticulatedLinkT<Counted>& L, const Counted& D, int) noexcept {
    if (!(D > 0.0) || !std::isfinite(D)) return false;
    L.inv_D = 1.0 / D;
    return true;
  }
  Counted Q(int i) const noexcept { return Q_[u(i)]; }
  void set_out(int i, const Counted& qdd, const Counted& tl) noexcept {
    ddq_[u(i)] = qdd;
    tau_link_[u(i)] = tl;
  }
};

// plant_step's RK4 (src/plant/integrator.cpp) with the stages above. Holds its own PlantData for
// the actuation (plant_actuate, in double).
class CountedPlant {
 public:
  explicit CountedPlant(const PlantModel& pm)
      : pm_(pm), pd_(pm), in_(detail::internal(pd_)), chain_(pm.model, pd_.dyn, in_, counts_) {
    const auto n = static_cast<Eigen::Index>(pm.model.dof());
    sq_.resize(n), sdq_.resize(n);
    if (n > static_cast<Eigen::Index>(friction_.size()))
      throw std::invalid_argument("CountedPlant: more than 64 joints");
    sum_q_.assign(static_cast<std::size_t>(n), Counted(0.0));
    sum_dq_ = sum_q_;
  }
  PlantCounts& counts() noexcept { return counts_; }

  // One RK4 step from x (in, out) at t over h with u held. Counts one more joint force and
  // solve for the simulator's sensor sample at (t_k, x_k), whose factorization the first stage
  // shares (the sample's actuation is u_{k-1}'s; a solve's operations do not depend on values).
  // false: singular or not finite (plant_step's non-ok).
  bool step(PlantState& x, double t, double h, const Eigen::VectorXd& u) {
    const int n = pm_.model.dof();
    const bool later_actuates = !pm_.faults.empty() || !in_.disturbance_expr.empty();
    const Counted ch = h;
    for (int k = 0; k < 4; ++k) {
      double tk = t;
      if (k > 0) {
        const StageScope scope(counts_.rk4);
        tk = (Counted(t) + Counted(detail::rk4_stage_c[k]) * ch).value();
      }
      const Eigen::VectorXd& q = k == 0 ? x.q : sq_;
      const Eigen::VectorXd& dq = k == 0 ? x.dq : sdq_;
      if (k == 0 || later_actuates) plant_actuate(pm_, pd_, tk, q, dq, u);
      for (int i = 0; i < n; ++i) {
        chain_.q_[CountedChain::u(i)] = q[i];
        chain_.dq_[CountedChain::u(i)] = dq[i];
      }
      {
        const StageScope scope(counts_.friction);
        for (int i = 0; i < n; ++i)
          friction_[static_cast<std::size_t>(i)] =
              counted_friction_of(pm_.model.modules[static_cast<std::size_t>(i)].friction,
                                  in_.friction_kind[static_cast<std::size_t>(i)], chain_.dq_[CountedChain::u(i)]);
      }
      {
        const StageScope scope(counts_.factor);
        const bool ok = pm_.model.rotor_coupling ? dynamics_kernels::aba_factor_coupled_kernel(chain_)
                                                 : dynamics_kernels::aba_factor_kernel(chain_);
        if (!ok) return false;
      }
      solve(counts_.joint_force, counts_.solve);
      if (k == 0) solve(counts_.sample_solve, counts_.sample_solve);  // the sensor sample's
      for (int i = 0; i < n; ++i)
        if (!std::isfinite(chain_.ddq_[CountedChain::u(i)])) return false;
      const StageScope scope(counts_.rk4);
      accumulate(k, n, ch, x, k == 0 ? nullptr : &sdq_);
    }
    const StageScope scope(counts_.rk4);
    const Counted h6 = ch / 6.0;
    bool finite = true;
    for (int i = 0; i < n; ++i) {
      const auto s = static_cast<std::size_t>(i);
      const Counted qi = Counted(x.q[i]) + h6 * sum_q_[s], dqi = Counted(x.dq[i]) + h6 * sum_dq_[s];
      x.q[i] = qi.value();
      x.dq[i] = dqi.value();
      finite = finite && std::isfinite(qi) && std::isfinite(dqi);
    }
    return finite;
  }

 private:
  // dynamics_solve (src/plant/dynamics_stage.cpp): joint_force_of per joint, then the solve.
  void solve(Counts& force_counts, Counts& solve_counts) {
    const int n = pm_.model.dof();
    {
      const StageScope scope(force_counts);
      for (int i = 0; i < n; ++i) {
        const auto s = static_cast<std::size_t>(i);
        const Counted g = in_.gear[i], Im = in_.rotor[i];
        const Counted motor_side =
            Counted(pd_.tau[i]) - Counted(pd_.d[i]) - friction_[s] + Im * g * Counted(pd_.phi[i]);
        chain_.Q_[s] = g * motor_side;
      }
    }
    const StageScope scope(solve_counts);
    if (pm_.model.rotor_coupling)
      dynamics_kernels::aba_solve_coupled_kernel(chain_);
    else
      dynamics_kernels::aba_solve_kernel(chain_);
  }
  // rk4_accumulate (src/plant/dynamics_stage.hpp): stage k's (dq, ddq) into the sums, and the next
  // stage's state into (sq_, sdq_). dq: the stage's velocities (x.dq at k = 0).
  void accumulate(int k, int n, Counted h, const PlantState& x, const Eigen::VectorXd* stage_dq) {
    constexpr double weight[4] = {1.0, 2.0, 2.0, 1.0};
    const Counted a = k < 3 ? Counted(detail::rk4_stage_c[k + 1]) * h : Counted(0.0);
    for (int i = 0; i < n; ++i) {
      const auto s = static_cast<std::size_t>(i);
      const Counted vi = stage_dq ? (*stage_dq)[i] : x.dq[i], ai = chain_.ddq_[s];
      if (k == 0) {
        sum_q_[s] = vi;
        sum_dq_[s] = ai;
      } else {
        sum_q_[s] += Counted(weight[k]) * vi;
        sum_dq_[s] += Counted(weight[k]) * ai;
      }
      if (k < 3) {
        sq_[i] = (Counted(x.q[i]) + a * vi).value();
        sdq_[i] = (Counted(x.dq[i]) + a * ai).value();
      }
    }
  }

  const PlantModel& pm_;
  PlantData pd_;
  detail::PlantInternal& in_;
  PlantCounts counts_;
  CountedChain chain_;
  std::array<Counted, 64> friction_{};
  Eigen::VectorXd sq_, sdq_;
  std::vector<Counted> sum_q_, sum_dq_;
};

}  // namespace mrm::flops
