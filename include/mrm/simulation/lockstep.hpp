#pragma once
// Episodes in lockstep (docs/performance.md, "Episodes in lockstep"): several simulators' run()
// together, the plant of all of them stepped at once by a BatchedPlant (one SIMD lane per
// episode, mrm/plant/batched_plant.hpp), and per simulator its own sensors, reference,
// controller and record stage. A simulator that stops (diverged, or at its last period) is
// masked; the others go on. Each summary is bitwise the one the simulator's own run() gives.
// Lanes whose references give the same values (Reference::same_values_as: a campaign that varies
// faults, masses, noise or a parameter the reference does not read) share one evaluation of the
// reference per period: the first active lane of the class evaluates it, the others copy it.
//
// Simulators can run together when can_run_together() says so: our plant (no other engine), the
// same chain structure, control period, substeps and integrator. Anything else runs alone.
#include <functional>
#include <memory>
#include <vector>

#include "mrm/plant/batched_plant.hpp"
#include "mrm/simulation/simulator.hpp"

namespace mrm {

// Whether a can run in lockstep at all (our plant integrates it).
bool can_run_in_lockstep(const Simulator& a);
// Whether a and b can share one lockstep batch.
bool can_run_together(const Simulator& a, const Simulator& b);

class Lockstep {
 public:
  // The simulators (not owned; all pairwise can_run_together); throws std::invalid_argument
  // otherwise. Builds the batched plant (allocates); run() then allocates nothing per period.
  explicit Lockstep(const std::vector<Simulator*>& sims);
  // run() of every simulator, without trajectory output; the summaries in the simulators' order.
  std::vector<RunSummary> run();
  // For tests: a deliberate lane mix-up (BatchedPlant::mix_up_lanes_for_tests).
  void mix_up_lanes_for_tests(int a, int b) noexcept { plant_->mix_up_lanes_for_tests(a, b); }
  // How many evaluations of the reference a period costs when all lanes are active: the number of
  // classes of lanes with the same reference values.
  int reference_classes() const noexcept;
  // For tests: a deliberately wrong sharing, every lane's reference taken from one evaluation
  // whether or not the references are the same (call before run()).
  void share_references_regardless_for_tests() noexcept;

 private:
  std::vector<Simulator*> sims_;
  std::unique_ptr<BatchedPlant> plant_;
  std::vector<PlantState*> x_;
  std::vector<const Eigen::VectorXd*> u_prev_, u_;
  std::vector<unsigned char> active_, stepping_;
  std::vector<PlantStatus> status_, step_status_;
  std::vector<int> reference_class_;  // per lane: the first lane whose reference gives its values
  std::vector<int> evaluated_by_;     // per class (its first lane): the lane that evaluated it this period, or -1
};

// A window of a Lockstep::run without allocation, to overlap with work that must not meet an
// allocation made by another thread of the process: MPI_Init, which may patch the C library's
// memory functions while it runs (app/commands/campaign_mpi.cpp). Set on a thread, it applies to
// that thread's next Lockstep::run, once: `entered` is called when the run's allocations before
// its loop are made, `leaving` (which may block) before its first allocation after the loop.
// Between the two the run allocates nothing (tests/test_realtime_alloc.cpp).
struct LockstepWindow {
  std::function<void()> entered, leaving;
};
void set_lockstep_window_on_this_thread(const LockstepWindow* window) noexcept;  // null: none

// run() of each simulator, in lockstep batches of at most `lanes` (grouped by can_run_together, in
// order of first appearance; alone when it cannot batch): the summaries in the simulators' order.
std::vector<RunSummary> run_all(const std::vector<Simulator*>& sims, int lanes);

// The size of the batches for n runs handed out one batch at a time to `workers` workers, at most
// `lanes` a batch: the size whose last worker finishes first, in a model where a batch of k runs
// costs k + kLockstepBatchCost runs' time (the lanes-wide part of a period) and the next batch
// goes to the first worker free; ties go to the larger batch. 40 runs on 2 workers at 8 lanes:
// 7 (batches 7 7 7 7 7 5, three for each worker) instead of 8 (three batches against two).
// The rows do not depend on it (bitwise the same at any batch size). 1 when lanes <= 1 or n <= 0.
// No hand-out calls it now: campaigns, MPI and tune take batches of the full width with the last
// round split (lockstep_batch_at), which in this model is never worse (test
// Lockstep.TheFullWidthIsBestUnderTheSplit); it stays as that model.
int lockstep_batch_size(long n, long workers, int lanes);

// The size of the batch that starts at run `given` of n handed out one batch at a time to `workers`
// workers in batches of `width` (its callers pass the full --lanes width): `width` in the full
// rounds (of workers x width runs), and the last round's runs split into `workers` batches as
// equal as possible (the larger first), so that the workers end together: 40 on 2 at 7 is 7 7 7 7 6 6 (each worker 20
// runs in 3 batches) instead of 7 7 7 7 7 5 (21 against 19). 0 when given >= n. The rows do not
// depend on it. A batch handed out at `given` ends where the next one starts.
int lockstep_batch_at(long n, long given, long workers, int width);

// A batch's cost beyond its runs, in runs (the model of lockstep_batch_size): the lanes-wide part
// of a lockstep period, about 2.5 lanes' worth of the per-lane stages (bench/lockstep_profile.sh,
// docs/performance.md: 298 of 1252 ns at 8 lanes on fault_robustness.yaml).
inline constexpr double kLockstepBatchCost = 2.5;

// For tests of run_all's users (tune, benchmark, campaigns): while set, every batch run_all builds
// of more than max(a, b) lanes gets mix_up_lanes_for_tests(a, b) (a deliberate lane mix-up);
// a < 0 clears it. Process-wide; not for use while other threads call run_all.
void mix_up_lanes_in_run_all_for_tests(int a, int b) noexcept;

}  // namespace mrm
