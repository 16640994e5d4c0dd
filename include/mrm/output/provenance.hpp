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
#include <string>
#include <system_error>
#include <vector>

#include "mrm/core/build_info.hpp"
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
  Json gains = Json::object();
  for (const GainEntry& g : resolved.gains) gains[g.name] = g.values;
  c["gains"] = std::move(gains);
  Json options = Json::object();
  for (const OptionEntry& o : resolved.options) options[o.name] = o.value;
  c["options"] = std::move(options);
  return c;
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
