// `mrm-ftc export-mjcf ROBOT [--timestep S] [--integrator RK4|Euler]`: the arm as MuJoCo MJCF.
// ROBOT is a robot file or a shipped model's name (mrm3), as a scenario's `robot:` may be.
#include <iostream>
#include <string>

#include "command.hpp"
#include "mrm/io/mjcf.hpp"
#include "mrm/io/robot_file.hpp"

namespace mrm::app {
namespace {

class ExportMjcf final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("export-mjcf", "Print a robot file as MuJoCo MJCF (armature, damping, gear)");
    c->add_option("robot", robot_, "Robot file (YAML), or a shipped model's name (e.g. mrm3)")
        ->required()
        ->type_name("ROBOT");
    c->add_option("--timestep", timestep_, "MuJoCo timestep, s")->check(positive_number());
    c->add_option("--integrator", integrator_, "MuJoCo integrator")->check(CLI::IsMember({"RK4", "Euler"}));
    c->footer("Example: mrm-ftc export-mjcf mrm3 --timestep 1e-4 > mrm3.xml");
    return c;
  }

  int run() override {
    const Model model = load_robot_file(resolve_robot_argument(robot_));
    std::cout << export_mjcf(model, timestep_, integrator_);
    return 0;
  }

 private:
  std::string robot_;
  double timestep_ = 1e-4;
  std::string integrator_ = "RK4";
};

}  // namespace

std::unique_ptr<Command> export_mjcf_command() { return std::make_unique<ExportMjcf>(); }

}  // namespace mrm::app
