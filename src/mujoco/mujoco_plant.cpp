// The MuJoCo plant (mrm/mujoco/mujoco_plant.hpp): loading and checking the MJCF against the
// modules' mapping, and the engine that steps one episode.
#include "mrm/mujoco/mujoco_plant.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <mutex>
#include <regex>
#include <stdexcept>

#include "../realtime_violation.hpp"
#include "mrm/core/input_error.hpp"

namespace mrm {

bool mujoco_available() noexcept { return true; }

namespace {
struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
}  // namespace

class MujocoFile {
 public:
  std::unique_ptr<mjModel, ModelDeleter> model;
  std::string path;
};

namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;  // an episode's own copy
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

const char* joint_type_name(int type) {
  switch (type) {
    case mjJNT_FREE:
      return "free";
    case mjJNT_BALL:
      return "ball";
    case mjJNT_SLIDE:
      return "slide";
    default:
      return "hinge";
  }
}

std::string name_of(const mjModel* m, mjtObj type, int id) {
  const char* s = mj_id2name(m, type, id);
  return s ? std::string("\"") + s + "\"" : "number " + std::to_string(id) + " (unnamed)";
}

// What the loaded MJCF gives each episode: the compiled model and where the mapped joints are.
class MujocoPlantModel;

class MujocoEngine;
thread_local MujocoEngine* tl_engine = nullptr;  // the episode stepping on this thread
void control_callback(const mjModel* m, mjData* d);

class MujocoPlantModel final : public PlantEngineModel {
 public:
  std::shared_ptr<const MujocoFile> file;
  const mjModel* model = nullptr;      // file's
  std::vector<int> qpos_adr, dof_adr;  // per module
  std::vector<int> release_eq;         // per release: the equality's id
  std::vector<double> release_at;

  std::string name() const override { return "mujoco"; }
  std::unique_ptr<PlantEngine> instantiate(const PlantModel& pm, PlantData& pd) const override;
};

// Sets tl_engine for the duration of one MuJoCo call (restoring the previous one).
struct ActiveEngine {
  MujocoEngine* previous;
  explicit ActiveEngine(MujocoEngine* e) noexcept : previous(tl_engine) { tl_engine = e; }
  ~ActiveEngine() { tl_engine = previous; }
  ActiveEngine(const ActiveEngine&) = delete;
  ActiveEngine& operator=(const ActiveEngine&) = delete;
};

class MujocoEngine final : public PlantEngine {
 public:
  MujocoEngine(const MujocoPlantModel& shared, const PlantModel& pm, PlantData& pd)
      : shared_(shared), pm_(pm), pd_(pd), n_(pm.model.dof()) {
    model_.reset(mj_copyModel(nullptr, shared.model));
    if (!model_) throw std::runtime_error("MuJoCo: mj_copyModel failed");
    data_.reset(mj_makeData(model_.get()));
    if (!data_) throw std::runtime_error("MuJoCo: mj_makeData failed");
    // The modules are the actuators: the MJCF's own ones (on mapped joints only, checked at load)
    // apply nothing (a zero moment arm).
    for (int k = 0; k < 6 * model_->nu; ++k) model_->actuator_gear[k] = 0.0;
    gear_ = damping_ = rotor_ = armature_ = Eigen::VectorXd::Zero(n_);
    q_ = dq_ = u_ = applied_ = Eigen::VectorXd::Zero(n_);
    friction_ours_.assign(static_cast<std::size_t>(n_), 0);
    for (int i = 0; i < n_; ++i) {
      const JointModule& mod = pm.model.modules[static_cast<std::size_t>(i)];
      const int v = shared.dof_adr[static_cast<std::size_t>(i)];
      gear_[i] = mod.gear_ratio;
      rotor_[i] = mod.rotor_inertia;
      armature_[i] = mod.rotor_inertia * mod.gear_ratio * mod.gear_ratio;
      model_->dof_armature[v] = armature_[i];  // checked at load: 0 or this value
      damping_[i] = model_->dof_damping[v];
      const Friction& f = mod.friction;
      friction_ours_[static_cast<std::size_t>(i)] = f.viscous != 0.0 || f.coulomb != 0.0 || f.stribeck != 0.0;
    }
    static std::once_flag installed;
    std::call_once(installed, [] {
      if (mjcb_control == nullptr) mjcb_control = control_callback;
    });
    if (mjcb_control != control_callback)
      throw std::runtime_error(
          "MuJoCo's mjcb_control is set by another part of this program: the MuJoCo plant needs it");
  }

  void reset(const PlantState& x) noexcept override {
    mj_resetData(model_.get(), data_.get());
    for (int i = 0; i < n_; ++i) {
      data_->qpos[shared_.qpos_adr[static_cast<std::size_t>(i)]] = x.q[i];
      data_->qvel[shared_.dof_adr[static_cast<std::size_t>(i)]] = x.dq[i];
    }
    for (std::size_t r = 0; r < shared_.release_eq.size(); ++r)
      model_->eq_active[shared_.release_eq[r]] = shared_.model->eq_active[shared_.release_eq[r]];
    warnings_ = 0;
  }

  PlantStatus forward(double t, const PlantState& /*x: the state is MuJoCo's*/,
                      const Eigen::VectorXd& u) noexcept override {
    u_ = u;
    data_->time = t;
    release(t);
    {
      const ActiveEngine active(this);
      mj_forward(model_.get(), data_.get());
    }
    for (int i = 0; i < n_; ++i) {
      const int v = shared_.dof_adr[static_cast<std::size_t>(i)];
      const double qacc = data_->qacc[v];
      pd_.ddq[i] = qacc;
      pd_.joint_force[i] = applied_[i] - damping_[i] * dq_[i];
      pd_.tau_s[i] = pd_.joint_force[i] - armature_[i] * qacc;  // the rotor side's balance
    }
    return status();
  }

  PlantStatus step(PlantState& x, double t, double h, const Eigen::VectorXd& u) noexcept override {
    MRM_REALTIME_VIOLATION_FOR_TESTS();
    u_ = u;
    data_->time = t;
    release(t);
    model_->opt.timestep = h;
    {
      const ActiveEngine active(this);
      mj_step(model_.get(), data_.get());
    }
    bool finite = true;
    for (int i = 0; i < n_; ++i) {
      x.q[i] = data_->qpos[shared_.qpos_adr[static_cast<std::size_t>(i)]];
      x.dq[i] = data_->qvel[shared_.dof_adr[static_cast<std::size_t>(i)]];
      finite = finite && std::isfinite(x.q[i]) && std::isfinite(x.dq[i]);
    }
    const PlantStatus st = status();
    if (st != PlantStatus::ok) return st;
    return finite ? PlantStatus::ok : PlantStatus::non_finite;
  }

  // The control callback's work: our actuation chain at MuJoCo's stage time and state.
  void apply(mjData* d) noexcept {
    for (int i = 0; i < n_; ++i) {
      q_[i] = d->qpos[shared_.qpos_adr[static_cast<std::size_t>(i)]];
      dq_[i] = d->qvel[shared_.dof_adr[static_cast<std::size_t>(i)]];
    }
    plant_actuate(pm_, pd_, d->time, q_, dq_, u_);
    for (int i = 0; i < n_; ++i) {
      const JointModule& mod = pm_.model.modules[static_cast<std::size_t>(i)];
      const double f = friction_ours_[static_cast<std::size_t>(i)] ? friction_torque(mod.friction, dq_[i]) : 0.0;
      pd_.friction[i] = f + damping_[i] * dq_[i] / gear_[i];  // motor side, MuJoCo's damping included
      const double g = gear_[i];
      applied_[i] = g * (pd_.tau[i] - pd_.d[i] - f + rotor_[i] * g * pd_.phi[i]);
      d->qfrc_applied[shared_.dof_adr[static_cast<std::size_t>(i)]] = applied_[i];
    }
  }

  const mjData* data() const noexcept { return data_.get(); }

 private:
  // An equality whose release time has come is off from this evaluation or step on (MuJoCo builds
  // the constraints before the control callback, so the switch is made before MuJoCo is called).
  void release(double t) noexcept {
    for (std::size_t r = 0; r < shared_.release_eq.size(); ++r)
      if (t >= shared_.release_at[r]) model_->eq_active[shared_.release_eq[r]] = 0;
  }

  PlantStatus status() noexcept {
    int count = 0;
    for (int w = 0; w < mjNWARNING; ++w)
      if (w != mjWARN_VGEOMFULL) count += data_->warning[w].number;
    if (count == warnings_) return PlantStatus::ok;
    warnings_ = count;
    return PlantStatus::engine_warning;
  }

  const MujocoPlantModel& shared_;
  const PlantModel& pm_;
  PlantData& pd_;
  int n_;
  ModelPtr model_;
  DataPtr data_;
  Eigen::VectorXd gear_, damping_, rotor_, armature_;
  Eigen::VectorXd q_, dq_, u_, applied_;
  std::vector<unsigned char> friction_ours_;
  int warnings_ = 0;
};

void control_callback(const mjModel* /*m*/, mjData* d) {
  MujocoEngine* e = tl_engine;
  if (e != nullptr && e->data() == d) e->apply(d);
}

std::unique_ptr<PlantEngine> MujocoPlantModel::instantiate(const PlantModel& pm, PlantData& pd) const {
  return std::make_unique<MujocoEngine>(*this, pm, pd);
}

// MuJoCo's message names the line ("Element 'joint', line 7"): the error is put there.
int line_in(const std::string& message) {
  std::smatch mt;
  static const std::regex line_re("line ([0-9]+)");
  if (std::regex_search(message, mt, line_re)) return std::stoi(mt[1].str());
  return 0;
}

std::string trimmed(std::string s) {
  for (char& c : s)
    if (c == '\n') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

}  // namespace

std::shared_ptr<const MujocoFile> load_mujoco_file(const std::string& path) {
  auto file = std::make_shared<MujocoFile>();
  file->path = path;
  char message[1000] = "";
  file->model.reset(mj_loadXML(path.c_str(), nullptr, message, sizeof message));
  if (!file->model) {
    const std::string msg = trimmed(message);
    throw InputError(path, line_in(msg), "", "an MJCF file MuJoCo can load; MuJoCo says: " + msg);
  }
  return file;
}

std::shared_ptr<const PlantEngineModel> mujoco_plant(const std::shared_ptr<const MujocoFile>& file,
                                                     const MujocoPlantSpec& spec, Model& model) {
  auto out = std::make_shared<MujocoPlantModel>();
  out->file = file;
  out->model = file->model.get();
  const mjModel* m = out->model;
  const std::string in_file = " in " + spec.mjcf;
  std::vector<int> module_of(static_cast<std::size_t>(m->njnt), -1);
  if (static_cast<int>(spec.modules.size()) != model.dof())
    throw std::logic_error("load_mujoco_plant: one map per module");
  for (std::size_t i = 0; i < spec.modules.size(); ++i) {
    const MujocoModuleMap& mm = spec.modules[i];
    const int j = mj_name2id(m, mjOBJ_JOINT, mm.joint.c_str());
    if (j < 0) {
      std::string names;
      for (int k = 0; k < m->njnt; ++k)
        if (m->jnt_type[k] == mjJNT_HINGE) names += (names.empty() ? "" : ", ") + name_of(m, mjOBJ_JOINT, k);
      throw InputError(mm.where, "the name of a hinge joint" + in_file + "; it has no joint \"" + mm.joint +
                                     "\" (its hinges: " + (names.empty() ? "none" : names) + ")");
    }
    if (module_of[static_cast<std::size_t>(j)] >= 0)
      throw InputError(mm.where, "a joint no other module maps; \"" + mm.joint + "\" is mapped by module " +
                                     std::to_string(module_of[static_cast<std::size_t>(j)] + 1) + " already");
    if (m->jnt_type[j] != mjJNT_HINGE)
      throw InputError(mm.where, std::string("a hinge joint (the modules are revolute); \"") + mm.joint + "\" is a " +
                                     joint_type_name(m->jnt_type[j]) + " joint" + in_file);
    module_of[static_cast<std::size_t>(j)] = static_cast<int>(i);
    out->qpos_adr.push_back(m->jnt_qposadr[j]);
    const int v = m->jnt_dofadr[j];
    out->dof_adr.push_back(v);
    JointModule& mod = model.modules[i];
    mod.name = mm.joint;
    for (int k = 0; k < 3; ++k) mod.axis[k] = m->jnt_axis[3 * j + k];
    const double armature = mod.rotor_inertia * mod.gear_ratio * mod.gear_ratio;
    if (m->dof_armature[v] != 0.0 && std::abs(m->dof_armature[v] - armature) > 1e-12 * armature)
      throw InputError(
          mm.where, "a joint whose armature is 0 or the module's I_m gamma^2 = " + std::to_string(armature) +
                        " kg m^2; \"" + mm.joint + "\" has armature " + std::to_string(m->dof_armature[v]) + in_file);
    if (mm.friction_ours && mod.friction.viscous != 0.0 && m->dof_damping[v] != 0.0)
      throw InputError(
          mm.where, "viscous friction given once: the module's friction.viscous or the joint's damping; \"" + mm.joint +
                        "\" has damping " + std::to_string(m->dof_damping[v]) + in_file + " (remove one)");
  }
  const SourceLocation whole{spec.where.file, spec.where.line, "plant.modules"};
  for (int a = 0; a < m->nu; ++a) {
    const int target = m->actuator_trnid[2 * a];
    if (m->actuator_trntype[a] != mjTRN_JOINT)
      throw InputError(whole, "actuators on joints only (the modules are the actuators); actuator " +
                                  name_of(m, mjOBJ_ACTUATOR, a) + in_file + " drives a tendon, a site or a body");
    if (module_of[static_cast<std::size_t>(target)] < 0)
      throw InputError(whole, std::string("a module for every actuated joint; the ") +
                                  joint_type_name(m->jnt_type[target]) + " joint " + name_of(m, mjOBJ_JOINT, target) +
                                  " is actuated" + in_file + " (actuator " + name_of(m, mjOBJ_ACTUATOR, a) +
                                  ") but no module maps it");
  }
  for (const MujocoRelease& r : spec.releases) {
    const int e = mj_name2id(m, mjOBJ_EQUALITY, r.equality.c_str());
    if (e < 0)
      throw InputError(r.where, "the name of an equality constraint" + in_file + "; it has no \"" + r.equality + "\"");
    out->release_eq.push_back(e);
    out->release_at.push_back(r.at);
  }
  model.name = m->names[0] != 0 ? std::string(m->names) : std::string("mjcf");  // names[0]: the model's
  for (int k = 0; k < 3; ++k) model.gravity[k] = m->opt.gravity[k];
  model.rotor_coupling = false;
  return out;
}

}  // namespace mrm
