#pragma once
// The replay of a recorded trace (signal_trace.hpp) through a joint module's firmware in the
// emulator: every period's recorded signals go to the firmware, which computes its commands on
// its own processor (float on the Cortex-M4F, double on the Cortex-M7); they are compared with
// the host's commands of the same trace. Open loop: the firmware's commands do not move the
// plant (that is the processor-in-the-loop run, pil_run.hpp), so the difference is the
// processor's arithmetic alone. `mrm-ftc replay` runs it (docs/embedded.md).
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "mrm/output/output_transaction.hpp"
#include "mrm/pil/joint_emulator.hpp"
#include "mrm/pil/signal_trace.hpp"

namespace mrm::pil {

struct ReplayOptions {
  std::string target = "m7";
  std::string firmware;  // empty: the shipped image of the target
  EmulatorOptions emulator;
  int every = 10;          // replay.csv: one row every `every` periods
  int builtin = -1;        // >= 0: the image's compiled-in config of this index instead of the trace's
  std::string provenance;  // the command line, for the record
};

// Replays the trace and writes DIR/replay.csv (t, u_host, u_firmware, difference, instructions)
// and DIR/replay.json (the agreement, the instruction counts, what ran) into `out`; returns the
// JSON. InputError: a target or image that is not there, a trace without a firmware config (a
// controller without a firmware form), a config the target's precision refuses. LinkError when
// the firmware stops answering.
nlohmann::json replay_trace(const SignalTrace& trace, const std::string& trace_path, const ReplayOptions& options,
                            OutputTransaction& out);

// Summary statistics of a list of instruction counts: mean, min, max, median, p99.
nlohmann::json instruction_stats(std::vector<double> counts);

}  // namespace mrm::pil
