// `mrm-ftc export-mjcf ROBOT [--timestep S] [--integrator RK4|Euler]`: the arm as MuJoCo MJCF.
// ROBOT is a robot file or a shipped model's name (mrm3), as a scenario's `robot:` may be.
#include <cstdio>
#include <iostream>
#include <set>
#include <string>

#include "command.hpp"
#include "mrm/io/mjcf.hpp"
#include "mrm/io/robot_file.hpp"

namespace mrm::app {
namespace {

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

class ExportMjcf final : public Command {
 public:
  CLI::App* define(CLI::App& app) override {
    auto* c = app.add_subcommand("export-mjcf", "Print a robot file as MuJoCo MJCF (armature, damping, gear)");
    c->add_option("robot", robot_, "Robot file (YAML), or a shipped model's name (e.g. mrm3)")
        ->required()
        ->type_name("ROBOT");
    c->add_option("--timestep", timestep_, "MuJoCo timestep, s")->check(positive_number());
    c->add_option("--integrator", integrator_, "MuJoCo integrator")->check(CLI::IsMember({"RK4", "Euler"}));
    c->add_flag("--collision", collision_.capsules,
                "Add collision geometry: a capsule along each link (contacts and equality constraints enabled)");
    c->add_option("--capsule-radius", collision_.radius, "The capsules' radius, m (with --collision)")
        ->check(positive_number());
    c->add_option("--plant", plant_,
                  "Print, instead of the MJCF, a scenario's plant: block that maps each module (its motor) to its "
                  "joint of this export, saved at MJCF_FILE (relative to the scenario)")
        ->type_name("MJCF_FILE");
    c->footer("Example: mrm-ftc export-mjcf mrm3 --timestep 1e-4 > mrm3.xml");
    return c;
  }

  int run() override {
    const Model model = load_robot_file(resolve_robot_argument(robot_));
    std::cout << (plant_.empty() ? export_mjcf(model, timestep_, integrator_, collision_) : plant_block(model));
    return 0;
  }

 private:
  // The plant: block for the export (its joints have the modules' names, export_mjcf's
  // module_names rule: jointN where a name is empty or repeated). The viscous friction is the
  // exported joints' damping (which the MuJoCo plant counts as motor-side friction); Coulomb and
  // Stribeck terms, if any, are the module's friction: (evaluated by the plant, exactly ours).
  std::string plant_block(const Model& model) const {
    std::string y = "# The plant: block for " + plant_ + " (mrm-ftc export-mjcf " + robot_ +
                    (collision_.capsules ? " --collision" : "") +
                    "); the links are the MJCF's, the motors are these.\n";
    if (model.rotor_coupling)
      y += "# NOT REPRESENTED: rotor_coupling is true in the robot file; the MuJoCo plant has the armature model "
           "(rotor_coupling: false).\n";
    y += "plant:\n  engine: mujoco\n  mjcf: " + plant_ + "\n  modules:\n";
    std::set<std::string> seen;
    for (int i = 0; i < model.dof(); ++i) {
      const JointModule& m = model.modules[static_cast<std::size_t>(i)];
      std::string name = m.name;
      if (name.empty() || seen.count(name) != 0) name = "joint" + std::to_string(i + 1);
      while (seen.count(name) != 0) name += "_";
      seen.insert(name);
      y += "    - {joint: " + name + ", motor: {rotor_inertia: " + num(m.rotor_inertia) +
           ", gear_ratio: " + num(m.gear_ratio) + ", torque_limits: [" + num(m.rated_torque_min) + ", " +
           num(m.rated_torque_max) + "]}}";
      if (m.friction.coulomb != 0.0 || m.friction.stribeck != 0.0) {  // ours, evaluated by the plant's callback
        y.pop_back();
        y += ", friction: {coulomb: " + num(m.friction.coulomb) + ", stribeck: " + num(m.friction.stribeck) +
             ", stribeck_decay: " + num(m.friction.stribeck_decay) +
             ", smoothing_velocity: " + num(m.friction.smoothing_velocity) + "}}";
      }
      y += "\n";
    }
    return y;
  }

  std::string robot_;
  double timestep_ = 1e-4;
  std::string integrator_ = "RK4";
  MjcfCollision collision_;
  std::string plant_;
};

}  // namespace

std::unique_ptr<Command> export_mjcf_command() { return std::make_unique<ExportMjcf>(); }

}  // namespace mrm::app
