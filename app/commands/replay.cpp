// `mrm-ftc replay TRACE --out DIR [--target m7|m4f] [--firmware FILE] [--every N] [--builtin I]`:
// a joint's recorded signals (`simulate --record-signals`: DIR/signals/joint_I.bin) through its
// module's firmware in the emulator, compared with the host's commands of the same trace:
// DIR/replay.csv and DIR/replay.json (the agreement, the instructions per update, what ran;
// docs/embedded.md).
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "command.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/pil/replay.hpp"

namespace mrm::app {
namespace {

class Replay final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("replay", "Replay a joint's recorded signals through its firmware in the emulator");
    c->add_option("trace", trace_, "A trace of simulate --record-signals (DIR/signals/joint_I.bin)")->required();
    c->add_option("--out", out_dir_, "Output directory: new, empty, or written by mrm-ftc; replaced as a whole")
        ->required();
    c->add_option("--target", options_.target,
                  "The module's processor: m7 (Cortex-M7, double) or m4f (Cortex-M4F, float)");
    c->add_option("--firmware", options_.firmware, "Firmware image instead of the shipped one of the target");
    c->add_option("--every", options_.every, "replay.csv: one row every N periods");
    c->add_option("--builtin", options_.builtin,
                  "Use the config compiled into the image with this index (an export-firmware header) instead of the "
                  "trace's");
    c->add_option("--timeout", options_.emulator.timeout_s, "Seconds the firmware may take to answer");
    c->footer("Example: mrm-ftc replay out/fault/signals/joint_1.bin --out out/replay_m7 --target m7");
    return c;
  }

  int run() override {
    if (options_.every < 1)
      throw InputError(SourceLocation{"command line", 0, "--every"},
                       fmt::format("an integer >= 1 (got {})", options_.every));
    std::ostringstream p;
    p << "mrm-ftc replay " << trace_ << " --out " << out_dir_ << " --target " << options_.target;
    if (!options_.firmware.empty()) p << " --firmware " << options_.firmware;
    if (options_.builtin >= 0) p << " --builtin " << options_.builtin;
    options_.provenance = p.str();
    const pil::SignalTrace trace = pil::read_signal_trace(trace_);
    OutputTransaction out(out_dir_);
    const nlohmann::json r = pil::replay_trace(trace, trace_, options_, out);
    out.commit();
    const auto& a = r["agreement"];
    const auto& in = r["instructions_per_update"];
    fmt::print(
        "{}: joint {} ({}) on {} ({}): {} updates, {} bitwise equal to the host's, max |u - u_host| {:.3e} N m "
        "({:.3e} of max |u|), {:.0f} instructions per update (max {:.0f})\n",
        trace_, r["joint"].get<int>(), r["controller"].get<std::string>(), r["target"]["cpu"].get<std::string>(),
        r["target"]["precision"].get<std::string>(), r["updates"].get<long>(), a["bitwise_equal_commands"].get<long>(),
        a["max_abs_difference_Nm"].get<double>(), a["max_difference_relative_to_max_command"].get<double>(),
        in["mean"].get<double>(), in["max"].get<double>());
    fmt::print("  wrote {}/replay.csv and {}/replay.json\n", out_dir_, out_dir_);
    return 0;
  }

 private:
  std::string trace_, out_dir_;
  pil::ReplayOptions options_;
};

}  // namespace

std::unique_ptr<Command> replay_command() { return std::make_unique<Replay>(); }

}  // namespace mrm::app
