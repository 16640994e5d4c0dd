#pragma once
// The factories of the decentralized laws (law_factories.cpp), for controller_factory.cpp's table
// (open_loop and computed_torque declare theirs in their own headers), and the laws' setups they
// build from, which the firmware's configs (firmware_config.cpp) read too.
#include <memory>

#include "decentralized_factory.hpp"
#include "mrm/controllers/nftsmc.hpp"
#include "mrm/controllers/nn_itsmc.hpp"
#include "mrm/controllers/pd_jtf.hpp"
#include "mrm/controllers/pid_smc.hpp"
#include "mrm/simulation/controller_factory.hpp"

namespace mrm {

std::unique_ptr<ArmController> make_nn_itsmc_controller(const ControllerSpec& spec, const ControllerContext& ctx);
std::unique_ptr<ArmController> make_pid_smc_controller(const ControllerSpec& spec, const ControllerContext& ctx);
std::unique_ptr<ArmController> make_nftsmc_controller(const ControllerSpec& spec, const ControllerContext& ctx);
std::unique_ptr<ArmController> make_pd_jtf_controller(const ControllerSpec& spec, const ControllerContext& ctx);

// What a law's joints are built from: each joint's gains as its JointController receives them
// (pid_smc's and nftsmc's switching gain in rad/s^2 at the joint), and the options. `real_size`
// 0 checks nothing more than the host's factory; 4 or 8 also requires that the law in float or
// double accepts each joint's gains (init() of NnItsmcJoint<float>, ...: the firmware's
// precision), reported as an InputError at the gain like any other gain problem.
struct NoOptions {};
LawSetup<NnItsmcGains, NnItsmcOptions> nn_itsmc_setup(const ControllerSpec& spec, const ControllerContext& ctx,
                                                      int real_size = 0);
LawSetup<PidSmcGains, Switching> pid_smc_setup(const ControllerSpec& spec, const ControllerContext& ctx,
                                               int real_size = 0);
LawSetup<NftsmcGains, Switching> nftsmc_setup(const ControllerSpec& spec, const ControllerContext& ctx,
                                              int real_size = 0);
LawSetup<PdJtfGains, NoOptions> pd_jtf_setup(const ControllerSpec& spec, const ControllerContext& ctx,
                                             int real_size = 0);

}  // namespace mrm
