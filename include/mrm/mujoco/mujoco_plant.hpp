#pragma once
// MuJoCo (libmujoco 2.2.2) as the plant: a scenario's `plant: {engine: mujoco, mjcf: FILE,
// modules: [...]}` (docs/file_formats.md, docs/model.md "The MuJoCo plant").
//
// MuJoCo integrates the MJCF's bodies with its own integrator (option integrator: Euler, RK4,
// implicit) at the scenario's step (control_period / substeps; the MJCF's timestep is not
// used). Our modules map to the MJCF's hinge joints. Wherever MuJoCo evaluates forces (mj_forward,
// and every RK4 stage), its control callback runs our actuation chain for each mapped joint:
// plant_actuate (saturation at the true limits, every fault type, the disturbance) at MuJoCo's
// stage time and state, our friction if the module gives one, and applies the link-side force
//   Q_i = gamma_i (tau_i - d_i - f_i(dq_i) + I_m,i gamma_i phi_i)          (Eq. 1, 2 times gamma)
// as qfrc_applied; the reflected rotor inertia I_m gamma^2 is the joint's armature. The MJCF's
// own actuators are switched off (their gear set to 0): the modules are the actuators. The torque
// sensor (joint side, between reducer and link) reads the rotor side's balance,
//   tau_s,i = Q_i - b_i dq_i - I_m,i gamma_i^2 q''_i
// with q'' MuJoCo's acceleration (contacts, limits and springs included) and b_i the MJCF joint's
// damping, which counts as motor-side viscous friction (b = gamma * viscous, as export-mjcf writes).
//
// mjcb_control is one global pointer: it is set once to a function that hands the call to the
// episode stepping on the calling thread (a thread_local pointer, set around each mj_forward /
// mj_step), so parallel episodes (campaigns, tuning: one episode per thread at a time) each get
// their own actuation. Each episode has its own copy of the mjModel and its own mjData.
#include <memory>
#include <string>
#include <vector>

#include "mrm/core/source_location.hpp"
#include "mrm/multibody/model.hpp"
#include "mrm/simulation/plant_engine.hpp"

namespace mrm {

struct MujocoModuleMap {
  std::string joint;           // the MJCF hinge joint's name
  bool friction_ours = false;  // the module gives `friction:` (with viscous != 0, the joint's damping must be 0)
  SourceLocation where;        // plant.modules[i].joint
};

// A weld (or other) equality constraint switched off at a time: a payload released.
struct MujocoRelease {
  std::string equality;  // the MJCF equality's name
  double at = 0.0;       // s; off from the first plant step (or sensor sample) starting at or after it
  SourceLocation where;
};

struct MujocoPlantSpec {
  std::string mjcf;      // the file's path as opened
  SourceLocation where;  // plant.mjcf
  std::vector<MujocoModuleMap> modules;
  std::vector<MujocoRelease> releases;
};

// Whether this build has MuJoCo (the scenario loader says so when it has not).
bool mujoco_available() noexcept;

// A loaded (compiled) MJCF file, shared by every scenario that maps it (a campaign's episodes).
class MujocoFile;
// Loads the MJCF at `path`. Throws InputError with MuJoCo's message at the file and line it
// names when MuJoCo cannot load it.
std::shared_ptr<const MujocoFile> load_mujoco_file(const std::string& path);

// Checks the mapping against the loaded MJCF; `model` holds the modules' motors and
// friction (from the mapping, in its order) and gets the MJCF's name and gravity, each module's
// axis, and rotor_coupling = false. Throws InputError: the MJCF MuJoCo cannot load (MuJoCo's
// message, at the file and line it names), a joint not in the MJCF, mapped twice, not a hinge,
// an actuated joint no module maps, a ball/slide/free joint that is mapped or actuated, friction
// given twice, an armature that is not the module's I_m gamma^2, an unknown equality.
std::shared_ptr<const PlantEngineModel> mujoco_plant(const std::shared_ptr<const MujocoFile>& file,
                                                     const MujocoPlantSpec& spec, Model& model);

}  // namespace mrm
