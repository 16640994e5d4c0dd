// `mrm-ftc reproduce --out DIR [--study FILE]`: runs a study (by default the paper's,
// scenarios/paper_study.yaml: Table 1 beside the paper's numbers, the sensitivity table and
// Figures 2-7) and draws its figures with scripts/plot_figures.py (mrm::reproduce_study). Progress
// goes to stderr: the runs done of all (a bar on a terminal, a line every few seconds otherwise),
// then the figures step.
#include <fmt/core.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "command.hpp"
#include "mrm/study/study.hpp"
#include "progress.hpp"

namespace mrm::app {
namespace {

int run_reproduce(const std::string& out_dir, const std::string& study_arg, int jobs) {
  const auto start = std::chrono::steady_clock::now();
  const std::string study_file = study_arg.empty() ? default_study_file() : study_arg;
  bool has_figures = false;
  std::string first_table;
  std::unique_ptr<Progress> progress;  // made at the first finished run, which knows the total
  auto figures_start = start;
  // Runs, tables, manifest and figures appear in DIR together (one transaction); without figures
  // the runs and tables are still written (and the exit code says 1).
  const StudyResult result = reproduce_study(
      study_file, out_dir, jobs,
      [&](const Study& study, const std::vector<StudyRun>& runs) {
        if (progress) progress->finish();
        has_figures = !study.figures.empty();
        first_table = study.tables.front().name;
        for (const auto& run : runs) {
          std::string line = fmt::format("  {:<15} {:<9}", run.scenario, run.controller);
          for (const auto& js : run.summary.joints) line += fmt::format(" {:>10.3e}", js.rmse);
          if (run.summary.diverged) line += fmt::format("  DIVERGED at {} s", run.summary.diverged_at);
          fmt::print("{}\n", line);
        }
        const double runs_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        fmt::print("{} runs in {:.2f} s; tables: {}/{}.md, {}/{}.csv\n", runs.size(), runs_s, out_dir, first_table,
                   out_dir, first_table);
        std::fflush(stdout);
        if (has_figures) {
          fmt::print(stderr, "reproduce: drawing {} figure{} (scripts/plot_figures.py)\n", study.figures.size(),
                     study.figures.size() == 1 ? "" : "s");
          std::fflush(stderr);
        }
        figures_start = std::chrono::steady_clock::now();
      },
      [&](std::size_t done, std::size_t total) {
        if (!progress) progress = std::make_unique<Progress>(static_cast<long>(total), 0, "reproduce", "runs");
        progress->set_done(static_cast<long>(done));
      });
  if (has_figures)
    fmt::print(stderr, "reproduce: figures {} in {:.1f} s\n", result.finished ? "drawn" : "NOT drawn",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - figures_start).count());
  if (!result.finished) return 1;
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{}reproduce finished in {:.2f} s\n", has_figures ? "figures written to " + out_dir + "\n" : "", total_s);
  return 0;
}

class Reproduce final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("reproduce",
                                 "Rerun the paper's simulation study (or another study file): Table 1 and Figures 2-7");
    c->add_option("--out", out_dir_, "Output directory: new, empty, or written by mrm-ftc; replaced as a whole")
        ->required()
        ->type_name("DIR");
    c->add_option("--study", study_file_, "Study file (YAML; default: the paper's, " + default_study_file() + ")")
        ->type_name("FILE");
    c->add_option("--jobs", jobs_, "Parallel runs (default: the number of cores)")->check(non_negative_integer());
    c->footer("Example: mrm-ftc reproduce --out out/reproduction");
    return c;
  }
  int run() override { return run_reproduce(out_dir_, study_file_, jobs_); }

 private:
  std::string out_dir_, study_file_;
  int jobs_ = 0;
};

}  // namespace

std::unique_ptr<Command> reproduce_command() { return std::make_unique<Reproduce>(); }

}  // namespace mrm::app
