#include "mrm/pil/pil_run.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "mrm/core/input_error.hpp"
#include "mrm/output/run_output.hpp"
#include "mrm/pil/replay.hpp"
#include "mrm/simulation/firmware_config.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/version.hpp"

namespace mrm::pil {

namespace {

// The joint positions at the recorded instants (the trajectory's rows).
class PositionRows final : public TrajectorySink {
 public:
  void begin(const Simulator& sim) override {
    n_ = sim.dof();
    t_.clear();
    q_.clear();
  }
  void row(const Simulator& sim) override {
    t_.push_back(sim.time());
    for (int i = 0; i < n_; ++i) q_.push_back(sim.state().q[i]);
  }
  void end(const Simulator&) override {}
  std::size_t rows() const noexcept { return t_.size(); }
  double t(std::size_t r) const { return t_[r]; }
  double q(std::size_t r, int i) const { return q_[r * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i)]; }

 private:
  int n_ = 0;
  std::vector<double> t_, q_;
};

nlohmann::json stats_json(const RunSummary& s) {
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t i = 0; i < s.joints.size(); ++i)
    joints.push_back({{"joint", i + 1},
                      {"rmse_rad", s.joints[i].rmse},
                      {"max_abs_error_rad", s.joints[i].max_abs_error},
                      {"max_abs_tau_Nm", s.joints[i].max_abs_tau},
                      {"u_total_variation_Nm", s.joints[i].u_total_variation}});
  return {{"steps", s.steps},
          {"diverged", s.diverged},
          {"diverged_at_s", s.diverged ? nlohmann::json(s.diverged_at) : nlohmann::json(nullptr)},
          {"wall_time_s", s.wall_time_s},
          {"joints", joints}};
}

}  // namespace

int default_max_emulators() {
  const unsigned cores = std::thread::hardware_concurrency();
  return 4 * static_cast<int>(cores == 0 ? 1 : cores);
}

RunSummary run_pil(const Scenario& scenario, const PilOptions& options, OutputTransaction& out,
                   nlohmann::json& report) {
  const Target& target = target_named(options.target, {"command line", 0, "--target"});
  const std::string image = firmware_image(target, options.firmware, {"command line", 0, "--firmware"});
  const int n = scenario.model.dof();
  const int limit = options.max_emulators > 0 ? options.max_emulators : default_max_emulators();
  if (n > limit)
    throw InputError(
        SourceLocation{"command line", 0, "--max-emulators"},
        fmt::format("at most {} emulated processors on this machine ({}; 4 per core by default): {} has {} "
                    "joints",
                    limit, options.max_emulators > 0 ? "--max-emulators" : "the default", scenario.model.name, n));
  // The host's run of the same scenario: it checks the whole scenario as `simulate` does.
  const SourceLocation controller_key{"command line", 0, "--controller"};
  auto host = make_simulator(scenario, options.controller, controller_key);
  const std::vector<mrm_jc_config> configs = firmware_configs(host->scenario(), target.real_size);

  // One processor per joint, each configured with its own module's config.
  const auto start_up = std::chrono::steady_clock::now();
  std::vector<std::unique_ptr<JointEmulator>> joints;
  for (int i = 0; i < n; ++i) {
    auto e = std::make_unique<JointEmulator>(target, image, fmt::format("joint {}", i + 1), options.emulator,
                                             SourceLocation{"command line", 0, "--firmware"});
    const mrm_link_config_reply r = e->configure(configs[static_cast<std::size_t>(i)]);
    if (r.status != MRM_JC_OK)
      throw InputError(host->scenario().controller.where,
                       fmt::format("a controller joint {}'s {} firmware accepts: it refused gain {}: {}", i + 1,
                                   target.name, r.gain, r.expected));
    joints.push_back(std::move(e));
  }
  const double start_up_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_up).count();
  std::vector<std::string> command = joints.front()->command();

  PositionRows host_rows, pil_rows;
  const RunSummary host_summary = host->run(&host_rows);

  EmulatedArmController* emulated = nullptr;
  auto pil = make_simulator(scenario, options.controller, controller_key, [&](std::unique_ptr<ArmController>) {
    auto c =
        std::make_unique<EmulatedArmController>(std::move(joints), scenario.simulation.control_period, options.link);
    emulated = c.get();
    return c;
  });
  RunSummary summary = write_run(*pil, out, "", &pil_rows);
  if (!emulated->error().empty()) throw LinkError(emulated->error());
  emulated->finish();

  // The closed-loop difference: q_pil - q_host at the recorded instants both runs reached.
  const std::size_t rows = std::min(host_rows.rows(), pil_rows.rows());
  nlohmann::json joints_json = nlohmann::json::array();
  for (int i = 0; i < n; ++i) {
    double sum_sq = 0.0, max_abs = 0.0;
    for (std::size_t r = 0; r < rows; ++r) {
      const double d = pil_rows.q(r, i) - host_rows.q(r, i);
      sum_sq += d * d;
      max_abs = std::max(max_abs, std::abs(d));
    }
    const ModuleStats& st = emulated->stats()[static_cast<std::size_t>(i)];
    nlohmann::json j = {
        {"joint", i + 1},
        {"rmse_rad",
         {{"pil", summary.joints[static_cast<std::size_t>(i)].rmse},
          {"host", host_summary.joints[static_cast<std::size_t>(i)].rmse}}},
        {"max_abs_error_rad",
         {{"pil", summary.joints[static_cast<std::size_t>(i)].max_abs_error},
          {"host", host_summary.joints[static_cast<std::size_t>(i)].max_abs_error}}},
        {"q_difference_rms_rad", rows > 0 ? std::sqrt(sum_sq / static_cast<double>(rows)) : 0.0},
        {"q_difference_max_abs_rad", max_abs},
        {"updates", st.updates},
        {"lost_frames", st.lost},
        {"instructions_per_update",
         {{"mean", st.mean_instructions()}, {"min", st.instructions_min}, {"max", st.instructions_max}}}};
    joints_json.push_back(j);
  }
  const double duration = summary.duration > 0.0 ? summary.duration : scenario.simulation.control_period;
  report = nlohmann::json::object();
  report["made_by"] = {{"program", std::string("mrm-ftc ") + kVersion},
                       {"command", options.provenance},
                       {"emulator", command},
                       {"qemu", qemu_version()}};
  report["scenario"] = scenario.file;
  report["robot"] = scenario.model.name;
  report["controller"] = host->scenario().controller.type;
  report["target"] = {{"name", target.name},
                      {"cpu", target.cpu},
                      {"machine", target.machine},
                      {"precision", target.real_size == 4 ? "float" : "double"},
                      {"image", image}};
  report["link"] = {{"transport", "semihosting console on the emulator's stdin/stdout pipes, one per joint"},
                    {"delay_periods", options.link.delay_periods},
                    {"lost_frames", options.link.lost_frames},
                    {"seed", options.link.seed},
                    {"timeout_s", options.emulator.timeout_s},
                    {"icount_shift", options.emulator.icount_shift}};
  report["compared_rows"] = rows;
  report["joints"] = joints_json;
  report["pil"] = stats_json(summary);
  report["host"] = stats_json(host_summary);
  report["wall_time"] = {{"emulators_start_s", start_up_s},
                         {"pil_loop_s", summary.wall_time_s},
                         {"pil_per_simulated_second", summary.wall_time_s / duration},
                         {"host_loop_s", host_summary.wall_time_s},
                         {"host_per_simulated_second", host_summary.wall_time_s / duration}};
  report["units"] = {{"torques", "motor side, N m"}, {"errors", "rad"}};
  out.write_text("pil.json", report.dump(2) + "\n");
  return summary;
}

}  // namespace mrm::pil
