// The benchmark's suite files and controller files (mrm/io/benchmark_file.hpp, docs/benchmark.md).
#include "mrm/io/benchmark_file.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "mrm/core/data_dirs.hpp"
#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/scenario_file.hpp"
#include "yaml_reader.hpp"

namespace mrm {
namespace {

namespace fs = std::filesystem;
using io::Map;
using io::Value;

const std::vector<std::string> kSuiteKeys{"reference", "tuned_dir", "tuned", "entries"};
const std::vector<std::string> kEntryKeys{"class", "arm", "campaign", "episodes"};

// A lower-case word: letters, digits and '_' (a class, an arm, a controller name: they name files).
bool is_word(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(),
                                   [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_'; });
}

std::string read_word(const Value& v, const std::string& what) {
  std::string s = io::read_string(v, what);
  if (!is_word(s)) v.fail_got(what + " (a word of lower-case letters, digits and _)");
  return s;
}

std::string relative_to(const std::string& file, const std::string& path) {
  const fs::path p(path);
  return p.is_absolute() ? p.string() : (fs::path(file).parent_path() / p).lexically_normal().string();
}

std::vector<std::string> shipped_suites() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(fs::path(benchmarks_dir()) / "suites", ec))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

std::vector<std::string> BenchmarkSuite::classes() const {
  std::vector<std::string> c;
  for (const auto& e : entries)
    if (std::find(c.begin(), c.end(), e.fault_class) == c.end()) c.push_back(e.fault_class);
  return c;
}

std::string benchmarks_dir() { return shipped_data_dir("benchmarks"); }

std::string benchmark_suite_file(const std::string& name_or_path) {
  const SourceLocation where{"command line", 0, "--suite"};
  const bool is_path = name_or_path.find('/') != std::string::npos ||
                       (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml");
  std::error_code ec;
  if (is_path) {
    if (!fs::is_regular_file(name_or_path, ec))
      throw InputError(where, "a suite file; " + name_or_path + " is not one");
    return name_or_path;
  }
  std::string file = (fs::path(benchmarks_dir()) / "suites" / (name_or_path + ".yaml")).string();
  if (!is_word(name_or_path) || !fs::is_regular_file(file, ec)) {
    const std::vector<std::string> names = shipped_suites();
    throw InputError(where, "a benchmark suite: " + (names.empty() ? std::string("(none found)") : io::join(names)) +
                                " (benchmarks/suites/NAME.yaml in " + benchmarks_dir() +
                                ") or a suite file's path; got \"" + name_or_path + "\"");
  }
  return file;
}

ControllerSpec load_controller_file(const std::string& path, int dof, const std::vector<NamedConstant>& params) {
  const std::string text = io::read_text_file(path, "controller file");
  const Value top = io::parse_document(text, path, "controller file", "controller");
  const Map m(top, {"controller"}, "a map with the one key controller (a scenario's controller block)");
  const Value block = m.require("controller", "a controller block {type, preset, gains, options}");
  if (!block.is_map()) block.fail_got("a controller block {type, preset, gains, options} (a map)");
  return read_controller_block(block, dof, params);
}

BenchmarkSuite load_benchmark_suite(const std::string& name_or_path) {
  BenchmarkSuite suite;
  suite.file = benchmark_suite_file(name_or_path);
  suite.name = fs::path(suite.file).stem().string();
  const std::string text = io::read_text_file(suite.file, "benchmark suite file");
  suite.sources.push_back(SourceDigest{suite.file, sha256_hex(text)});
  const Value top = io::parse_document(text, suite.file, "benchmark suite file", io::join(kSuiteKeys));
  const Map m(top, kSuiteKeys, "a map with keys " + io::join(kSuiteKeys));
  suite.reference_dir = relative_to(suite.file, io::read_path(m.require("reference",
                                                                        "the reference rows' directory, relative to "
                                                                        "this file"),
                                                              "a directory path"));
  std::string tuned_dir;
  std::vector<std::string> tuned_names;
  if (auto v = m.get("tuned")) {
    for (const Value& t : io::read_list(*v, -1, "a list of controller names (tuned_dir/ARM/NAME.yaml)")) {
      const std::string name = read_word(t, "a controller name");
      if (std::find(tuned_names.begin(), tuned_names.end(), name) != tuned_names.end())
        t.fail("each name once; \"" + name + "\" is listed twice");
      tuned_names.push_back(name);
    }
    tuned_dir = relative_to(
        suite.file, io::read_path(m.require("tuned_dir", "the tuned controllers' directory"), "a directory path"));
  } else if (m.has("tuned_dir")) {
    throw InputError(m.where_of("tuned_dir"), "only with `tuned` (the names of the tuned controllers)");
  }
  const Value ev = m.require("entries", "a non-empty list of {class, arm, campaign[, episodes]}");
  for (const Value& e : io::read_list(ev, -1, "a non-empty list of {class, arm, campaign[, episodes]}")) {
    const Map em(e, kEntryKeys, "an entry {class, arm, campaign[, episodes]}");
    BenchmarkEntry entry;
    entry.where = e.where();
    entry.fault_class = read_word(em.require("class", "the fault class (a word)"), "the fault class");
    entry.arm = read_word(em.require("arm", "the arm (a word)"), "the arm");
    for (const auto& prev : suite.entries)
      if (prev.fault_class == entry.fault_class && prev.arm == entry.arm)
        e.fail("each (class, arm) once; " + entry.id() + " is listed twice");
    const Value cv = em.require("campaign", "a campaign file, relative to this file");
    entry.campaign = load_campaign_file(relative_to(suite.file, io::read_path(cv, "a campaign file's path")));
    if (!entry.campaign.grid.empty() && entry.campaign.grid_points() != 1)
      cv.fail("a campaign without a grid of several points (the benchmark pairs episodes by number)");
    if (auto n = em.get("episodes")) {
      const long most = entry.campaign.episodes_per_point;
      entry.campaign.episodes_per_point = static_cast<long>(io::read_integer_in(
          *n, 1, most, "episodes: the campaign's first ones (it has " + std::to_string(most) + ")"));
    }
    if (!tuned_names.empty()) {
      const Scenario base = entry.campaign.base_source->load({});
      for (const std::string& name : tuned_names) {
        const std::string file = (fs::path(tuned_dir) / entry.arm / (name + ".yaml")).string();
        CampaignController c;
        c.name = name + "_tuned";
        c.block = true;
        c.spec = load_controller_file(file, base.model.dof(), base.parameters);
        c.where = c.spec.where;
        for (const auto& own : entry.campaign.controllers)
          if (own.name == c.name) throw InputError(own.where, "a name other than the tuned " + c.name);
        entry.tuned.push_back(std::move(c));
        entry.tuned_sources.push_back(SourceDigest{file, sha256_hex(io::read_text_file(file, "controller file"))});
      }
    }
    suite.entries.push_back(std::move(entry));
  }
  return suite;
}

}  // namespace mrm
