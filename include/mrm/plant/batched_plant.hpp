#pragma once
// K plants of the same chain structure stepped together (docs/performance.md, "Episodes in
// lockstep"): plant_forward and plant_step for every active lane at once, with the dynamics stage
// (articulated-body factorization and solve) K lanes wide (mrm/multibody/batched_dynamics.hpp),
// the arithmetic around it lanes wide too (the link-side joint force, the reuse check, RK4's
// stage sums and final combination, the finite checks: src/plant/batched_plant_lanes.hpp, the
// scalar path's operations in its order) on the lanes' fields kept as whole registers (one row
// of W lanes per field and joint), and, per lane, the actuation chain (saturation at the true
// limits, every fault type, disturbance and fault expressions: plant_actuate on the lane's own
// PlantData, its reuse included), friction and sin/cos of the joint angles, each the scalar
// path's own code. Lane l's outputs, state and status are bitwise those of plant_forward /
// plant_step on lane l alone.
//
// After construction nothing allocates, throws, locks or prints.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "mrm/multibody/batched_dynamics.hpp"
#include "mrm/plant/plant.hpp"

namespace mrm {
namespace plant_lanes {
struct Kernels;
struct Args;
}  // namespace plant_lanes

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

  ~BatchedPlant();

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
  // live_ from active, status ok on the active lanes, and the active lanes' state into the rows.
  void bind_lanes(PlantState* const* x, const unsigned char* active, PlantStatus* status) noexcept;
  // block_active_ from live_.
  void mark_blocks() noexcept;
  // One evaluation at each live lane's stage state (the step's x at the first stage, RK4's stage
  // state after it) with u_l: actuate, friction, factor (unless reuse), solve; status[l] set
  // where it fails, and the lane dropped from live_. The outputs (friction, joint_force, ddq,
  // tau_s) go into a lane's PlantData where the scalar path would leave them: at the call's last
  // evaluation (last) and where the lane fails; the stages between stay in the rows.
  void evaluate(double t, const Eigen::VectorXd* const* u, bool first_stage, bool last, PlantStatus* status) noexcept;
  // Lane l's joint force and solve outputs from the rows into pd.
  void publish_solve(int l, PlantData& pd) const noexcept;
  void evaluate_expressions() noexcept;

  std::vector<const PlantModel*> pm_;
  std::vector<PlantData*> pd_;
  std::unique_ptr<BatchedAba> aba_;
  const plant_lanes::Kernels* kernels_ = nullptr;  // of aba_'s width
  int shift_ = 0;                                  // log2 of the width
  std::unique_ptr<plant_lanes::Args> args_;        // the rows of every field the kernels use
  struct Expressions;                              // the lanes' expressions, slot by slot (batched_plant.cpp)
  std::unique_ptr<Expressions> expr_;
  struct Free {
    void operator()(double* p) const noexcept;
  };
  std::unique_ptr<double[], Free> rows_;                         // the plant's own fields (plant_lanes::Args)
  std::vector<unsigned char> live_, factored_, actuates_later_;  // per lane
  std::vector<unsigned char> block_active_, flags_;              // per block; per block x width
  PlantState* const* x_ = nullptr;                               // during forward() and step()
  int mix_a_ = -1, mix_b_ = -1;
};

}  // namespace mrm
