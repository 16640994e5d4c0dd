// type: plugin (mrm/simulation/plugin_controller.hpp): the loader (dlopen) and the JointController
// around one plugin state.
#include "mrm/simulation/plugin_controller.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "../realtime_violation.hpp"
#include "mrm/controllers/joint_controller.h"
#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/simulation/gain_reader.hpp"

namespace mrm {

namespace {

using DescribeFn = const mrm_jc_plugin_info* (*)();
using CreateFn = mrm_jc_status (*)(const double*, const mrm_jc_module*, void**, mrm_jc_problem*);
using ResetFn = mrm_jc_status (*)(void*, const mrm_jc_signals*);
using UpdateFn = mrm_jc_status (*)(void*, const mrm_jc_signals*, mrm_jc_real, mrm_jc_real*);
using DestroyFn = void (*)(void*);

constexpr const char* kSymbols = "mrm_jc_plugin_describe, _create, _reset, _update and _destroy";
constexpr int kMaxGains = 256;

// A loaded, checked plugin library: its functions and its description.
struct PluginApi {
  PluginDescription description;
  CreateFn create = nullptr;
  ResetFn reset = nullptr;
  UpdateFn update = nullptr;
  DestroyFn destroy = nullptr;
};

bool is_key_word(const char* s) {
  if (s == nullptr || *s == '\0') return false;
  for (const char* c = s; *c != '\0'; ++c)
    if (!((*c >= 'a' && *c <= 'z') || *c == '_' || (c != s && *c >= '0' && *c <= '9'))) return false;
  return true;
}

std::string file_sha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return sha256_hex(s.str());
}

template <class Fn>
Fn symbol(void* handle, const char* name, const std::string& path, const SourceLocation& where) {
  void* p = ::dlsym(handle, name);
  if (p == nullptr)
    throw InputError(where, fmt::format("a controller plugin exporting {} (mrm/controllers/joint_controller.h); "
                                        "{} does not export {}",
                                        kSymbols, path, name));
  return reinterpret_cast<Fn>(p);  // NOLINT(cppcoreguidelines-pro-type-reinterpret-cast): dlsym's contract
}

// The schema's gains, checked (the plugin's own mistakes are reported at `library`).
std::vector<PluginGain> schema_of(const mrm_jc_plugin_info& info, const std::string& path,
                                  const SourceLocation& where) {
  auto bad = [&](const std::string& what) {
    return InputError(where, fmt::format("a controller plugin with a valid gain schema; {}: {}", path, what));
  };
  if (info.gain_count < 0 || info.gain_count > kMaxGains)
    throw bad(fmt::format("gain_count {} is not in [0, {}]", info.gain_count, kMaxGains));
  if (info.gain_count > 0 && info.gains == nullptr) throw bad("gains is NULL");
  std::vector<PluginGain> gains;
  for (int k = 0; k < info.gain_count; ++k) {
    const mrm_jc_gain_schema& g = info.gains[k];
    if (!is_key_word(g.name))
      throw bad(fmt::format("gain {}'s name is not a word of lower-case letters, digits and _", k));
    for (const PluginGain& prev : gains)
      if (prev.name == g.name) throw bad(fmt::format("gain {} is declared twice", g.name));
    if (std::isnan(g.min) || std::isnan(g.max) || !(g.min <= g.default_value && g.default_value <= g.max))
      throw bad(fmt::format("gain {}: its default {} is not within [{}, {}]", g.name, g.default_value, g.min, g.max));
    gains.push_back(PluginGain{g.name, g.unit ? g.unit : "", g.default_value, g.min, g.max});
  }
  return gains;
}

PluginApi open_plugin(const std::string& path, const SourceLocation& where) {
  ::dlerror();
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (handle == nullptr) {
    const char* e = ::dlerror();
    throw InputError(where, fmt::format("a controller plugin (a shared library) that loads; {}", e ? e : path));
  }
  PluginApi api;
  const auto describe = symbol<DescribeFn>(handle, "mrm_jc_plugin_describe", path, where);
  api.create = symbol<CreateFn>(handle, "mrm_jc_plugin_create", path, where);
  api.reset = symbol<ResetFn>(handle, "mrm_jc_plugin_reset", path, where);
  api.update = symbol<UpdateFn>(handle, "mrm_jc_plugin_update", path, where);
  api.destroy = symbol<DestroyFn>(handle, "mrm_jc_plugin_destroy", path, where);
  const mrm_jc_plugin_info* info = describe();
  if (info == nullptr) throw InputError(where, fmt::format("a controller plugin; {}: describe() returned NULL", path));
  if (info->abi_version != MRM_JC_PLUGIN_ABI_VERSION)
    throw InputError(where, fmt::format("a controller plugin of ABI version {} (MRM_JC_PLUGIN_ABI_VERSION, "
                                        "mrm/controllers/joint_controller.h); {} was built for version {}",
                                        MRM_JC_PLUGIN_ABI_VERSION, path, info->abi_version));
  if (info->real_size != sizeof(double))
    throw InputError(where, fmt::format("a controller plugin computing in double (real_size 8); {} declares "
                                        "real_size {} (built with MRM_JC_SINGLE_PRECISION?)",
                                        path, info->real_size));
  api.description.path = path;
  api.description.name = info->name ? info->name : "";
  api.description.gains = schema_of(*info, path, where);
  api.description.sha256 = file_sha256(path);
  return api;
}

// Libraries are opened once per process and kept (construction only: never on the real-time path).
const PluginApi& load_plugin(const std::string& path, const SourceLocation& where) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<const PluginApi>> loaded;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = loaded.find(path);
  if (it == loaded.end()) it = loaded.emplace(path, std::make_unique<const PluginApi>(open_plugin(path, where))).first;
  return *it->second;
}

mrm_jc_signals to_c(const JointSignals& s) noexcept {
  return mrm_jc_signals{s.t, s.q, s.dq, s.tau_s, s.q_ref, s.dq_ref, s.ddq_ref, s.u_prev};
}

// One module's plugin state behind the host's JointController interface.
class PluginJointController final : public JointController {
 public:
  PluginJointController(const PluginApi& api, void* state) noexcept : api_(api), state_(state) {}
  PluginJointController(const PluginJointController&) = delete;
  PluginJointController& operator=(const PluginJointController&) = delete;
  ~PluginJointController() override { api_.destroy(state_); }

  void reset(const JointSignals& initial) noexcept override {
    const mrm_jc_signals s = to_c(initial);
    reset_status_ = api_.reset(state_, &s);
  }

  ControlStatus update(const JointSignals& in, double dt, double& u) noexcept override {
    MRM_REALTIME_VIOLATION_FOR_TESTS();  // the host's part of the update, as every controller's
    if (reset_status_ != MRM_JC_OK) return ControlStatus::failed;
    const mrm_jc_signals s = to_c(in);
    double out = u;
    const mrm_jc_status status = api_.update(state_, &s, dt, &out);
    switch (status) {
      case MRM_JC_OK:
        if (!std::isfinite(out)) {
          u = 0.0;
          return ControlStatus::non_finite;
        }
        u = out;
        return ControlStatus::ok;
      case MRM_JC_INVALID_PERIOD:
        return ControlStatus::invalid_period;
      case MRM_JC_NON_FINITE:
        u = 0.0;
        return ControlStatus::non_finite;
      default:
        return ControlStatus::failed;
    }
  }

 private:
  const PluginApi& api_;
  void* state_;
  mrm_jc_status reset_status_ = MRM_JC_NOT_READY;
};

std::string bounds_text(const PluginGain& g) {
  const std::string unit = g.unit.empty() ? "" : " " + g.unit;
  return fmt::format("a value in [{}, {}]{} (the plugin's schema)", g.min, g.max, unit);
}

}  // namespace

PluginDescription describe_plugin(const std::string& path, const SourceLocation& where) {
  return load_plugin(path, where).description;
}

std::unique_ptr<ArmController> make_plugin_controller(const ControllerSpec& spec, const ControllerContext& ctx) {
  require_reference(spec, ctx.has_reference);
  if (spec.library.empty())
    throw InputError(spec.where, "a plugin controller names its shared library (controller.library)");
  const PluginApi& api = load_plugin(spec.library, spec.library_where.file.empty() ? spec.where : spec.library_where);
  const PluginDescription& d = api.description;
  const int n = ctx.model.dof();
  const auto joints_n = static_cast<std::size_t>(n);

  std::vector<std::string> names;
  std::vector<double> defaults;
  for (const PluginGain& g : d.gains) {
    names.push_back(g.name);
    defaults.push_back(g.default_value);
  }
  GainReader reader(spec, "plugin " + (d.name.empty() ? spec.library : d.name), n, ctx.resolved);
  std::vector<std::vector<double>> per_joint(joints_n, defaults);
  reader.apply_named(names, per_joint);
  reader.reject_unknown();
  for (int i = 0; i < n; ++i)
    for (std::size_t k = 0; k < d.gains.size(); ++k) {
      const double v = per_joint[static_cast<std::size_t>(i)][k];
      if (!(v >= d.gains[k].min && v <= d.gains[k].max))
        reader.fail(GainProblem{names[k], bounds_text(d.gains[k]), {}}, i);
    }
  if (ctx.resolved) {
    ctx.resolved->library = spec.library;
    ctx.resolved->name = spec.name;
    ctx.resolved->library_where = spec.library_where;
    ctx.resolved->library_sha256 = d.sha256;
  }

  std::vector<std::unique_ptr<JointController>> joints;
  joints.reserve(joints_n);
  for (int i = 0; i < n; ++i) {
    const JointModule& m = ctx.model.modules[static_cast<std::size_t>(i)];
    const mrm_jc_module module{
        i, n, m.rotor_inertia, m.gear_ratio, m.rated_torque_min, m.rated_torque_max, ctx.control_period};
    void* state = nullptr;
    mrm_jc_problem problem{nullptr, nullptr, nullptr};
    const mrm_jc_status status = api.create(per_joint[static_cast<std::size_t>(i)].data(), &module, &state, &problem);
    if (status == MRM_JC_BAD_GAIN) {
      if (state != nullptr) api.destroy(state);
      GainProblem p{problem.gain ? problem.gain : "", problem.expected ? problem.expected : "a valid value",
                    problem.other ? problem.other : ""};
      if (p.gain.empty()) p.gain = "(unnamed)";
      reader.fail(p, i);
    }
    if (status != MRM_JC_OK || state == nullptr) {
      if (state != nullptr) api.destroy(state);
      throw InputError(spec.where, fmt::format("a controller plugin whose create() accepts joint {}; {} returned "
                                               "status {} {}",
                                               i + 1, spec.library, status, state ? "" : "and no state"));
    }
    joints.push_back(std::make_unique<PluginJointController>(api, state));
  }
  return std::make_unique<DecentralizedController>(std::move(joints));
}

}  // namespace mrm
