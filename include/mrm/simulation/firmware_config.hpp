#pragma once
// A scenario's controller as the joint modules' firmware receives it: one C-interface config
// (mrm/controllers/joint_controller.h) per joint, with exactly the gains and options the host's
// controller is built with (the same reader, preset, module motor, validation and unit
// conversion: law_factories.cpp), and the same as a C initialiser (`mrm-ftc export-firmware`).
#include <string>
#include <vector>

#include "mrm/controllers/joint_controller.h"
#include "mrm/simulation/scenario.hpp"

namespace mrm {

// One config per joint of the scenario's controller, for a target that computes in float
// (real_size 4) or double (8): the law in that precision must accept every joint's gains.
// Throws InputError as make_controller() does, and at controller.type for a type without a
// firmware form (open_loop, computed_torque: not a module's own law).
std::vector<mrm_jc_config> firmware_configs(const Scenario& scenario, int real_size);

// The controller types that have a firmware form.
std::vector<std::string> firmware_controller_types();

// A C header (C99 and C++20) defining MRM_FIRMWARE_JOINTS and
//   static const mrm_jc_config mrm_firmware_configs[MRM_FIRMWARE_JOINTS]
// with the configs of `joints` (0-based, in that order; each entry says which joint and module it
// is for) and `.real_size = sizeof(mrm_jc_real)`, so one header serves both precisions. Numbers
// are written so that they read back exactly (shortest round trip; infinities as INFINITY).
// `provenance` (e.g. the command line) goes into the header's first comment.
std::string firmware_config_header(const Scenario& scenario, const std::vector<mrm_jc_config>& configs,
                                   const std::vector<int>& joints, const std::string& provenance);

}  // namespace mrm
