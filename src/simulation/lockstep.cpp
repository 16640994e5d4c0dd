// Lockstep (lockstep.hpp): several simulators' run() with one batched plant.
#include "mrm/simulation/lockstep.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace mrm {

bool can_run_in_lockstep(const Simulator& a) { return a.engine_ == nullptr; }

bool can_run_together(const Simulator& a, const Simulator& b) {
  const SimulationSettings& sa = a.scenario_.simulation;
  const SimulationSettings& sb = b.scenario_.simulation;
  return can_run_in_lockstep(a) && can_run_in_lockstep(b) && sa.control_period == sb.control_period &&
         sa.substeps == sb.substeps && sa.integrator == sb.integrator && same_plant_structure(a.plant_, b.plant_);
}

Lockstep::Lockstep(const std::vector<Simulator*>& sims) : sims_(sims) {
  if (sims.empty()) throw std::invalid_argument("Lockstep: no simulator");
  std::vector<const PlantModel*> models;
  std::vector<PlantData*> data;
  for (Simulator* s : sims) {
    if (!can_run_together(*sims[0], *s)) throw std::invalid_argument("Lockstep: simulators that cannot run together");
    models.push_back(&s->plant_);
    data.push_back(&s->pd_);
    x_.push_back(&s->x_);
    u_prev_.push_back(&s->u_prev_);
    u_.push_back(&s->u_);
  }
  plant_ = std::make_unique<BatchedPlant>(models, data);
  active_.assign(sims.size(), 0);
  stepping_.assign(sims.size(), 0);
  status_.assign(sims.size(), PlantStatus::ok);
  step_status_.assign(sims.size(), PlantStatus::ok);
  reference_class_.assign(sims.size(), 0);
  for (std::size_t l = 0; l < sims.size(); ++l) {
    reference_class_[l] = static_cast<int>(l);
    for (std::size_t c = 0; c < l; ++c)
      if (reference_class_[c] == static_cast<int>(c) && sims[l]->reference_.same_values_as(sims[c]->reference_)) {
        reference_class_[l] = static_cast<int>(c);
        break;
      }
  }
  evaluated_by_.assign(sims.size(), -1);
}

int Lockstep::reference_classes() const noexcept {
  int n = 0;
  for (std::size_t l = 0; l < reference_class_.size(); ++l) n += reference_class_[l] == static_cast<int>(l);
  return n;
}

void Lockstep::share_references_regardless_for_tests() noexcept {
  std::fill(reference_class_.begin(), reference_class_.end(), 0);
}

namespace {
thread_local const LockstepWindow* this_thread_window = nullptr;  // set_lockstep_window_on_this_thread
}  // namespace

void set_lockstep_window_on_this_thread(const LockstepWindow* window) noexcept { this_thread_window = window; }

std::vector<RunSummary> Lockstep::run() {
  const LockstepWindow* window = std::exchange(this_thread_window, nullptr);
  const std::size_t K = sims_.size();
  std::vector<Simulator::RunState> rs(K);
  for (std::size_t l = 0; l < K; ++l) {
    sims_[l]->run_begin(rs[l], nullptr);
    active_[l] = 1;
  }
  if (window && window->entered) window->entered();
  const Simulator& s0 = *sims_[0];
  const int substeps = s0.scenario_.simulation.substeps;
  const Integrator integrator = s0.scenario_.simulation.integrator;
  for (bool any = true; any;) {
    // All active simulators are at the same period k (they started together at t = 0).
    double t = 0.0;
    const Simulator* lead = nullptr;
    for (std::size_t l = 0; l < K; ++l)
      if (active_[l]) {
        lead = sims_[l];
        t = lead->t_;
        break;
      }
    plant_->forward(t, x_.data(), u_prev_.data(), active_.data(), status_.data());  // sense_plant
    // The reference at t_k: evaluated by the first active lane of each class, copied to the
    // others (bitwise the values they would compute: Reference::same_values_as). The lane that
    // evaluated a class last period may be masked now; the next active one evaluates it.
    std::fill(evaluated_by_.begin(), evaluated_by_.end(), -1);
    for (std::size_t l = 0; l < K; ++l) {
      if (!active_[l]) continue;
      Simulator& s = *sims_[l];
      int& by = evaluated_by_[static_cast<std::size_t>(reference_class_[l])];
      if (by < 0) {
        s.sense_reference();
        by = static_cast<int>(l);
      } else {
        const Simulator& from = *sims_[static_cast<std::size_t>(by)];
        s.q_ref_ = from.q_ref_;
        s.dq_ref_ = from.dq_ref_;
        s.ddq_ref_ = from.ddq_ref_;
      }
    }
    for (std::size_t l = 0; l < K; ++l)
      if (active_[l] && !sims_[l]->run_control(rs[l])) active_[l] = 0;
    // integrate(): the substeps, each stopping the lanes that fail at it.
    for (std::size_t l = 0; l < K; ++l) {
      stepping_[l] = active_[l];
      step_status_[l] = PlantStatus::ok;
    }
    double t_begin = t;
    for (int s = 0; s < substeps; ++s) {
      const double t_end = lead->substep_end(s);
      plant_->step(x_.data(), t_begin, t_end - t_begin, u_.data(), integrator, stepping_.data(), status_.data());
      for (std::size_t l = 0; l < K; ++l)
        if (stepping_[l] && status_[l] != PlantStatus::ok) {
          step_status_[l] = status_[l];
          stepping_[l] = 0;
        }
      t_begin = t_end;
    }
    any = false;
    for (std::size_t l = 0; l < K; ++l) {
      if (!active_[l]) continue;
      if (!sims_[l]->run_after_integrate(rs[l], step_status_[l]))
        active_[l] = 0;
      else
        any = true;
    }
  }
  if (window && window->leaving) window->leaving();
  std::vector<RunSummary> out;
  out.reserve(K);
  for (std::size_t l = 0; l < K; ++l) out.push_back(sims_[l]->run_end(rs[l]));
  return out;
}

namespace {
std::atomic<int> mix_up_a{-1}, mix_up_b{-1};  // mix_up_lanes_in_run_all_for_tests
}  // namespace

void mix_up_lanes_in_run_all_for_tests(int a, int b) noexcept {
  mix_up_a = a;
  mix_up_b = b;
}

int lockstep_batch_size(long n, long workers, int lanes) {
  if (n <= 0 || lanes <= 1) return 1;
  workers = std::max(1L, workers);
  // Many rounds: the last ones' imbalance is a small share, and the widest batches win.
  if (n >= workers * static_cast<long>(lanes) * 16) return lanes;
  int best = 1;
  double best_end = std::numeric_limits<double>::infinity();
  std::vector<double> free_at(static_cast<std::size_t>(workers));
  for (int b = 1; b <= lanes; ++b) {
    std::fill(free_at.begin(), free_at.end(), 0.0);
    for (long left = n; left > 0; left -= b) {
      auto first = std::min_element(free_at.begin(), free_at.end());
      *first += static_cast<double>(std::min<long>(b, left)) + kLockstepBatchCost;
    }
    const double end = *std::max_element(free_at.begin(), free_at.end());
    if (end <= best_end) best = b, best_end = end;
  }
  return best;
}

int lockstep_batch_at(long n, long given, long workers, int width) {
  if (given >= n || given < 0) return 0;
  workers = std::max(1L, workers);
  const long w = std::max(1, width), round = workers * w;
  const long last = (n - 1) % round + 1, last_start = n - last;  // the last round's runs, and its start
  if (given < last_start) return static_cast<int>(std::min(w, last_start - given));
  const long q = last / workers, r = last % workers;
  long at = last_start;
  for (long i = 0; i < workers; ++i) {
    const long size = q + (i < r ? 1 : 0);
    if (given < at + size) return static_cast<int>(at + size - given);
    at += size;
  }
  return static_cast<int>(n - given);  // not reached: the last round's batches cover it
}

std::vector<RunSummary> run_all(const std::vector<Simulator*>& sims, int lanes) {
  std::vector<RunSummary> out(sims.size());
  std::vector<unsigned char> done(sims.size(), 0);
  for (std::size_t i = 0; i < sims.size(); ++i) {
    if (done[i]) continue;
    std::vector<std::size_t> group{i};
    done[i] = 1;
    if (lanes > 1 && can_run_in_lockstep(*sims[i]))
      for (std::size_t j = i + 1; j < sims.size() && group.size() < static_cast<std::size_t>(lanes); ++j)
        if (!done[j] && can_run_together(*sims[i], *sims[j])) {
          group.push_back(j);
          done[j] = 1;
        }
    if (group.size() == 1) {
      out[i] = sims[i]->run();
      continue;
    }
    std::vector<Simulator*> g;
    g.reserve(group.size());
    for (std::size_t j : group) g.push_back(sims[j]);
    Lockstep batch(g);
    const int a = mix_up_a, b = mix_up_b;
    if (a >= 0 && b >= 0 && std::max(a, b) < static_cast<int>(g.size())) batch.mix_up_lanes_for_tests(a, b);
    std::vector<RunSummary> r = batch.run();
    for (std::size_t j = 0; j < group.size(); ++j) out[group[j]] = std::move(r[j]);
  }
  return out;
}

}  // namespace mrm
