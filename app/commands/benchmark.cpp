#include <fmt/core.h>

#include <chrono>

#include "command.hpp"
#include "mrm/campaign/benchmark.hpp"
#include "mrm/multibody/batched_dynamics.hpp"

namespace mrm::app {

namespace {

struct BenchmarkCommand {
  std::string controller, suite = "standard", out_dir;
  int workers = 0;
  int lanes = 0;  // episodes per lockstep batch; 0: the processor's lane width
  bool reference = false;
  bool no_figures = false;
};

int run_benchmark_command(const BenchmarkCommand& cmd) {
  const auto start = std::chrono::steady_clock::now();
  BenchmarkJob job{cmd.suite, cmd.out_dir, cmd.workers, !cmd.no_figures};
  job.lanes = cmd.lanes > 0 ? cmd.lanes : lane_width();
  BenchmarkHooks hooks;
  hooks.on_entry = [](const BenchmarkEntry& e, long runs) {
    fmt::print(stderr, "benchmark: {} on {} ({} runs)\n", e.fault_class, e.arm, runs);
  };
  BenchmarkJobResult r;
  if (cmd.reference) {
    if (!cmd.controller.empty()) {
      fmt::print(stderr, "mrm-ftc benchmark: --reference runs the shipped controllers; no --controller with it\n");
      return kExitBadInput;
    }
    r = write_benchmark_reference(job, hooks);
  } else {
    if (cmd.controller.empty()) {
      fmt::print(stderr, "mrm-ftc benchmark: --controller SPEC is required (or --reference)\n");
      return kExitBadInput;
    }
    r = run_benchmark(job, submitted_controller(cmd.controller), hooks);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("suite {}: {} entries, {} runs ({} diverged) on {} worker(s){} in {:.1f} s\n", r.suite.name,
             r.suite.entries.size(), r.runs, r.diverged_runs, r.workers,
             r.lanes > 1 ? fmt::format(", in lockstep batches of up to {} ({}: {} doubles per instruction)", r.lanes,
                                       lane_isa(), lane_width())
                         : std::string(),
             wall);
  if (cmd.reference)
    fmt::print("  wrote {0}/CLASS_ARM.csv, {0}/reference.json\n", cmd.out_dir);
  else
    fmt::print("  wrote {0}/scorecard.md, {0}/scorecard.json, {0}/episodes/{1}\n", cmd.out_dir,
               cmd.no_figures      ? ""
               : r.figures_written ? fmt::format(", {}/figures/", cmd.out_dir)
                                   : " (no figures)");
  return cmd.reference || cmd.no_figures || r.figures_written ? 0 : kExitError;
}

// Exit code: 0 done, 1 the figures could not be made (the tables are written), 2 bad input
// (nothing written).
class Benchmark final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("benchmark",
                                 "Run a controller on the fault-tolerance benchmark suite beside the shipped "
                                 "controllers' reference rows (same draws, paired tests); write DIR/scorecard.md, "
                                 "DIR/scorecard.json, DIR/episodes/ and DIR/figures/ (docs/benchmark.md)");
    c->add_option("--controller", cmd_.controller,
                  "A built-in type (pd_jtf, ...), a plugin library (PATH.so) or a controller file (PATH.yaml "
                  "holding a controller: block)")
        ->type_name("SPEC");
    c->add_option("--suite", cmd_.suite, "Suite name (benchmarks/suites/NAME.yaml: standard, ci) or file")
        ->type_name("NAME");
    c->add_option("--out", cmd_.out_dir, "Output directory (replaced as a whole at the end)")
        ->required()
        ->type_name("DIR");
    c->add_option("--workers", cmd_.workers, "Threads, 1 to 1024 (default: the hardware threads)")
        ->check(worker_count());
    c->add_option("--lanes", cmd_.lanes,
                  "Episodes stepped together per thread, 1 to " + std::to_string(mrm::kMaxLanes) +
                      " (default: the processor's SIMD width in doubles, 8 with AVX-512, 4 with AVX2, 2 otherwise; 1 "
                      "is one at a time; the same rows for any value; docs/performance.md, \"Episodes in lockstep\")")
        ->check(lane_count());
    c->add_flag("--reference", cmd_.reference,
                "Write the suite's reference rows instead (the shipped controllers; scripts/benchmark_reference.sh)");
    c->add_flag("--no-figures", cmd_.no_figures, "Skip DIR/figures/ (everything else is the same)");
    c->footer(
        "Example: mrm-ftc benchmark --controller build/plugins/libmrm_example_pd_torque_feedback.so --suite ci --out "
        "out/bench");
    return c;
  }
  int run() override { return run_benchmark_command(cmd_); }

 private:
  BenchmarkCommand cmd_;
};

}  // namespace

std::unique_ptr<Command> benchmark_command() { return std::make_unique<Benchmark>(); }

}  // namespace mrm::app
