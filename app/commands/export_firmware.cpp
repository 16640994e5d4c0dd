// `mrm-ftc export-firmware SCENARIO --out FILE.h [--joint I] [--target m4f|m7] [--controller TYPE]`:
// the scenario's controller as the joint modules' firmware takes it: a C header of
// mrm_jc_config initialisers (mrm/controllers/joint_controller.h), one per joint (or the one of
// joint I), with the gains and options the host's controller is built with (docs/embedded.md).
// Bad input (the scenario, its controller block, a law without a firmware form, a gain the
// target's precision cannot take, --joint out of range): the usual message, exit 2, no file.
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "command.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/no_follow.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/firmware_config.hpp"
#include "mrm/simulation/run.hpp"
#include "mrm/version.hpp"

namespace mrm::app {
namespace {

class ExportFirmware final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("export-firmware",
                                 "Write a scenario's controller as C initialisers for the joint modules' firmware");
    c->add_option("scenario", scenario_, "Scenario file (YAML)")->required();
    c->add_option("--out", out_, "The C header to write (replaced as a whole)")->required();
    c->add_option("--joint", joint_, "Only this joint (1-based); default: every joint");
    c->add_option("--target", target_,
                  "Check the gains for this target only: m4f (float) or m7 (double); default: both");
    c->add_option("--controller", controller_, "Export this controller type with its default gains instead");
    c->footer("Example: mrm-ftc export-firmware scenarios/paper_fault.yaml --joint 1 --out joint1.h");
    return c;
  }

  int run() override {
    const SourceLocation target_key{"command line", 0, "--target"};
    std::vector<int> sizes;
    if (target_.empty())
      sizes = {4, 8};
    else if (target_ == "m4f")
      sizes = {4};
    else if (target_ == "m7")
      sizes = {8};
    else
      throw InputError(target_key, fmt::format("a target: m4f or m7 (got \"{}\")", target_));
    // The whole scenario as `simulate` checks it, then the firmware's configs by the same reader.
    const auto sim = make_simulator(load_scenario_file(scenario_), controller_);
    const Scenario& scenario = sim->scenario();
    std::vector<mrm_jc_config> configs;
    for (int size : sizes) configs = firmware_configs(scenario, size);
    const int n = scenario.model.dof();
    std::vector<int> joints;
    if (joint_ == 0) {
      for (int i = 0; i < n; ++i) joints.push_back(i);
    } else if (joint_ >= 1 && joint_ <= n) {
      joints.push_back(joint_ - 1);
    } else {
      throw InputError(SourceLocation{"command line", 0, "--joint"},
                       fmt::format("a joint of {} (1 to {}; got {})", scenario.model.name, n, joint_));
    }
    std::string provenance = fmt::format("mrm-ftc {} export-firmware {}", kVersion, scenario_);
    if (joint_ != 0) provenance += fmt::format(" --joint {}", joint_);
    if (!target_.empty()) provenance += " --target " + target_;
    if (!controller_.empty()) provenance += " --controller " + controller_;
    const std::string text = firmware_config_header(scenario, configs, joints, provenance);
    // Written beside FILE and renamed over it: FILE is the old one or the new one, never a part.
    // The temporary is a new file (O_EXCL, not through a planted link: mrm/core/no_follow.hpp).
    const std::string temp = out_ + ".mrm-tmp-" + std::to_string(::getpid());
    struct stat st {};
    const bool was_there = ::lstat(temp.c_str(), &st) == 0;
    try {
      mrm::core::write_file(temp, text, mrm::core::WriteMode::create_new, out_);
    } catch (const std::runtime_error&) {
      if (!was_there) std::remove(temp.c_str());  // ours, cut short
      throw;
    }
    std::error_code ec;
    std::filesystem::rename(temp, out_, ec);
    if (ec) {
      std::remove(temp.c_str());
      throw std::runtime_error("cannot write " + out_ + ": " + ec.message());
    }
    fmt::print("{}: {} joint config(s) of {} ({}) written to {}\n", scenario_, joints.size(), scenario.controller.type,
               scenario.model.name, out_);
    return 0;
  }

 private:
  std::string scenario_, out_, target_, controller_;
  int joint_ = 0;
};

}  // namespace

std::unique_ptr<Command> export_firmware_command() { return std::make_unique<ExportFirmware>(); }

}  // namespace mrm::app
