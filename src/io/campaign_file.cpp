// Campaign files: parsing and checking (docs/campaigns.md). The scenario side of each key path
// (whether the path exists, whether the key takes the value) is the scenario loader's job; see
// validate_campaign.
#include <yaml-cpp/yaml.h>

#include <fmt/core.h>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/number_text.hpp"
#include "mrm/io/campaign_file.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "yaml_reader.hpp"

namespace mrm {
namespace {

using io::Map;
using io::Range;
using io::Value;

const std::vector<std::string> kTopKeys{"base", "controllers", "episodes", "seed", "vary", "grid"};
const std::vector<std::string> kDistributions{"uniform", "log_uniform", "normal", "choice"};

// A value as YAML text for an override: scalars as written, anything else in flow style.
std::string yaml_text(const Value& v) {
  if (v.is_null()) v.fail_got("a value (a number, a word, or a list)");
  // A quoted scalar stays quoted: "0.3" is a string where the key takes one, and refused where
  // the key takes a number, as in the scenario file itself.
  if (v.is_scalar() && !v.doc().quoted()) return v.scalar();
  YAML::Emitter e;
  if (v.is_scalar()) {
    e << YAML::DoubleQuoted << v.scalar();
    return e.c_str();
  }
  e << YAML::Flow;
  io::emit(e, v.doc());
  return e.c_str();
}

// The path's syntax and whether it exists are the scenario loader's to check (validate_campaign);
// controller.type is the one path a campaign sets itself.
void check_path(const std::string& path, const SourceLocation& where) {
  if (path == "controller.type" || path == "controller")
    throw InputError(where, "a key path other than controller.type (the campaign's `controllers` list sets it)");
}

std::string pair_text(const char* a, const char* b, const std::string& condition, const std::string& unit = "") {
  return std::string("a list [") + a + ", " + b + "] of 2 finite numbers with " + condition +
         (unit.empty() ? "" : " (" + unit + ")");
}

CampaignAxis read_distribution(const Map::Entry& entry, const std::string& file) {
  CampaignAxis axis;
  axis.path = entry.name;
  axis.where = SourceLocation{file, entry.key_line, entry.name};
  check_path(axis.path, axis.where);
  const std::string what =
      "a distribution: a map with one key of " + io::join(kDistributions) + ", e.g. { uniform: [0.1, 0.4] }";
  const Map m(entry.value, kDistributions, what);
  if (m.entries().size() != 1) entry.value.fail(what + "; got " + std::to_string(m.entries().size()) + " keys");
  const Map::Entry& d = m.entries().front();
  if (d.name == "uniform") {
    axis.kind = CampaignAxis::Kind::uniform;
    const std::string e = pair_text("a", "b", "a < b");
    const auto ab = io::read_numbers(d.value, 2, Range::any, "", e);
    if (!(ab[0] < ab[1])) d.value.fail(e + "; got [" + fmt_number(ab[0]) + ", " + fmt_number(ab[1]) + "]");
    axis.a = ab[0];
    axis.b = ab[1];
  } else if (d.name == "log_uniform") {
    axis.kind = CampaignAxis::Kind::log_uniform;
    const std::string e = pair_text("a", "b", "0 < a < b");
    const auto ab = io::read_numbers(d.value, 2, Range::any, "", e);
    if (!(0.0 < ab[0] && ab[0] < ab[1]))
      d.value.fail(e + "; got [" + fmt_number(ab[0]) + ", " + fmt_number(ab[1]) + "]");
    axis.a = ab[0];
    axis.b = ab[1];
  } else if (d.name == "normal") {
    axis.kind = CampaignAxis::Kind::normal;
    const std::string e =
        "a list [mean, std] with std > 0, or [mean, std, min, max] (truncated to [min, max], min < max)";
    if (!d.value.is_list() || (d.value.size() != 2 && d.value.size() != 4)) d.value.fail_got(e);
    const auto p = io::read_numbers(d.value, static_cast<int>(d.value.size()), Range::any, "", e);
    if (!(p[1] > 0.0)) d.value.fail(e + "; got std " + fmt_number(p[1]));
    axis.a = p[0];
    axis.b = p[1];
    axis.lo = -std::numeric_limits<double>::infinity();
    axis.hi = std::numeric_limits<double>::infinity();
    if (p.size() == 4) {
      if (!(p[2] < p[3])) d.value.fail(e + "; got min " + fmt_number(p[2]) + " >= max " + fmt_number(p[3]));
      const boost::math::normal_distribution<double> n(p[0], p[1]);
      if (!(boost::math::cdf(n, p[3]) - boost::math::cdf(n, p[2]) > 1e-12))
        d.value.fail(e + "; [min, max] holds almost none of the distribution (probability < 1e-12)");
      axis.lo = p[2];
      axis.hi = p[3];
    }
  } else {
    axis.kind = CampaignAxis::Kind::choice;
    for (const Value& v : io::read_list(d.value, -1, "a non-empty list of values to choose from"))
      axis.values.push_back(yaml_text(v));
  }
  return axis;
}

CampaignAxis read_grid_axis(const Map::Entry& entry, const std::string& file) {
  CampaignAxis axis;
  axis.path = entry.name;
  axis.kind = CampaignAxis::Kind::grid;
  axis.where = SourceLocation{file, entry.key_line, entry.name};
  check_path(axis.path, axis.where);
  for (const Value& v : io::read_list(entry.value, -1, "a non-empty list of values (the grid's points on this path)"))
    axis.values.push_back(yaml_text(v));
  return axis;
}

// The robot file a scenario names, when it is a file (a shipped model's name otherwise).
std::string robot_file_of(const Scenario& base) {
  namespace fs = std::filesystem;
  const fs::path p = fs::path(base.file).parent_path() / base.robot_source;
  std::error_code ec;
  return fs::is_regular_file(p, ec) ? p.string() : std::string();
}

// The `controllers` entries: a plain type, or a block (the scenario loader's reader, for the
// base's joints and parameters) with an optional name. Names are unique.
void read_controllers(const std::vector<Value>& entries, const Scenario& base, CampaignSpec& spec) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Value& v = entries[i];
    CampaignController c;
    c.where = v.where();
    if (v.is_map()) {
      c.spec = read_controller_block(v, base.model.dof(), base.parameters, {"name"});
      c.block = true;
      const Map m(v, "a controller block");
      c.name = m.has("name") ? io::read_string(*m.get("name"), "the entry's name (its rows' controller column)")
                             : c.spec.type;
    } else {
      c.spec.type = c.name = io::read_choice(v, controller_types_in_files());
      c.where.key = "controllers[" + std::to_string(i) + "]";
    }
    for (const auto& prev : spec.controllers)
      if (prev.name == c.name) v.fail("each name once; \"" + c.name + "\" is listed twice (give the entry a name)");
    if (c.name.find_first_of(",\"\n\r") != std::string::npos)
      v.fail_got("a name without commas, quotes or line breaks");
    spec.controllers.push_back(std::move(c));
  }
  // A block is the whole controller: a drawn or swept controller.* path would have no block to edit.
  for (const auto& c : spec.controllers)
    if (c.block)
      for (const auto* axes : {&spec.grid, &spec.vary})
        for (const auto& a : *axes)
          if (a.path.rfind("controller.", 0) == 0)
            throw InputError(a.where, "a path outside controller (controller " + c.name +
                                          " is a whole block; list plain types to vary their gains)");
}

}  // namespace

// The product of the grid lists' lengths in decimal, exact whatever its size ("1" for no grid).
std::string grid_point_count(const std::vector<CampaignAxis>& grid) {
  std::vector<std::uint32_t> limbs{1};  // base 10^9, least significant first
  for (const auto& g : grid) {
    std::uint64_t carry = 0;
    for (std::uint32_t& l : limbs) {
      const std::uint64_t x = std::uint64_t{l} * g.values.size() + carry;
      l = static_cast<std::uint32_t>(x % 1000000000U);
      carry = x / 1000000000U;
    }
    while (carry > 0) {
      limbs.push_back(static_cast<std::uint32_t>(carry % 1000000000U));
      carry /= 1000000000U;
    }
  }
  std::string text = std::to_string(limbs.back());
  for (std::size_t i = limbs.size() - 1; i-- > 0;) text += fmt::format("{:09}", limbs[i]);
  return text;
}

namespace {
// The line of a top-level key (0 when absent).
int key_line_of(const Map& m, std::string_view key) {
  for (const auto& e : m.entries())
    if (e.name == key) return e.key_line;
  return 0;
}
}  // namespace

long CampaignSpec::grid_points() const {
  long n = 1;
  for (const auto& g : grid) n *= static_cast<long>(g.values.size());
  return n;
}

std::vector<std::string> CampaignSpec::controller_names() const {
  std::vector<std::string> names;
  for (const auto& c : controllers) names.push_back(c.name);
  return names;
}

std::vector<std::string> CampaignSpec::parameter_columns() const {
  std::vector<std::string> c;
  for (const auto& g : grid) c.push_back(g.path);
  for (const auto& v : vary) c.push_back(v.path);
  return c;
}

CampaignSpec load_campaign_file(const std::string& path) {
  const std::string text = io::read_text_file(path, "campaign file");
  const Value top = io::parse_document(text, path, "campaign file", io::join(kTopKeys));
  const Map m(top, kTopKeys, "a map with keys " + io::join(kTopKeys));
  CampaignSpec spec;
  spec.file = path;

  const std::string base_expected = "a scenario file path, relative to the campaign file";
  const Value base_value = m.require("base", base_expected);
  const std::filesystem::path base_rel = io::read_path(base_value, base_expected);
  spec.base = base_rel.is_absolute()
                  ? base_rel.string()
                  : (std::filesystem::path(path).parent_path() / base_rel).lexically_normal().string();

  const std::string cexp = "a non-empty list of controllers: a type (" + io::join(controller_types_in_files()) +
                           ") or a map {name, type, preset, gains, options}";
  const Value cv = m.require("controllers", cexp);
  spec.controllers_where = cv.where();
  const std::vector<Value> entries = io::read_list(cv, -1, cexp);
  for (const Value& v : entries) {  // the types now; a block's rest once the base is loaded (its joints)
    if (!v.is_map())
      (void)io::read_choice(v, controller_types_in_files());
    else if (auto tv = Map(v, "a controller block").get("type"))
      (void)io::read_choice(*tv, controller_types_in_files());
  }

  if (auto v = m.get("episodes"))
    spec.episodes_per_point =
        static_cast<long>(io::read_integer_in(*v, 1, kMaxCampaignEpisodes, "episodes per grid point"));
  if (auto v = m.get("grid")) {
    const Map g(*v, "a map of key path: [values...]");
    for (const auto& e : g.entries()) spec.grid.push_back(read_grid_axis(e, path));
  }
  if (auto v = m.get("vary")) {
    const Map g(*v, "a map of key path: distribution");
    for (const auto& e : g.entries()) spec.vary.push_back(read_distribution(e, path));
    if (!m.has("seed"))
      throw InputError(m.where_of("seed"), "missing; a campaign with `vary` needs a seed (an integer >= 0)");
  }
  if (auto v = m.get("seed")) spec.seed = io::read_unsigned(*v);
  for (const auto& g : spec.grid)
    for (const auto& v : spec.vary)
      if (g.path == v.path) throw InputError(v.where, "a path in either grid or vary, not both");
  // The episodes in all, counted exactly (the grid's product can exceed any integer type).
  if (const std::string points = grid_point_count(spec.grid);
      points.size() > 7 || std::stol(points) > kMaxCampaignEpisodes)
    throw InputError(SourceLocation{path, key_line_of(m, "grid"), "grid"},
                     "a grid of at most " + std::to_string(kMaxCampaignEpisodes) +
                         " points (the campaign limit of episodes); it has " + points +
                         " (the product of its lists' lengths)");
  else if (spec.episode_count() > kMaxCampaignEpisodes)
    throw InputError(SourceLocation{path, key_line_of(m, "episodes"), "episodes"},
                     "at most " + std::to_string(kMaxCampaignEpisodes) +
                         " episodes in all (the campaign limit); grid points x episodes = " + points + " x " +
                         std::to_string(spec.episodes_per_point) + " = " + std::to_string(spec.episode_count()));

  // The base is loaded once here, so that its own problems are reported as its own, and for the
  // bytes of its robot file (the journal's fingerprint). Every episode loads from the same parse.
  spec.base_source = std::make_shared<const ScenarioSource>(spec.base);
  const Scenario base = spec.base_source->load({});
  if (!base.reference.given)
    throw InputError(base_value.where(),
                     "a base scenario with a reference (the campaign's metrics are tracking errors)");
  read_controllers(entries, base, spec);
  std::uint64_t h = fnv1a64(text);
  h = fnv1a64(io::read_text_file(spec.base, "scenario file"), h);
  const std::string robot = robot_file_of(base);
  h = fnv1a64(robot.empty() ? base.robot_source : io::read_text_file(robot, "robot file"), h);
  // A plugin's library is part of what made the rows (a rebuilt plugin must not resume them). One
  // that does not exist is reported when its controller is built, at its `library` key.
  std::vector<SourceDigest> libraries;
  for (const auto& c : spec.controllers) {
    std::error_code ec;
    if (c.spec.library.empty() || !std::filesystem::is_regular_file(c.spec.library, ec)) continue;
    const std::string bytes = io::read_text_file(c.spec.library, "plugin library");
    h = fnv1a64(bytes, h);
    libraries.push_back(SourceDigest{c.spec.library, sha256_hex(bytes)});
  }
  spec.fingerprint = h;
  spec.sources.push_back(SourceDigest{path, sha256_hex(text)});
  for (const SourceDigest& f : base.sources) spec.sources.push_back(f);
  for (const SourceDigest& f : libraries) spec.sources.push_back(f);
  return spec;
}

void bind_external_controllers(CampaignSpec& spec, const ExternalControllers& external, const SourceLocation& where) {
  if (external.empty()) return;
  std::vector<bool> bound(external.size(), false);
  for (CampaignController& c : spec.controllers) {
    std::size_t k = 0;
    while (k < external.size() && external[k].name != c.name) ++k;
    if (c.spec.type != kExternalControllerType) {
      if (k < external.size())
        throw InputError(where, "a name that is not one of the campaign's own controllers (" + spec.file + " lists \"" +
                                    c.name + "\" at line " + std::to_string(c.where.line) +
                                    "); rename the Python class's entry");
      continue;
    }
    if (k == external.size())
      throw InputError(c.where, "a Python class for this type: python entry, given as controllers={\"" + c.name +
                                    "\": Class} (the entry's name, default python)");
    if (c.block) {
      bind_external(c.spec, external[k].factory);
    } else {  // a plain `python`: the base's controller gains are another type's; the class's defaults
      c.spec = external_controller_spec(external[k].factory, c.where);
      c.block = true;
    }
    bound[k] = true;
  }
  // A python entry is a whole block: a drawn or swept controller.* path would have no block to edit.
  for (const auto& c : spec.controllers)
    if (c.spec.external)
      for (const auto* axes : {&spec.grid, &spec.vary})
        for (const auto& a : *axes)
          if (a.path.rfind("controller.", 0) == 0)
            throw InputError(a.where, "a path outside controller (the Python controller " + c.name +
                                          " is a whole block; give it its own campaign)");
  for (std::size_t k = 0; k < external.size(); ++k) {
    if (bound[k]) continue;
    const std::string& name = external[k].name;
    if (name.empty() || name.find_first_of(",\"\n\r") != std::string::npos)
      throw InputError(where, "a name without commas, quotes or line breaks, not empty; got \"" + name + "\"");
    for (const auto* axes : {&spec.grid, &spec.vary})
      for (const auto& a : *axes)
        if (a.path.rfind("controller.", 0) == 0)
          throw InputError(a.where, "a path outside controller (the Python controller " + name +
                                        " is a whole block; give it its own campaign)");
    for (const CampaignController& other : spec.controllers)
      if (other.name == name) throw InputError(where, "each name once; \"" + name + "\" is given twice");
    CampaignController c;
    c.name = name;
    c.block = true;
    c.where = where;
    c.spec = external_controller_spec(external[k].factory, where);
    spec.controllers.push_back(std::move(c));
  }
  for (const ExternalController& e : external) {
    spec.fingerprint =
        fnv1a64(e.name + '\n' + e.factory->class_name() + '\n' + e.factory->source_sha256(), spec.fingerprint);
    const std::string file = e.factory->source_file();
    if (file.empty()) continue;
    bool seen = false;
    for (const SourceDigest& d : spec.sources) seen = seen || d.path == file;
    if (!seen) spec.sources.push_back(SourceDigest{file, e.factory->source_sha256()});
  }
}

}  // namespace mrm
