#include "mrm/io/scenario_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <functional>
#include <regex>
#include <sstream>
#include <string_view>
#include <utility>
#include <variant>

#include "key_paths.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/words.hpp"
#include "mrm/io/robot_file.hpp"
#ifdef MRM_HAVE_MUJOCO
#include "mrm/mujoco/mujoco_plant.hpp"
#endif
#include "mrm/plant/expression.hpp"
#include "robot_parts.hpp"
#include "source_files.hpp"
#include "yaml_reader.hpp"

namespace mrm {
namespace {

using io::Map;
using io::Range;
using io::Value;

// "a list of 3 numbers, one per joint (rad)"
std::string per_joint(int dof, const std::string& what, const std::string& unit = "") {
  std::string s = "a list of " + std::to_string(dof) + " " + what + ", one per joint";
  if (!unit.empty()) s += " (" + unit + ")";
  return s;
}

const std::vector<std::string> kTimeOnly{"t"};

bool is_identifier(const std::string& s) {
  const auto word = [](unsigned char c) { return std::isalnum(c) || c == '_'; };
  return !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_') &&
         std::all_of(s.begin(), s.end(), word);
}

// `parameters: {name: number, ...}`: constants that every expression of the file may use.
std::vector<NamedConstant> read_parameters(const Map& top) {
  std::vector<NamedConstant> params;
  auto v = top.get("parameters");
  if (!v) return params;
  const Map m(*v, "a map of named constants (name: number), e.g. {A: 0.3, B: 0.2}");
  for (const auto& e : m.entries()) {
    const SourceLocation at{e.value.file(), e.key_line, e.value.key()};
    if (!is_identifier(e.name))
      throw InputError(at, "a parameter name: a letter or _, then letters, digits or _; got \"" + e.name + "\"");
    if (is_reserved_expression_name(e.name))
      throw InputError(at, "a parameter name that no expression uses otherwise; \"" + e.name +
                               "\" is an expression variable (t, theta, dtheta, tau, theta1.., dtheta1.., tau1..) "
                               "or a built-in constant or function (pi, _e, sin, min, ...)");
    params.push_back(NamedConstant{e.name, io::read_number(e.value)});
  }
  return params;
}

void read_simulation(const Map& top, SimulationSettings& sim) {
  const std::string what = "a map {duration, control_period, integrator, substeps, max_speed, allow_long}";
  const Map m(top.require("simulation", what),
              {"duration", "control_period", "integrator", "substeps", "max_speed", "allow_long"}, what);
  const Value dv = m.require("duration", "a finite number > 0 (s)");
  sim.duration = io::read_number(dv, Range::positive, "s");
  if (auto v = m.get("control_period")) {
    sim.control_period = io::read_number(*v, Range::positive, "s");
    if (!(sim.control_period >= kMinControlPeriod)) v->fail_got(fmt::format("a number >= {:g} (s)", kMinControlPeriod));
  }
  if (auto v = m.get("integrator"))
    sim.integrator = io::read_choice(*v, {"rk4", "semi_implicit_euler"}) == "rk4" ? Integrator::rk4
                                                                                  : Integrator::semi_implicit_euler;
  if (auto v = m.get("substeps")) sim.substeps = io::read_integer<int>(*v, 1);
  if (auto v = m.get("max_speed")) sim.max_speed = io::read_number(*v, Range::positive, "rad/s");
  if (auto v = m.get("allow_long")) sim.allow_long = io::read_bool(*v);

  // The run's length is checked here, so that `validate` rejects what `simulate` could not finish.
  const double periods = sim.duration / sim.control_period;
  const double steps = periods * sim.substeps;
  const std::string counted = "plant steps (duration / control_period x substeps)";
  if (!(steps <= kMaxRunSteps)) dv.fail(fmt::format("at most {:g} {}; got {:.3g}", kMaxRunSteps, counted, steps));
  const double whole = std::round(periods);
  if (whole < 1.0 || std::abs(periods - whole) > 1e-9 * whole)
    dv.fail(fmt::format("a whole number (>= 1) of control periods of {:.10g} s; duration / control_period = {:.10g}",
                        sim.control_period, periods));
  if (whole * sim.substeps > kLongRunSteps && !sim.allow_long)
    dv.fail(fmt::format("at most {:g} {} unless simulation.allow_long is true; got {:.3g}", kLongRunSteps, counted,
                        whole * sim.substeps));
}

void read_initial_state(const Map& top, int dof, InitialState& init) {
  auto v = top.get("initial_state");
  if (!v) return;
  const Map m(*v, {"q", "dq"}, "a map {q: [...], dq: [...]}");
  init.given = true;
  init.q = io::read_numbers(m.require("q", per_joint(dof, "numbers", "rad")), dof, Range::any, "rad",
                            per_joint(dof, "numbers", "rad"));
  if (auto dq = m.get("dq"))
    init.dq = io::read_numbers(*dq, dof, Range::any, "rad/s", per_joint(dof, "numbers", "rad/s"));
  else
    init.dq.assign(static_cast<std::size_t>(dof), 0.0);
}

void read_reference(const Map& top, int dof, const std::vector<NamedConstant>& params, ReferenceSpec& ref) {
  auto v = top.get("reference");
  if (!v) return;
  const Map m(*v, {"q", "dq", "ddq"}, "a map {q: [...], dq: [...], ddq: [...]}");
  ref.given = true;
  ref.where = v->where();
  const std::string e = per_joint(dof, "expressions of t");
  ref.q = io::read_expressions(m.require("q", e + " (rad)"), dof, kTimeOnly, e + " (rad)", params);
  if (auto dq = m.get("dq")) ref.dq = io::read_expressions(*dq, dof, kTimeOnly, e + " (rad/s)", params);
  if (auto ddq = m.get("ddq")) {
    if (ref.dq.empty())
      ddq->fail("only together with reference.dq (give both, or neither and they are computed from q)");
    ref.ddq = io::read_expressions(*ddq, dof, kTimeOnly, e + " (rad/s^2)", params);
  }
}

void read_disturbance(const Map& top, int dof, const std::vector<NamedConstant>& params, DisturbanceSpec& dist) {
  auto v = top.get("disturbance");
  if (!v) return;
  const Map m(*v, {"side", "torque"}, "a map {side: motor|joint, torque: [...]}");
  dist.given = true;
  dist.where = v->where();
  dist.side = io::read_choice(m.require("side", "one of: motor, joint"), {"motor", "joint"}) == "motor"
                  ? DisturbanceSide::motor
                  : DisturbanceSide::joint;
  const std::string e = per_joint(dof, "expressions of t, theta, dtheta, tau, theta1.., dtheta1..", "N m");
  dist.torque = io::read_expressions(m.require("torque", e), dof, plant_expression_variables(dof), e, params);
}

// The fields of each fault type beyond type, joint and at (its `keys`).
void read_fault_fields(const Map& m, int dof, const std::vector<NamedConstant>& params, AdditiveFault& f) {
  f.domain =
      io::read_choice(m.require("domain", "one of: acceleration, torque"), {"acceleration", "torque"}) == "acceleration"
          ? FaultDomain::acceleration
          : FaultDomain::torque;
  f.expr = io::read_expression(
      m.require("expr", "an expression of t, theta, dtheta, tau, theta1.., dtheta1.. (rad/s^2 or N m motor side)"),
      plant_expression_variables(dof), params);
}
void read_fault_fields(const Map& m, int, const std::vector<NamedConstant>&, LossOfEffectiveness& f) {
  f.fraction = io::read_number(m.require("fraction", "a finite number in [0, 1]"), Range::unit_interval);
  if (auto r = m.get("ramp")) f.ramp = io::read_number(*r, Range::non_negative, "s (the time to full size)");
}
void read_fault_fields(const Map& m, int, const std::vector<NamedConstant>&, BiasFault& f) {
  f.torque = io::read_number(m.require("torque", "a finite number (N m, motor side)"), Range::any, "N m, motor side");
  if (auto r = m.get("ramp")) f.ramp = io::read_number(*r, Range::non_negative, "s (the time to full size)");
}
void read_fault_fields(const Map& m, int, const std::vector<NamedConstant>&, TorqueLimitsFault& f) {
  const std::string lim = "a list [min, max] of 2 numbers with min < max (N m, motor side)";
  const Value lv = m.require("limits", lim);
  const std::vector<double> l = io::read_numbers(lv, 2, Range::any, "N m", lim);
  if (!(l[0] < l[1])) lv.fail(fmt::format("{}; got min {:.10g} >= max {:.10g}", lim, l[0], l[1]));
  f.limit_min = l[0];
  f.limit_max = l[1];
}
void read_fault_fields(const Map&, int, const std::vector<NamedConstant>&, ActuatorFailure&) {}
void read_fault_fields(const Map&, int, const std::vector<NamedConstant>&, StuckActuator&) {}

// A sensor fault's `signal` and the unit its values take.
SensedSignal read_signal(const Map& m) {
  const std::string s =
      io::read_choice(m.require("signal", "one of: q, dq, tau_s (encoder, velocity estimate, joint torque sensor)"),
                      {"q", "dq", "tau_s"});
  return s == "q" ? SensedSignal::q : s == "dq" ? SensedSignal::dq : SensedSignal::tau_s;
}
std::string unit_of(SensedSignal s) {
  return s == SensedSignal::q ? "rad" : s == SensedSignal::dq ? "rad/s" : "N m, joint side";
}
void read_fault_fields(const Map& m, int, const std::vector<NamedConstant>&, SensorBias& f) {
  f.signal = read_signal(m);
  const std::string u = unit_of(f.signal);
  f.value = io::read_number(m.require("value", "a finite number (" + u + ")"), Range::any, u);
}
void read_fault_fields(const Map& m, int, const std::vector<NamedConstant>&, SensorDrift& f) {
  f.signal = read_signal(m);
  const std::string u = unit_of(f.signal) + " per s";
  f.rate = io::read_number(m.require("rate", "a finite number (" + u + ")"), Range::any, u);
}
void read_fault_fields(const Map& m, int, const std::vector<NamedConstant>&, SensorGain& f) {
  f.signal = read_signal(m);
  f.gain = io::read_number(m.require("gain", "a finite number (the reading's factor, 1 = no error)"));
}
void read_fault_fields(const Map& m, int, const std::vector<NamedConstant>&, SensorNoise& f) {
  f.signal = read_signal(m);
  const std::string u = unit_of(f.signal);
  f.std =
      io::read_number(m.require("std", "a finite number > 0 (" + u + ", a standard deviation)"), Range::positive, u);
}
void read_fault_fields(const Map& m, int, const std::vector<NamedConstant>&, SensorDropout& f) {
  f.signal = read_signal(m);
}
void read_fault_fields(const Map& m, int, const std::vector<NamedConstant>&, SensorQuantization& f) {
  f.signal = read_signal(m);
  const std::string u = unit_of(f.signal);
  f.step =
      io::read_number(m.require("step", "a finite number > 0 (" + u + ", the quantization step)"), Range::positive, u);
}

// `period` and `duty` of an intermittent fault (the types whose keys include them): both or neither.
void read_intermittence(const Map& m, FaultSpec& f) {
  const auto pv = m.get("period");
  const auto dv = m.get("duty");
  if (!pv && !dv) return;
  if (!pv) dv->fail("only together with period (s): an intermittent fault is on for duty * period of each period");
  if (!dv) pv->fail("only together with duty: an intermittent fault is on for duty * period of each period");
  f.period = io::read_number(*pv, Range::positive, "s");
  const std::string dexp = "a number strictly between 0 and 1 (the on share of each period)";
  const double d = io::read_number(*dv, Range::any);
  if (!(d > 0.0 && d < 1.0)) dv->fail_got(dexp);
  f.duty = d;
}

// The FaultKind alternative whose `type` is `name` (one of fault_type_names()).
template <std::size_t I = 0>
FaultKind fault_of_type(const std::string& name) {
  using F = std::variant_alternative_t<I, FaultKind>;
  if constexpr (I + 1 < std::variant_size_v<FaultKind>)
    if (name != F::type) return fault_of_type<I + 1>(name);
  return F{};
}

// FaultKind's type names, and all their keys, in its order.
template <std::size_t... I>
std::vector<std::string> fault_type_names(std::index_sequence<I...>) {
  return {std::variant_alternative_t<I, FaultKind>::type...};
}
template <std::size_t... I>
std::vector<std::string> fault_type_keys(std::index_sequence<I...>) {
  std::vector<std::string> v;
  (v.insert(v.end(), std::variant_alternative_t<I, FaultKind>::keys.begin(),
            std::variant_alternative_t<I, FaultKind>::keys.end()),
   ...);
  return v;
}

void read_faults(const Map& top, int dof, const std::vector<NamedConstant>& params, std::vector<FaultSpec>& faults) {
  auto v = top.get("faults");
  if (!v) return;
  const std::string what = "a list of faults (maps with keys type, joint, at, ...)";
  if (!v->is_list()) v->fail_got(what);
  constexpr auto kinds = std::make_index_sequence<std::variant_size_v<FaultKind>>();
  const std::vector<std::string> types = fault_type_names(kinds);
  for (const Value& fv : io::read_list(*v, static_cast<int>(v->size()), what)) {
    const Map m(fv, "a fault: a map with keys type, joint, at, ...");
    FaultSpec f;
    f.where = fv.where();
    std::vector<std::string> allowed{"type", "joint", "at"};
    if (!m.has("type")) {
      std::vector<std::string> all = allowed;
      for (const std::string& k : fault_type_keys(kinds)) all.push_back(k);
      m.restrict_keys(all);
    }
    const std::string type = io::read_choice(m.require("type", "one of: " + io::join(types)), types);
    f.kind = fault_of_type(type);
    std::visit([&](const auto& k) { allowed.insert(allowed.end(), k.keys.begin(), k.keys.end()); }, f.kind);
    m.restrict_keys(allowed, std::string(std::string("aeiou").find(type[0]) != std::string::npos ? "of an " : "of a ") +
                                 type + " fault");

    const std::string jexp = "a joint number from 1 to " + std::to_string(dof) + " (joints are numbered from 1)";
    const Value jv = m.require("joint", jexp);
    int j = 0;
    try {
      j = io::read_integer<int>(jv, 1);
    } catch (const InputError&) {
      jv.fail_got(jexp);
    }
    if (j > dof) jv.fail_got(jexp);
    f.joint = j - 1;
    f.at = io::read_number(m.require("at", "a finite number >= 0 (s)"), Range::non_negative, "s");

    std::visit([&](auto& k) { read_fault_fields(m, dof, params, k); }, f.kind);
    std::visit(
        [&](const auto& k) {
          if (std::find(k.keys.begin(), k.keys.end(), std::string_view("period")) != k.keys.end())
            read_intermittence(m, f);
        },
        f.kind);
    faults.push_back(std::move(f));
  }
}

void read_sensors(const Map& top, SensorSpec& s) {
  auto v = top.get("sensors");
  if (!v) return;
  const Map m(*v, {"noise", "seed", "encoder_counts_per_rev"}, "a map {noise, seed, encoder_counts_per_rev}");
  if (auto nv = m.get("noise")) {
    const Map n(*nv, {"q", "dq", "tau_s"}, "a map of standard deviations {q, dq, tau_s}");
    if (auto x = n.get("q")) s.q_noise_std = io::read_number(*x, Range::non_negative, "rad");
    if (auto x = n.get("dq")) s.dq_noise_std = io::read_number(*x, Range::non_negative, "rad/s");
    if (auto x = n.get("tau_s")) s.tau_s_noise_std = io::read_number(*x, Range::non_negative, "N m, joint side");
  }
  if (auto x = m.get("seed")) s.seed = io::read_unsigned(*x);
  if (auto x = m.get("encoder_counts_per_rev"))
    s.encoder_counts_per_rev = io::read_integer<long>(*x, 0, "counts per joint revolution");
}

void read_output(const Map& top, OutputSettings& out) {
  auto v = top.get("output");
  if (!v) return;
  const Map m(*v, {"every"}, "a map {every}");
  if (auto e = m.get("every")) out.every = io::read_integer<int>(*e, 1, "control periods");
}

// `plant: {engine: mujoco, mjcf: FILE, modules: [{joint, motor, friction}], release}` (docs/file_formats.md):
// the MJCF is the robot; the modules map our motors (and friction, if ours) onto its hinges.
void read_plant(const Value& pv, const Map& top, const std::string& base_dir, io::SourceFiles& files, Scenario& s) {
  const std::string what = "a map {engine, mjcf, modules, rotor_coupling, release}";
  const Map p(pv, {"engine", "mjcf", "modules", "rotor_coupling", "release"}, what);
  io::read_choice(p.require("engine", "the plant's engine: mujoco"), {"mujoco"});
  if (top.has("robot"))
    throw InputError(top.where_of("robot"),
                     "no robot with plant engine mujoco: the MJCF (plant.mjcf) is the robot (remove robot)");
  if (auto rc = p.get("rotor_coupling"); rc && io::read_bool(*rc))
    rc->fail(
        "false: MuJoCo has no counterpart of Eq. (1)'s rotor coupling terms (its armature is the reflected "
        "rotor inertia I_m gamma^2 alone, rotor_coupling: false); use our plant (no plant key) for them");
  if (auto sim = top.get("simulation"); sim && sim->is_map() && Map(*sim, "a map").has("integrator"))
    throw InputError(Map(*sim, "a map").where_of("integrator"),
                     "no integrator with plant engine mujoco: MuJoCo integrates with the MJCF's "
                     "<option integrator=...> (Euler, RK4, implicit); remove simulation.integrator");
  const Value mv = p.require("mjcf", "an MJCF file path relative to the scenario");
  const std::string rel = io::read_path(mv, "an MJCF file path relative to the scenario");
  const std::string path = std::filesystem::path(rel).is_absolute()
                               ? rel
                               : (std::filesystem::path(base_dir) / rel).lexically_normal().string();
  s.robot_source = path;
#ifndef MRM_HAVE_MUJOCO
  (void)files;
  mv.fail("a build with MuJoCo (libmujoco-dev): this mrm-ftc was built without it, so it has no MuJoCo plant");
#else
  MujocoPlantSpec spec;
  spec.mjcf = path;
  spec.where = mv.where();
  const std::string mexp = "a list of modules, maps {joint, motor, friction}, one per mapped hinge joint";
  const Value list = p.require("modules", mexp);
  if (!list.is_list() || list.size() == 0) list.fail_got(mexp);
  for (const Value& e : io::read_list(list, static_cast<int>(list.size()), mexp)) {
    const Map mm(e, {"joint", "motor", "friction"}, "a module: a map {joint, motor, friction}");
    MujocoModuleMap map;
    const Value jv = mm.require("joint", "the name of a hinge joint of the MJCF");
    map.joint = io::read_string(jv, "the name of a hinge joint of the MJCF");
    map.where = jv.where();
    JointModule mod;
    const Map motor(mm.require("motor", "a map {rotor_inertia, gear_ratio, torque_limits}"), io::kMotorKeys,
                    "a map {rotor_inertia, gear_ratio, torque_limits}");
    io::read_motor(motor, mod, true);
    if (auto fv = mm.get("friction")) {
      io::read_friction(
          Map(*fv, io::kFrictionKeys, "a map {viscous, coulomb, stribeck, stribeck_decay, smoothing_velocity}"),
          mod.friction);
      map.friction_ours = true;
    }
    spec.modules.push_back(std::move(map));
    s.model.modules.push_back(std::move(mod));
  }
  if (auto rv = p.get("release")) {
    const std::string rexp = "a list of releases, maps {equality, at}";
    if (!rv->is_list()) rv->fail_got(rexp);
    for (const Value& e : io::read_list(*rv, static_cast<int>(rv->size()), rexp)) {
      const Map rm(e, {"equality", "at"}, "a release: a map {equality, at}");
      MujocoRelease r;
      const Value ev = rm.require("equality", "the name of an equality constraint of the MJCF");
      r.equality = io::read_string(ev, "the name of an equality constraint of the MJCF");
      r.where = ev.where();
      r.at = io::read_number(rm.require("at", "a time >= 0 (s)"), Range::non_negative, "s");
      spec.releases.push_back(std::move(r));
    }
  }
  try {
    const auto file = files.parsed<MujocoFile>("mjcf:" + path, [&] {
      // The MJCF and the files it includes (<include file="..."/>, relative to the including file),
      // for the outputs' provenance. Meshes and textures are not followed.
      std::vector<std::string> todo{path};
      for (std::size_t k = 0; k < todo.size() && k < 64; ++k) {
        const std::string text = io::read_text_file(todo[k], "MJCF file");
        files.record_digest(todo[k], text);
        static const std::regex include_re("<include[^>]*file=\"([^\"]+)\"");
        for (std::sregex_iterator it(text.begin(), text.end(), include_re), end; it != end; ++it)
          todo.push_back((std::filesystem::path(todo[k]).parent_path() / (*it)[1].str()).lexically_normal().string());
      }
      return load_mujoco_file(path);
    });
    s.plant_engine = mujoco_plant(file, spec, s.model);
  } catch (const InputError& e) {
    if (e.file() != path) throw;  // at the scenario's own line already
    throw InputError(e.file(), e.line(), e.key(), e.expected() + " (" + mv.file() + ", " + mv.key() + ")");
  }
#endif
}

const char* const kScenarioKeys =
    "robot, plant, parameters, simulation, initial_state, reference, disturbance, faults, sensors, controller, output";

// The scenario document of `file_label` (in `files`) with the overrides, checked.
Scenario read_scenario(const std::string& file_label, const std::string& base_dir,
                       const std::vector<ScenarioOverride>& overrides, io::SourceFiles& files) {
  const std::string keys = kScenarioKeys;
  const Value doc = files.document(file_label, "scenario file", keys);
  const Value top = io::apply_overrides(doc, overrides, io::OverrideTarget::scenario);
  const Map m(top,
              {"robot", "plant", "parameters", "simulation", "initial_state", "reference", "disturbance", "faults",
               "sensors", "controller", "output"},
              "a map with keys " + keys);
  Scenario s;
  s.file = file_label;

  if (auto pv = m.get("plant")) {
    read_plant(*pv, m, base_dir, files, s);
  } else {
    const std::string rexp = "a robot file path relative to the scenario, or a shipped model name (e.g. mrm3)";
    const Value rv = m.require("robot", rexp);
    s.robot_source = io::read_path(rv, rexp);
    const std::string robot_path = files.resolved(
        base_dir + '\n' + s.robot_source, [&] { return resolve_robot_path(s.robot_source, base_dir, rv.where()); });
    s.model = io::read_robot(robot_path, overrides, files);
  }
  const int dof = s.model.dof();

  s.parameters = read_parameters(m);
  read_simulation(m, s.simulation);
  read_initial_state(m, dof, s.initial_state);
  read_reference(m, dof, s.parameters, s.reference);
  read_disturbance(m, dof, s.parameters, s.disturbance);
  read_faults(m, dof, s.parameters, s.faults);
  read_sensors(m, s.sensors);
  s.controller =
      read_controller_block(m.require("controller", "a map {type, preset, torque, gains, options}"), dof, s.parameters);
  read_output(m, s.output);
  s.sources = files.digests();
  return s;
}

}  // namespace

ControllerSpec read_controller_block(const Value& block, int dof, const std::vector<NamedConstant>& params,
                                     const std::vector<std::string>& extra_keys) {
  std::vector<std::string> keys{"type", "preset", "torque", "gains", "options", "library"};
  keys.insert(keys.end(), extra_keys.begin(), extra_keys.end());
  const bool name_is_callers = std::find(extra_keys.begin(), extra_keys.end(), "name") != extra_keys.end();
  if (!name_is_callers) keys.emplace_back("name");
  const std::string what = "a map {" + io::join(keys) + "}";
  const Map m(block, keys, what);
  ControllerSpec c;
  const Value tv = m.require("type", "a controller type (a word, e.g. open_loop, nn_itsmc)");
  c.type = io::read_string(tv, "a controller type (a word, e.g. open_loop, nn_itsmc)");
  c.where = tv.where();
  c.where.key = block.key() + ".type";

  if (auto pv = m.get("preset")) {
    c.preset = io::read_choice(*pv, {std::begin(kControllerPresets), std::end(kControllerPresets)});
    if (c.type == "open_loop" && c.preset != "default")
      pv->fail("no preset for the open_loop controller (it has no gains; remove " + pv->key() + ")");
    if (c.type == "plugin" && c.preset != "default")
      pv->fail("only preset default for a plugin (its defaults are its schema's; remove " + pv->key() + ")");
    if (c.type == "python" && c.preset != "default")
      pv->fail("only preset default for a Python controller (its defaults are its keyword arguments'; remove " +
               pv->key() + ")");
  }

  // plugin: `library` (a path relative to the file that holds this block) and `name`.
  const std::string lexp = "a shared library's path (relative to this file), e.g. plugins/libmine.so";
  if (auto lv = m.get("library")) {
    if (c.type != "plugin")
      lv->fail("only for the plugin controller (this controller is \"" + excerpt(c.type) + "\"; remove " + lv->key() +
               ")");
    const std::filesystem::path lib = io::read_path(*lv, lexp);
    if (lib.empty()) lv->fail_got(lexp);
    c.library = lib.is_absolute()
                    ? lib.string()
                    : std::filesystem::absolute(std::filesystem::path(lv->where().file).parent_path() / lib)
                          .lexically_normal()
                          .string();
    c.library_where = lv->where();
  } else if (c.type == "plugin") {
    throw InputError(m.where_of("library"), "missing; the plugin controller needs " + lexp);
  }
  if (auto nv = m.get("name")) {
    if (c.type == "plugin")
      c.name = io::read_string(*nv, "the controller's name (a word)");
    else if (!name_is_callers)
      nv->fail("only for the plugin controller (this controller is \"" + excerpt(c.type) + "\"; remove " + nv->key() +
               ")");
  }

  const std::string te = per_joint(dof, "expressions of t", "N m, motor side");
  if (auto t = m.get("torque")) {
    if (c.type != "open_loop")
      t->fail("only for the open_loop controller (this controller is \"" + excerpt(c.type) + "\"; remove " + t->key() +
              ")");
    c.torque = io::read_expressions(*t, dof, kTimeOnly, te, params);
  } else if (c.type == "open_loop") {
    throw InputError(m.where_of("torque"), "missing; the open_loop controller needs " + te);
  }

  if (auto gv = m.get("gains")) {
    const Map g(*gv, "a map of gains (name: number, or name: [one number per joint])");
    for (const auto& e : g.entries()) {
      GainEntry ge;
      ge.name = e.name;
      ge.where = e.value.where();
      const std::string gexp = "a number (all joints) or a non-empty list of numbers (one per joint)";
      if (e.value.is_list())
        ge.values = io::read_numbers(e.value, -1, Range::any, "", gexp);
      else if (e.value.is_scalar() && !e.value.is_null())
        ge.values.push_back(io::read_number(e.value));
      else
        e.value.fail_got(gexp);
      c.gains.push_back(std::move(ge));
    }
  }
  if (auto ov = m.get("options")) {
    const Map o(*ov, "a map of options (name: true/false, a word or a number)");
    for (const auto& e : o.entries()) {
      OptionEntry oe;
      oe.name = e.name;
      oe.where = e.value.where();
      oe.value = io::read_string(e.value, "a single value (true/false, a word or a number)");
      c.options.push_back(std::move(oe));
    }
  }
  return c;
}

namespace {

// An overridden value's own problems are already at its override. Any other problem that the
// overrides caused (e.g. a control_period that no longer divides the duration) is the
// overrides' too: it is reported at the first one's place, naming the file's key and them all.
Scenario blaming_overrides(const std::vector<ScenarioOverride>& overrides, const std::function<Scenario()>& load) {
  try {
    return load();
  } catch (const InputError& e) {
    if (overrides.empty()) throw;
    for (const ScenarioOverride& ov : overrides)
      if (e.file() == ov.where.file && e.line() == ov.where.line) throw;
    std::string with;
    for (const ScenarioOverride& ov : overrides) with += (with.empty() ? "" : ", ") + ov.path + " = " + ov.yaml;
    const SourceLocation at{overrides.front().where.file, overrides.front().where.line, e.key()};
    throw InputError(at, e.expected() + " (" + e.file() + (e.line() > 0 ? ":" + std::to_string(e.line()) : "") +
                             ", with " + with + ")");
  }
}

}  // namespace

Scenario load_scenario_text(const std::string& text, const std::string& file_label, const std::string& base_dir,
                            const std::vector<ScenarioOverride>& overrides) {
  return blaming_overrides(overrides, [&] {
    io::SourceFiles files;
    files.add_text(file_label, text, "scenario file", kScenarioKeys);
    return read_scenario(file_label, base_dir, overrides, files);
  });
}

Scenario load_scenario_file(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  return ScenarioSource(path).load(overrides);
}

ScenarioSource::ScenarioSource(std::string path)
    : path_(std::move(path)), files_(std::make_shared<io::SourceFiles>()) {}

std::vector<SourceDigest> ScenarioSource::digests() const { return files_->digests(); }

Scenario ScenarioSource::load(const std::vector<ScenarioOverride>& overrides) const {
  return blaming_overrides(overrides, [&] {
    return read_scenario(path_, std::filesystem::path(path_).parent_path().string(), overrides, *files_);
  });
}

}  // namespace mrm
