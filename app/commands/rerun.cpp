// `simulate --from DIR/summary.json`: the run a summary.json records, run again from its
// provenance block (mrm/output/provenance.hpp): the same scenario file, checked against the
// SHA-256 of every file the run read, with the controller exactly as it resolved (every gain per
// joint, every option), so the new run repeats the recorded one bitwise.
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/run.hpp"
#include "run_scenario.hpp"

namespace mrm::app {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The summary's value at `key` (dotted, for messages), which must have the given type.
const Json& require(const Json& j, const std::string& file, const std::string& key, const char* name,
                    Json::value_t type, const std::string& expected) {
  const auto it = j.find(name);
  if (it == j.end() || it->type() != type)
    throw InputError(file, 0, key, expected + (it == j.end() ? " (missing)" : " (got " + it->dump() + ")"));
  return *it;
}

// A path of the recorded run: relative ones are relative to its working directory.
std::string recorded_path(const std::string& path, const std::string& working_directory) {
  const fs::path p(path);
  return p.is_absolute() || working_directory == "unknown" ? path : (fs::path(working_directory) / p).string();
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

ControllerSpec controller_of(const Json& c, const std::string& file) {
  const std::string key = "provenance.controller";
  const auto str = Json::value_t::string;
  ControllerSpec spec;
  spec.where = SourceLocation{file, 0, key};
  spec.type = require(c, file, key + ".type", "type", str, "the controller's type").get<std::string>();
  if (spec.type == "open_loop") {
    const Json& torque = require(c, file, key + ".torque", "torque", Json::value_t::array, "its torque expressions");
    for (const Json& t : torque) {
      if (!t.is_string()) throw InputError(file, 0, key + ".torque", "expressions (strings); got " + t.dump());
      spec.torque.push_back(t.get<std::string>());
    }
    return spec;
  }
  spec.preset = require(c, file, key + ".preset", "preset", str, "the preset").get<std::string>();
  if (spec.type == "plugin") {
    spec.library = require(c, file, key + ".library", "library", str, "the plugin's library").get<std::string>();
    spec.library_where = SourceLocation{file, 0, key + ".library"};
    if (c.contains("name") && c["name"].is_string()) spec.name = c["name"].get<std::string>();
  }
  for (const auto& [name, values] :
       require(c, file, key + ".gains", "gains", Json::value_t::object, "a map of gains").items()) {
    GainEntry g{name, {}, SourceLocation{file, 0, key + ".gains." + name}};
    const std::string expected = "one number per joint (or \"inf\" / \"-inf\"); got ";
    if (!values.is_array()) throw InputError(g.where, expected + values.dump());
    for (const Json& v : values) {
      if (v == "inf")
        g.values.push_back(std::numeric_limits<double>::infinity());
      else if (v == "-inf")
        g.values.push_back(-std::numeric_limits<double>::infinity());
      else if (v.is_number())
        g.values.push_back(v.get<double>());
      else
        throw InputError(g.where, expected + values.dump());
    }
    spec.gains.push_back(std::move(g));
  }
  for (const auto& [name, value] :
       require(c, file, key + ".options", "options", Json::value_t::object, "a map of options").items()) {
    if (!value.is_string()) throw InputError(file, 0, key + ".options." + name, "a word; got " + value.dump());
    spec.options.push_back(
        OptionEntry{name, value.get<std::string>(), SourceLocation{file, 0, key + ".options." + name}});
  }
  return spec;
}

}  // namespace

PreparedRun prepare_rerun(const std::string& summary_path) {
  const std::string text = file_bytes(summary_path);
  if (text.empty())
    throw InputError(summary_path, 0, "", "a summary.json written by mrm-ftc simulate (cannot read it)");
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(summary_path, 0, "",
                     std::string("a summary.json written by mrm-ftc simulate (not JSON: ") + e.what() + ")");
  }
  if (!j.is_object()) throw InputError(summary_path, 0, "", "a summary.json written by mrm-ftc simulate");
  const Json& p = require(j, summary_path, "provenance", "provenance", Json::value_t::object,
                          "the provenance block (a summary.json of mrm-ftc 0.5 or later)");
  const std::string cwd = require(p, summary_path, "provenance.working_directory", "working_directory",
                                  Json::value_t::string, "the run's working directory")
                              .get<std::string>();
  const Json& sources =
      require(p, summary_path, "provenance.sources", "sources", Json::value_t::array, "the files the run read");
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const std::string key = "provenance.sources[" + std::to_string(i) + "]";
    const Json& s = sources[i];
    if (!s.is_object()) throw InputError(summary_path, 0, key, "{path, sha256}");
    const std::string path =
        require(s, summary_path, key + ".path", "path", Json::value_t::string, "a path").get<std::string>();
    const std::string sha =
        require(s, summary_path, key + ".sha256", "sha256", Json::value_t::string, "a digest").get<std::string>();
    const std::string file = recorded_path(path, cwd);
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
      throw InputError(summary_path, 0, key, "the file the run read, " + file + ", which is gone");
    const std::string now = sha256_hex(file_bytes(file));
    if (now != sha)
      throw InputError(
          summary_path, 0, key,
          "the file as the run read it: " + file + " has changed since (sha256 " + sha + " then, " + now + " now)");
  }
  const std::string scenario = recorded_path(
      require(j, summary_path, "scenario", "scenario", Json::value_t::string, "the scenario file").get<std::string>(),
      cwd);
  const ControllerSpec controller = controller_of(
      require(p, summary_path, "provenance.controller", "controller", Json::value_t::object, "the controller"),
      summary_path);
  return PreparedRun{make_simulator(load_scenario_file(scenario), controller)};
}

}  // namespace mrm::app
