#pragma once
// Processor-in-the-loop: the scenario's plant on the host in lockstep with one emulated processor
// per joint module, each running its module's firmware and receiving only its module's signals
// over its own byte stream (emulated_controller.hpp); `mrm-ftc pil` (docs/embedded.md).
//
// run_pil() checks everything first (the scenario and its controller as `simulate` does, the
// target, the image, the joint count, each module's config on its own processor), runs the host
// run of the same scenario (in this process, no files), then the PIL run, and writes
// trajectory.csv and summary.json (write_run, as `simulate`) and pil.json (the closed-loop
// difference from the host run, the modules' instruction counts, the link options, the wall
// time, what ran) into the transaction.
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "mrm/output/output_transaction.hpp"
#include "mrm/pil/emulated_controller.hpp"
#include "mrm/pil/joint_emulator.hpp"
#include "mrm/simulation/scenario.hpp"
#include "mrm/simulation/simulator.hpp"

namespace mrm::pil {

struct PilOptions {
  std::string target = "m4f";
  std::string firmware;    // empty: the shipped image of the target
  std::string controller;  // another controller type with its default gains (as simulate --controller)
  EmulatorOptions emulator;
  LinkOptions link;
  int max_emulators = 0;   // 0: 4 per core of this machine
  std::string provenance;  // the command line, for the record
};

// The emulators this machine runs at once (the joint-count limit): 4 per core.
int default_max_emulators();

// Throws InputError (bad scenario, target, image, too many joints, a config a module refuses),
// LinkError (a module stopped answering or its emulator ended during the run: nothing is
// committed by the caller then), std::runtime_error (files).
RunSummary run_pil(const Scenario& scenario, const PilOptions& options, OutputTransaction& out, nlohmann::json& report);

}  // namespace mrm::pil
