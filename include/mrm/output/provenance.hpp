#pragma once
// The `provenance` block that every JSON output carries (a run's
// summary.json, a campaign's summary.json, tuning.json, a study's manifest.json). It says what
// made the output: the program (version, source revision, build type), the working directory
// that relative paths are relative to, every file read with its SHA-256 (what `sha256sum`
// prints), and every controller as it resolved (each gain per joint, each option; given or
// default). Byte-identity checks leave the block out (scripts/compare_json.py), as they leave
// out wall times. A template for either key order of nlohmann's JSON (json sorts keys,
// ordered_json keeps them); it includes no JSON header itself, so it is usable without nlohmann.
#include <filesystem>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

#include "mrm/core/build_info.hpp"
#include "mrm/multibody/model.hpp"
#include "mrm/simulation/controller_spec.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm::provenance {

// {version, revision, build_type, working_directory}
template <class Json>
Json program() {
  const BuildInfo& b = build_info();
  std::error_code ec;
  const std::filesystem::path cwd = std::filesystem::current_path(ec);
  return Json{{"program", "mrm-ftc"},
              {"version", b.version},
              {"revision", b.revision},
              {"build_type", b.build_type},
              {"working_directory", ec ? std::string("unknown") : cwd.string()}};
}

// [{path, sha256}, ...], in the order given (each load's are sorted by path).
template <class Json>
Json sources(const std::vector<SourceDigest>& files) {
  Json a = Json::array();
  for (const SourceDigest& f : files) a.push_back(Json{{"path", f.path}, {"sha256", f.sha256}});
  return a;
}

// A resolved controller (mrm/simulation/run.hpp, resolved_controller): {type, preset, gains:
// {name: [one per joint]}, options: {name: value}} (open_loop: {type, torque: [...]}; plugin: also
// library (absolute path), library_sha256 and name; python: class, module_file and
// module_sha256, "" for a class without a file), in the order
// the controller reads them. `named_by`: the file that chose this controller ("command line"
// for simulate --controller: that type's default gains).
template <class Json>
Json controller(const ControllerSpec& resolved) {
  Json c = Json::object();
  c["type"] = resolved.type;
  c["named_by"] = resolved.where.file.empty() ? std::string("code") : resolved.where.file;
  if (resolved.type == "open_loop") {
    c["torque"] = resolved.torque;
    return c;
  }
  c["preset"] = resolved.preset;
  if (resolved.type == "plugin") {
    c["library"] = resolved.library;
    c["library_sha256"] = resolved.library_sha256;
    c["name"] = resolved.name;
  }
  if (resolved.type == "python") {  // mrm/simulation/external_controller.hpp
    c["class"] = resolved.name;
    c["module_file"] = resolved.library;
    c["module_sha256"] = resolved.library_sha256;
  }
  // A gain of +-inf (e.g. the paper preset's projection bounds: none) is the string "inf" /
  // "-inf": JSON has no infinity (nlohmann would write null), and simulate --from reads it back.
  Json gains = Json::object();
  for (const GainEntry& g : resolved.gains) {
    Json values = Json::array();
    for (const double v : g.values) {
      if (v == std::numeric_limits<double>::infinity())
        values.push_back("inf");
      else if (v == -std::numeric_limits<double>::infinity())
        values.push_back("-inf");
      else
        values.push_back(v);
    }
    gains[g.name] = std::move(values);
  }
  c["gains"] = std::move(gains);
  Json options = Json::object();
  for (const OptionEntry& o : resolved.options) options[o.name] = o.value;
  c["options"] = std::move(options);
  return c;
}

// The robot as it resolved (a robot file's, a shipped model's or a URDF's modules with the
// motors and friction added; the URDF's content hash is in `sources`): {name, gravity (m/s^2),
// rotor_coupling, modules: [{name, axis, origin (m), mass (kg), com (m), inertia [Ixx, Iyy, Izz,
// Ixy, Ixz, Iyz] (kg m^2, about the COM, joint frame), rotor_inertia (kg m^2), gear_ratio,
// torque_limits [min, max] (N m, motor side, rated), friction {viscous, coulomb, stribeck,
// stribeck_decay, smoothing_velocity} (motor side)}]}, in the units of the robot file.
template <class Json>
Json robot(const Model& model) {
  const auto vec = [](const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); };
  Json modules = Json::array();
  for (const JointModule& m : model.modules) {
    Json mod = Json::object();
    mod["name"] = m.name;
    mod["axis"] = vec(m.axis);
    mod["origin"] = vec(m.origin);
    mod["mass"] = m.mass;
    mod["com"] = vec(m.com);
    mod["inertia"] = Json::array(
        {m.inertia(0, 0), m.inertia(1, 1), m.inertia(2, 2), m.inertia(0, 1), m.inertia(0, 2), m.inertia(1, 2)});
    mod["rotor_inertia"] = m.rotor_inertia;
    mod["gear_ratio"] = m.gear_ratio;
    mod["torque_limits"] = Json::array({m.rated_torque_min, m.rated_torque_max});
    Json f = Json::object();
    f["viscous"] = m.friction.viscous;
    f["coulomb"] = m.friction.coulomb;
    f["stribeck"] = m.friction.stribeck;
    f["stribeck_decay"] = m.friction.stribeck_decay;
    f["smoothing_velocity"] = m.friction.smoothing_velocity;
    mod["friction"] = std::move(f);
    modules.push_back(std::move(mod));
  }
  Json r = Json::object();
  r["name"] = model.name;
  r["gravity"] = vec(model.gravity);
  r["rotor_coupling"] = model.rotor_coupling;
  r["modules"] = std::move(modules);
  return r;
}

// Appends the files of `more` not yet in `into` (by path), keeping the first one's digest.
inline void merge_sources(std::vector<SourceDigest>& into, const std::vector<SourceDigest>& more) {
  for (const SourceDigest& f : more) {
    bool seen = false;
    for (const SourceDigest& g : into) seen = seen || g.path == f.path;
    if (!seen) into.push_back(f);
  }
}

}  // namespace mrm::provenance
