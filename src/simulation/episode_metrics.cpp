#include "mrm/simulation/episode_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrm {

const char* to_string(DivergenceCause cause) noexcept {
  switch (cause) {
    case DivergenceCause::none:
      return "";
    case DivergenceCause::controller_non_finite:
      return "the controller produced a non-finite command";
    case DivergenceCause::plant_non_finite:
      return "plant: non_finite";
    case DivergenceCause::plant_singular:
      return "plant: singular";
    case DivergenceCause::speed_limit:
      return "joint speed beyond simulation.max_speed";
    case DivergenceCause::controller_failed:
      return "the controller gave no command (ControlStatus::failed)";
    case DivergenceCause::plant_engine_warning:
      return "plant: the engine (MuJoCo) warned (bad acceleration, position or velocity, or a full buffer)";
    case DivergenceCause::reference_non_finite:
      return "the reference gave a non-finite value (not the controller)";
    case DivergenceCause::disturbance_non_finite:
      return "the disturbance gave a non-finite value (not the controller)";
    case DivergenceCause::controller_crashed:
      return "the episode's child process died (campaign --isolate: e.g. the plugin crashed)";
  }
  return "";
}

const char* divergence_cause_name(DivergenceCause cause) noexcept {
  switch (cause) {
    case DivergenceCause::none:
      return "none";
    case DivergenceCause::controller_non_finite:
      return "controller_non_finite";
    case DivergenceCause::plant_non_finite:
      return "plant_non_finite";
    case DivergenceCause::plant_singular:
      return "plant_singular";
    case DivergenceCause::speed_limit:
      return "speed_limit";
    case DivergenceCause::controller_failed:
      return "controller_failed";
    case DivergenceCause::plant_engine_warning:
      return "plant_engine_warning";
    case DivergenceCause::reference_non_finite:
      return "reference_non_finite";
    case DivergenceCause::disturbance_non_finite:
      return "disturbance_non_finite";
    case DivergenceCause::controller_crashed:
      return "controller_crashed";
  }
  return "none";
}

namespace {

JointStats& joint(EpisodeMetrics& m, int j) { return m.joints[static_cast<std::size_t>(j)]; }
const JointStats& joint(const EpisodeMetrics& m, int j) { return m.joints[static_cast<std::size_t>(j)]; }

// One accessor pair per JointStats member.
#define MRM_JOINT_COLUMN(NAME, UNIT, MEMBER)                                             \
  MetricColumn {                                                                         \
    NAME, UNIT, true, [](const EpisodeMetrics& m, int j) { return joint(m, j).MEMBER; }, \
        [](EpisodeMetrics& m, int j, double v) { joint(m, j).MEMBER = v; }               \
  }

}  // namespace

const std::array<MetricColumn, 12>& metric_table() noexcept {
  static const std::array<MetricColumn, 12> table = {{
      MRM_JOINT_COLUMN("rmse", "rad", rmse),
      MRM_JOINT_COLUMN("max_abs_e", "rad", max_abs_error),
      MRM_JOINT_COLUMN("max_abs_tau", "N m", max_abs_tau),
      MRM_JOINT_COLUMN("saturated_fraction", "", saturated_fraction),
      MRM_JOINT_COLUMN("u_total_variation", "N m", u_total_variation),
      MRM_JOINT_COLUMN("rmse_after_fault", "rad", rmse_after_fault),
      MRM_JOINT_COLUMN("peak_e_after_fault", "rad", peak_error_after_fault),
      MRM_JOINT_COLUMN("recovery_time_s", "s", recovery_time),
      MRM_JOINT_COLUMN("control_effort", "N^2 m^2 s", control_effort),
      {"rmse_total", "rad", false, [](const EpisodeMetrics& m, int) { return m.rmse_total; },
       [](EpisodeMetrics& m, int, double v) { m.rmse_total = v; }},
      {"diverged", "", false, [](const EpisodeMetrics& m, int) { return m.diverged ? 1.0 : 0.0; },
       [](EpisodeMetrics& m, int, double v) { m.diverged = v != 0.0; }},
      {"diverged_at_s", "s", false, [](const EpisodeMetrics& m, int) { return m.diverged_at; },
       [](EpisodeMetrics& m, int, double v) { m.diverged_at = v; }},
  }};
  return table;
}

#undef MRM_JOINT_COLUMN

double recovery_time(const std::vector<double>& t, const std::vector<double>& e, double onset, double threshold) {
  RecoveryClock clock(onset, threshold);
  for (std::size_t k = 0; k < t.size() && k < e.size(); ++k) clock.add(t[k], std::abs(e[k]));
  return clock.result();
}

double cvar_sorted(const std::vector<double>& sorted, double alpha) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double tail = std::ceil((1.0 - alpha) * static_cast<double>(sorted.size()) - 1e-9);
  const auto m = std::max<std::size_t>(1, static_cast<std::size_t>(tail));
  double sum = 0.0;
  for (std::size_t k = sorted.size() - m; k < sorted.size(); ++k) sum += sorted[k];
  return sum / static_cast<double>(m);
}

std::vector<std::string> metric_columns(int dof) {
  std::vector<std::string> names;
  for (int j = 0; j < dof; ++j)
    for (const MetricColumn& c : metric_table())
      if (c.per_joint) names.push_back(c.name + std::to_string(j + 1));
  for (const MetricColumn& c : metric_table())
    if (!c.per_joint) names.emplace_back(c.name);
  return names;
}

std::vector<double> metric_row(const EpisodeMetrics& m) {
  std::vector<double> row(packed_metric_size(m.dof()));
  pack_metrics(m, row.data());
  row.pop_back();  // the cause
  return row;
}

double metric_value(const EpisodeMetrics& m, std::size_t column) {
  std::size_t per_joint = 0;
  for (const MetricColumn& c : metric_table()) per_joint += c.per_joint;
  const std::size_t joint_block = per_joint * static_cast<std::size_t>(m.dof());
  std::size_t k = column < joint_block ? column % per_joint : column - joint_block;
  for (const MetricColumn& c : metric_table()) {
    if (c.per_joint != (column < joint_block)) continue;
    if (k-- == 0) return c.get(m, static_cast<int>(column / per_joint));
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::size_t packed_metric_size(int dof) noexcept {
  std::size_t per_joint = 0, episode = 0;
  for (const MetricColumn& c : metric_table()) (c.per_joint ? per_joint : episode) += 1;
  return per_joint * static_cast<std::size_t>(dof) + episode + 1;
}

void pack_metrics(const EpisodeMetrics& m, double* out) noexcept {
  for (int j = 0; j < m.dof(); ++j)
    for (const MetricColumn& c : metric_table())
      if (c.per_joint) *out++ = c.get(m, j);
  for (const MetricColumn& c : metric_table())
    if (!c.per_joint) *out++ = c.get(m, 0);
  *out = static_cast<double>(static_cast<int>(m.diverged_cause));
}

bool unpack_metrics(const double* in, int dof, EpisodeMetrics& m) {
  m.joints.assign(static_cast<std::size_t>(dof), JointStats{});
  for (int j = 0; j < dof; ++j)
    for (const MetricColumn& c : metric_table())
      if (c.per_joint) c.set(m, j, *in++);
  for (const MetricColumn& c : metric_table())
    if (!c.per_joint) {
      if (std::string(c.name) == "diverged" && *in != 0.0 && *in != 1.0) return false;
      c.set(m, 0, *in++);
    }
  const double cause = *in;
  if (!(cause >= 0.0 && cause < kDivergenceCauseCount) || cause != std::floor(cause)) return false;
  m.diverged_cause = static_cast<DivergenceCause>(static_cast<int>(cause));
  return (m.diverged_cause == DivergenceCause::none) != m.diverged;
}

}  // namespace mrm
