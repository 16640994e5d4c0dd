#pragma once
// `tune`'s options, defined once for both programs: mrm-ftc parses them (so that its --help,
// its completion and its messages about options are tune's own) and then runs mrm-ftc-tune with
// the same arguments (tune_forward.cpp); mrm-ftc-tune parses them again and tunes (tune.cpp).
#include <CLI/CLI.hpp>
#include <string>

#include "command.hpp"

namespace mrm::app {

struct TuneCommand {
  std::string file, out_dir;
  int workers = 0;  // 0: the hardware threads
  int lanes = 0;    // (candidate, episode) runs per lockstep batch; 0: the processor's lane width
  bool no_figures = false;
};

inline CLI::App* define_tune(CLI::App& app, TuneCommand& cmd) {
  auto* c = app.add_subcommand("tune",
                               "Tune controller gains with one evaluation budget for all (pagmo2) on "
                               "campaign-drawn training episodes, then judge them on held-out campaigns; "
                               "write DIR/history.csv, DIR/<controller>/tuned.yaml, DIR/held_out/, DIR/figures/");
  c->add_option("file", cmd.file, "Tuning file (YAML, docs/tuning.md)")->required()->type_name("FILE");
  c->add_option("--out", cmd.out_dir, "Output directory (replaced as a whole at the end)")
      ->required()
      ->type_name("DIR");
  c->add_option("--workers", cmd.workers, "Threads, 1 to 1024 (default: the hardware threads)")->check(worker_count());
  c->add_option("--lanes", cmd.lanes,
                "(Candidate, training episode) runs, and held-out episodes, stepped together per thread, 1 to " +
                    std::to_string(mrm::kMaxLanes) +
                    " (default: the processor's SIMD width in doubles, 8 with AVX-512, 4 with AVX2, 2 otherwise; "
                    "1 is one at a time; the same files for any value; docs/performance.md, \"Episodes in lockstep\")")
      ->check(lane_count());
  c->add_flag("--no-figures", cmd.no_figures, "Skip the figures (everything else is the same)");
  c->footer("Example: mrm-ftc tune scenarios/fair_comparison/tuning.yaml --out out/tuning --workers 2");
  return c;
}

}  // namespace mrm::app
