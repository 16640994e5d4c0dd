#pragma once
// K plants of the same chain structure stepped together (docs/performance.md, "Episodes in
// lockstep"): plant_forward and plant_step for every active lane at once, with the dynamics stage
// (articulated-body factorization and solve) K lanes wide (mrm/multibody/batched_dynamics.hpp)
// and, per lane, the actuation chain (saturation at the true limits, every fault type,
// disturbance and fault expressions: plant_actuate on the lane's own PlantData, its reuse
// included), friction and the integrator's sums, each the scalar path's own code. Lane l's
// outputs, state and status are bitwise those of plant_forward / plant_step on lane l alone.
//
// After construction nothing allocates, throws, locks or prints.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "mrm/multibody/batched_dynamics.hpp"
#include "mrm/plant/plant.hpp"

namespace mrm {

// True when plants a and b can share a batch (same_chain_structure of their models).
bool same_plant_structure(const PlantModel& a, const PlantModel& b);

class BatchedPlant {
 public:
  // One plant per lane: its model and its workspace, both owned by the caller and outliving this.
  // Throws std::invalid_argument when the models' structures differ.
  BatchedPlant(const std::vector<const PlantModel*>& models, const std::vector<PlantData*>& data);
  BatchedPlant(const BatchedPlant&) = delete;
  BatchedPlant& operator=(const BatchedPlant&) = delete;

  int lanes() const noexcept { return static_cast<int>(pm_.size()); }

  // plant_forward(pm_l, pd_l, t, x_l.q, x_l.dq, u_l) on every lane l with active[l] set; its
  // status into status[l]. Remembers the (q, dq) it factored per lane for the next step.
  void forward(double t, PlantState* const* x, const Eigen::VectorXd* const* u, const unsigned char* active,
               PlantStatus* status) noexcept;
  // plant_step(pm_l, pd_l, x_l, t, h, u_l, integrator) on every active lane.
  void step(PlantState* const* x, double t, double h, const Eigen::VectorXd* const* u, Integrator integrator,
            const unsigned char* active, PlantStatus* status) noexcept;

  // For tests: exchange two lanes' dynamics inputs inside the next evaluations (a deliberate lane
  // mix-up, which the batch-independence tests must see).
  void mix_up_lanes_for_tests(int a, int b) noexcept {
    mix_a_ = a;
    mix_b_ = b;
  }

 private:
  // live_ from active, status ok on the active lanes, and sq_/sdq_ at their (q, dq) (null elsewhere).
  void bind_lanes(PlantState* const* x, const unsigned char* active, PlantStatus* status) noexcept;
  // One evaluation at each active lane's (t, q_l, dq_l) with u_l: actuate (when act), friction,
  // factor (unless reuse), solve; status[l] set where it fails, and the lane dropped from live.
  void evaluate(double t, const Eigen::VectorXd* const* q, const Eigen::VectorXd* const* dq,
                const Eigen::VectorXd* const* u, bool first_stage, unsigned char* live, PlantStatus* status) noexcept;

  std::vector<const PlantModel*> pm_;
  std::vector<PlantData*> pd_;
  std::unique_ptr<BatchedAba> aba_;
  std::vector<unsigned char> live_, factored_;     // per lane
  std::vector<Eigen::VectorXd> last_q_, last_dq_;  // per lane: the (q, dq) of the last forward()
  std::vector<const Eigen::VectorXd*> sq_, sdq_;   // per lane: the RK4 stage state (in the lane's PlantData)
  int mix_a_ = -1, mix_b_ = -1;
};

}  // namespace mrm
