#include "mrm/tuning/job.hpp"

#include "mrm/core/parallel_for.hpp"
#include "mrm/output/figure_script.hpp"
#include "mrm/output/output_transaction.hpp"

namespace mrm {

TuningJobResult run_tuning_job(const TuningJob& job, const TuningJobHooks& hooks) {
  TuningJobResult out;
  out.spec = load_tuning_file(job.file, job.external);  // everything checked before DIR is touched
  const TuningSpec& spec = out.spec;
  OutputTransaction dir(job.out_dir);
  out.workers = job.workers > 0 ? job.workers : default_workers();
  if (hooks.on_start) hooks.on_start(spec, out.workers);

  out.result = run_tuning(spec, out.workers, job.lanes, hooks.on_progress);
  dir.write_text("history.csv", history_csv(spec, out.result));
  dir.write_text("tuning.json", tuning_json(spec, out.result));
  const bool pareto = spec.objective.form == ObjectiveForm::pareto;
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    const std::string& name = spec.controllers[c].name;
    dir.write_text(name + "/tuned.yaml", tuned_yaml(spec, out.result, c));
    if (pareto) dir.write_text(name + "/front.csv", front_csv(spec, out.result, c));
  }
  if (hooks.on_tuned) hooks.on_tuned(spec, out.result);

  bool figures = true;
  for (std::size_t k = 0; k < spec.held_out.size(); ++k) {
    const CampaignSpec h = held_out_campaign(spec, out.result, k);
    CampaignOptions options;
    options.workers = out.workers;
    options.lanes = job.lanes;
    const CampaignResult r = run_campaign(h, options);
    const std::string sub = "held_out/" + spec.held_out[k].name;
    dir.write_text(sub + "/episodes.csv", episodes_csv(h, r));
    dir.write_text(sub + "/summary.json", summary_json(h, r));
    dir.write_text(sub + "/summary.md", summary_md(h, r));
    if (hooks.on_held_out) hooks.on_held_out(k, h, r);
    if (job.figures)
      figures = run_figure_script("mrm-ftc tune", "plot_campaign.py", dir.staging_dir() + "/" + sub) && figures;
  }
  // The fronts on the held-out episodes (docs/tuning.md): episodes.csv only; the pairwise tests of
  // a campaign summary mean nothing between points of one front.
  if (pareto && spec.held_out_front > 0)
    for (std::size_t k = 0; k < spec.held_out.size(); ++k) {
      const CampaignSpec h = held_out_front_campaign(spec, out.result, k);
      if (h.controllers.empty()) continue;
      CampaignOptions options;
      options.workers = out.workers;
      options.lanes = job.lanes;
      const CampaignResult r = run_campaign(h, options);
      dir.write_text("held_out_front/" + spec.held_out[k].name + "/episodes.csv", episodes_csv(h, r));
      if (hooks.on_held_out_front) hooks.on_held_out_front(k, h, r);
    }
  if (job.figures) figures = run_figure_script("mrm-ftc tune", "plot_tuning.py", dir.staging_dir()) && figures;
  dir.commit();
  out.figures_written = job.figures && figures;
  return out;
}

}  // namespace mrm
