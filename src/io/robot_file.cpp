#include "mrm/io/robot_file.hpp"

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <unordered_map>

#include "key_paths.hpp"
#include "mrm/core/data_dirs.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/words.hpp"
#include "robot_parts.hpp"
#include "source_files.hpp"
#include "yaml_reader.hpp"

namespace mrm {
namespace {

using io::Map;
using io::Range;
using io::Value;

using io::kAxisNormTolerance;
using io::kTriangleTolerance;

Eigen::Vector3d read_axis(const Map& joint) {
  const Value v = joint.require("axis", "a unit vector [x, y, z] (the joint axis, previous joint's frame)");
  const Eigen::Vector3d a = io::read_vector3(v, "", "a unit vector [x, y, z]");
  const double n = a.norm();
  if (n == 0.0) v.fail("a non-zero unit vector [x, y, z]; got the zero vector");
  if (std::abs(n - 1.0) > kAxisNormTolerance)
    v.fail("a unit vector [x, y, z] (norm 1 within 1e-6); got norm " + io::short_number(n));
  return a / n;
}

Eigen::Matrix3d read_inertia(const Value& v) {
  const std::string what = "[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2, about the COM, joint frame)";
  const std::vector<double> e =
      io::read_numbers(v, 6, Range::any, "kg m^2", "an inertia tensor: a list of 6 numbers " + what);
  Eigen::Matrix3d I;
  I << e[0], e[3], e[4], e[3], e[1], e[5], e[4], e[5], e[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d& p = es.eigenvalues();  // ascending
  const std::string moments =
      "principal moments are " + io::short_number(p[0]) + ", " + io::short_number(p[1]) + ", " + io::short_number(p[2]);
  if (es.info() != Eigen::Success || !(p[0] > 0.0))
    v.fail("a positive definite inertia tensor " + what + "; its " + moments);
  if (p[0] + p[1] < p[2] - kTriangleTolerance * p.sum())
    v.fail(
        "an inertia whose principal moments satisfy the triangle inequality (each at most the sum of the "
        "other two); its " +
        moments);
  return I;
}

JointModule read_module(const Value& mv) {
  const Map m(mv, {"name", "joint", "link", "motor", "friction"}, "a map with keys name, joint, link, motor, friction");
  JointModule mod;
  mod.name = io::read_string(m.require("name", "a string (the module's name)"), "a string (the module's name)");

  const Map joint(m.require("joint", "a map {axis: [x, y, z], origin: [x, y, z]}"), {"axis", "origin"},
                  "a map {axis: [x, y, z], origin: [x, y, z]}");
  mod.axis = read_axis(joint);
  if (auto o = joint.get("origin")) mod.origin = io::read_vector3(*o, "m", "a list of 3 numbers [x, y, z] (m)");

  const Map link(m.require("link", "a map {mass, com, inertia}"), {"mass", "com", "inertia"},
                 "a map {mass, com, inertia}");
  mod.mass = io::read_number(link.require("mass", "a finite number > 0 (kg)"), Range::positive, "kg");
  mod.com = io::read_vector3(link.require("com", "a list of 3 numbers [x, y, z] (m)"), "m",
                             "a list of 3 numbers [x, y, z] (m)");
  mod.inertia = read_inertia(link.require("inertia", "a list of 6 numbers [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] (kg m^2)"));

  const Map motor(m.require("motor", "a map {rotor_inertia, gear_ratio, torque_limits}"), io::kMotorKeys,
                  "a map {rotor_inertia, gear_ratio, torque_limits}");
  io::read_motor(motor, mod, true);
  if (auto fv = m.get("friction"))
    io::read_friction(
        Map(*fv, io::kFrictionKeys, "a map {viscous, coulomb, stribeck, stribeck_decay, smoothing_velocity}"),
        mod.friction);
  return mod;
}

std::vector<std::string> shipped_model_names() {
  namespace fs = std::filesystem;
  std::vector<std::string> names;
  std::error_code ec;
  for (fs::directory_iterator it(shipped_models_dir(), ec), end; !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".yaml") names.push_back(it->path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

const char* const kRobotKeys = "name, gravity, rotor_coupling, modules (or urdf)";

}  // namespace

namespace io {

Model read_robot(const std::string& path, const std::vector<ScenarioOverride>& overrides, SourceFiles& files) {
  const Value top =
      apply_overrides(files.document(path, "robot file", kRobotKeys), overrides, OverrideTarget::robot_file);
  const Map any(top, std::string("a map with keys ") + kRobotKeys);
  if (any.has("urdf")) return read_urdf_robot(any, path, files);  // the URDF form (urdf_robot.cpp)
  const Map m(top, {"name", "gravity", "rotor_coupling", "modules", "urdf"},
              "a map with keys name, gravity, rotor_coupling, modules");
  Model model;
  io::read_robot_header(m, model);
  const std::string mods = "a non-empty list of modules (maps with keys name, joint, link, motor, friction)";
  std::unordered_map<std::string, std::size_t> first_with_name;  // linear in the number of modules
  for (const Value& mv : io::read_list(m.require("modules", mods), -1, mods)) {
    JointModule mod = read_module(mv);
    const auto [at, fresh] = first_with_name.try_emplace(mod.name, model.modules.size());
    if (!fresh)
      throw InputError(mv.file(), mv.line(), mv.key() + ".name",
                       "a module name not used before; modules[" + std::to_string(at->second) + "] is also named \"" +
                           excerpt(mod.name) + "\"");
    model.modules.push_back(std::move(mod));
  }
  return model;
}

}  // namespace io

Model parse_robot_yaml(const std::string& text, const std::string& file,
                       const std::vector<ScenarioOverride>& overrides) {
  io::SourceFiles files;
  files.add_text(file, text, "robot file", kRobotKeys);
  return io::read_robot(file, overrides, files);
}

Model load_robot_file(const std::string& path, const std::vector<ScenarioOverride>& overrides) {
  io::SourceFiles files;
  return io::read_robot(path, overrides, files);
}

std::string shipped_models_dir() { return shipped_data_dir("models"); }

std::string resolve_robot_path(const std::string& value, const std::string& scenario_file, int line) {
  return resolve_robot_path(value, std::filesystem::path(scenario_file).parent_path().string(),
                            SourceLocation{scenario_file, line, "robot"});
}

namespace {
// `value` as a file relative to base_dir, or else as the name of a shipped model; "" when neither.
std::string find_robot(const std::string& value, const std::string& base_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (value.empty()) return "";
  const fs::path p = (fs::path(base_dir) / value).lexically_normal();
  if (fs::is_regular_file(p, ec)) return p.string();
  if (value.find('/') == std::string::npos && value.find('\\') == std::string::npos) {
    const fs::path m = fs::path(shipped_models_dir()) / (value + ".yaml");
    if (fs::is_regular_file(m, ec)) return m.string();
  }
  return "";
}

std::string shipped_names_text() {
  const std::vector<std::string> names = shipped_model_names();
  return names.empty() ? std::string("none found in ") + shipped_models_dir() : io::join(names);
}
}  // namespace

std::string resolve_robot_path(const std::string& value, const std::string& base_dir, const SourceLocation& where) {
  if (std::string found = find_robot(value, base_dir); !found.empty()) return found;
  throw InputError(where, "a robot file path relative to the scenario, or a shipped model name (" +
                              shipped_names_text() + "); got \"" + excerpt(value) + "\", which is neither");
}

std::string resolve_robot_argument(const std::string& value) {
  if (std::string found = find_robot(value, "."); !found.empty()) return found;
  throw InputError(value, 0, "",
                   "an existing robot file, or a shipped model name (" + shipped_names_text() + "); it is neither");
}

namespace io {

std::string short_number(double x) { return fmt::format("{:.6g}", x); }

void read_robot_header(const Map& m, Model& model) {
  model.name = read_string(m.require("name", "a string (the robot's name)"), "a string (the robot's name)");
  if (auto g = m.get("gravity"))
    model.gravity = read_vector3(*g, "m/s^2", "a list of 3 numbers [x, y, z] (m/s^2, base frame)");
  if (auto r = m.get("rotor_coupling")) model.rotor_coupling = read_bool(*r);
}

const std::vector<std::string> kMotorKeys = {"rotor_inertia", "gear_ratio", "torque_limits"};
const std::vector<std::string> kFrictionKeys = {"viscous", "coulomb", "stribeck", "stribeck_decay",
                                                "smoothing_velocity"};

void read_motor(const Map& motor, JointModule& mod, bool all_required) {
  auto key = [&](std::string_view name, const std::string& expected) -> std::optional<Value> {
    if (all_required) return motor.require(name, expected);
    return motor.get(name);
  };
  if (auto v = key("rotor_inertia", "a finite number > 0 (kg m^2)"))
    mod.rotor_inertia = read_number(*v, Range::positive, "kg m^2");
  if (auto v = key("gear_ratio", "a finite number > 0")) mod.gear_ratio = read_number(*v, Range::positive);
  const std::string lim = "a list [min, max] of 2 numbers with min < max (N m, motor side)";
  if (auto lv = key("torque_limits", lim)) {
    const std::vector<double> l = read_numbers(*lv, 2, Range::any, "N m", lim);
    if (!(l[0] < l[1])) lv->fail(lim + "; got min " + short_number(l[0]) + " >= max " + short_number(l[1]));
    mod.rated_torque_min = l[0];
    mod.rated_torque_max = l[1];
  }
}

void read_friction(const Map& f, Friction& friction) {
  if (auto x = f.get("viscous")) friction.viscous = read_number(*x, Range::non_negative, "N m s/rad");
  if (auto x = f.get("coulomb")) friction.coulomb = read_number(*x, Range::non_negative, "N m");
  if (auto x = f.get("stribeck")) friction.stribeck = read_number(*x, Range::non_negative, "N m");
  if (auto x = f.get("stribeck_decay")) friction.stribeck_decay = read_number(*x, Range::non_negative, "s^2/rad^2");
  if (auto x = f.get("smoothing_velocity")) friction.smoothing_velocity = read_number(*x, Range::positive, "rad/s");
}

}  // namespace io
}  // namespace mrm
