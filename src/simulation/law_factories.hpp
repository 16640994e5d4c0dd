#pragma once
// The factories of the decentralized laws (law_factories.cpp), for controller_factory.cpp's table
// (open_loop and computed_torque declare theirs in their own headers).
#include <memory>

#include "mrm/simulation/controller_factory.hpp"

namespace mrm {

std::unique_ptr<ArmController> make_nn_itsmc_controller(const ControllerSpec& spec, const ControllerContext& ctx);
std::unique_ptr<ArmController> make_pid_smc_controller(const ControllerSpec& spec, const ControllerContext& ctx);
std::unique_ptr<ArmController> make_nftsmc_controller(const ControllerSpec& spec, const ControllerContext& ctx);
std::unique_ptr<ArmController> make_pd_jtf_controller(const ControllerSpec& spec, const ControllerContext& ctx);

}  // namespace mrm
