#include <algorithm>
#include <cctype>
#include <filesystem>
#include <optional>
#include <set>

#include "mrm/core/hashing.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/io/study_file.hpp"
#include "mrm/simulation/controller_factory.hpp"
#include "yaml_reader.hpp"

namespace mrm {
namespace {

using io::Map;
using io::Value;

const std::vector<std::string> kFigureKinds{"observer", "tracking", "errors", "inputs"};

std::string read_name(const Map& m, const std::string& what) { return io::read_string(m.require("name", what), what); }

// A name not used before in `names` (names are directories and table files).
void unique(const Value& v, const std::string& name, std::set<std::string>& names) {
  if (!names.insert(name).second) v.fail("a name not used before in the list; got \"" + name + "\" again");
}

// A run directory's name: letters, digits, '_', '-' and '.', not "." or "..".
std::string read_directory_name(const Value& v, const std::string& what) {
  std::string name = io::read_string(v, what);
  const auto ok = [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '-' || c == '.'; };
  if (name == "." || name == ".." || !std::all_of(name.begin(), name.end(), ok))
    v.fail_got(what + ": letters, digits, _, - and . (a directory name)");
  return name;
}

// controllers: a list of entries, each a controller type (its default gains) or a controller
// block {type, preset, gains, options} with a name and a title. dof: the study's robot size
// (open_loop's torque list).
std::vector<StudyController> read_controllers(const Map& top, int dof) {
  const std::string what =
      "a list of controllers, one table row each: a type, or a map {type, preset, gains, options, name, title}";
  std::vector<StudyController> out;
  std::set<std::string> seen;
  const std::vector<std::string> types = controller_types();
  for (const Value& v : io::read_list(top.require("controllers", what), -1, what)) {
    StudyController c;
    if (v.is_map()) {
      const Map any(v, "a controller: a type, or a map {type, preset, gains, options, name, title}");
      if (auto tv = any.get("type")) (void)io::read_choice(*tv, types);
      c.spec = read_controller_block(v, dof, {}, {"name", "title"});
      const std::optional<Value> nv = any.get("name");
      c.name = nv ? read_directory_name(*nv, "the entry's name") : c.spec.type;
      unique(nv ? *nv : *any.get("type"), c.name, seen);
      c.title = any.has("title") ? io::read_string(*any.get("title"), "its row label in the tables (text)") : c.name;
    } else {
      c.spec.type = io::read_choice(v, types);
      c.spec.where = v.where();
      c.name = c.title = c.spec.type;
      unique(v, c.name, seen);
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<StudyTable> read_tables(const Map& top) {
  const std::string what = "a list of tables ({name, title}); each writes NAME.csv and NAME.md";
  std::vector<StudyTable> out;
  std::set<std::string> seen;
  for (const Value& v : io::read_list(top.require("tables", what), -1, what)) {
    const Map m(v, {"name", "title"}, "a table: a map {name, title}");
    StudyTable t;
    t.name = read_name(m, "the table's file name (a word)");
    unique(*m.get("name"), t.name, seen);
    t.title = io::read_string(m.require("title", "the table's heading (text)"));
    out.push_back(std::move(t));
  }
  return out;
}

// published: {COLUMN: {CONTROLLER: [rmse per joint]}}
std::map<std::string, std::map<std::string, std::vector<double>>> read_published(const Map& top) {
  std::map<std::string, std::map<std::string, std::vector<double>>> out;
  auto v = top.get("published");
  if (!v) return out;
  const Map cols(*v, "a map of published columns (name: {controller type: [RMSE per joint]})");
  for (const auto& col : cols.entries()) {
    const Map ctls(col.value, "a map controller type: [RMSE per joint] (rad)");
    for (const auto& c : ctls.entries())
      out[col.name][c.name] =
          io::read_numbers(c.value, -1, io::Range::non_negative, "rad", "a list of RMSE values, one per joint (rad)");
  }
  return out;
}

}  // namespace

Study load_study_file(const std::string& path) {
  const std::string keys = "controllers, tables, scenarios, published, figures";
  const std::string text = io::read_text_file(path, "study file");
  const Value top = io::parse_document(text, path, "study file", keys);
  const Map m(top, {"controllers", "tables", "scenarios", "published", "figures"}, "a map with keys " + keys);
  Study study;
  study.file = path;
  study.sources.push_back(SourceDigest{path, sha256_hex(text)});
  study.tables = read_tables(m);
  study.published = read_published(m);

  const std::string dir = std::filesystem::path(path).parent_path().string();
  const std::string what = "a list of scenarios ({name, file, title, table, published})";
  std::set<std::string> names, tables;
  for (const auto& t : study.tables) tables.insert(t.name);
  int dof = 0;
  for (const Value& v : io::read_list(m.require("scenarios", what), -1, what)) {
    const Map sm(v, {"name", "file", "title", "table", "published"},
                 "a scenario: a map {name, file, title, table, published}");
    StudyScenario sc;
    sc.name = read_name(sm, "the runs' directory name (a word)");
    unique(*sm.get("name"), sc.name, names);
    const Value fv = sm.require("file", "a scenario file relative to the study file");
    sc.file = io::read_string(fv);
    sc.path = (std::filesystem::path(dir) / sc.file).lexically_normal().string();
    sc.title = io::read_string(sm.require("title", "its heading in the table (text)"));
    const Value tv = sm.require("table", "the name of one of the tables");
    std::vector<std::string> table_names;
    for (const auto& t : study.tables) table_names.push_back(t.name);
    sc.table = io::read_choice(tv, table_names);
    sc.scenario = load_scenario_file(sc.path);
    const Scenario& scenario = sc.scenario;
    if (auto pv = sm.get("published")) {
      sc.paper = io::read_string(*pv);
      const auto col = study.published.find(sc.paper);
      if (col == study.published.end()) pv->fail_got("the name of a column of `published`");
      for (const auto& [ctl, values] : col->second)
        if (static_cast<int>(values.size()) != scenario.model.dof())
          pv->fail("a column whose lists have one value per joint of this scenario's robot (" +
                   std::to_string(scenario.model.dof()) + "); published." + sc.paper + "." + ctl + " has " +
                   std::to_string(values.size()));
    }
    // One robot size per study: the manifest gives the figure script one joint count.
    if (dof == 0) dof = scenario.model.dof();
    if (scenario.model.dof() != dof)
      fv.fail("a scenario on a robot with " + std::to_string(dof) + " joints, like the study's first; this one has " +
              std::to_string(scenario.model.dof()));
    study.scenarios.push_back(std::move(sc));
  }
  // After the scenarios: an entry's block is read for the study's robot size.
  study.controllers = read_controllers(m, dof);

  if (auto fv = m.get("figures")) {
    const std::string fwhat = "a list of figures ({name, kind, scenario, controller or controllers, title})";
    std::set<std::string> seen;
    std::vector<std::string> scenario_names, controller_names;
    for (const auto& sc : study.scenarios) scenario_names.push_back(sc.name);
    for (const auto& c : study.controllers) controller_names.push_back(c.name);
    for (const Value& v : io::read_list(*fv, -1, fwhat)) {
      const Map f(v, {"name", "kind", "scenario", "controller", "controllers", "title"},
                  "a figure: a map {name, kind, scenario, controller or controllers, title}");
      StudyFigure fig;
      fig.name = read_name(f, "the figure's file name (a word)");
      unique(*f.get("name"), fig.name, seen);
      fig.kind = io::read_choice(f.require("kind", "one of: " + io::join(kFigureKinds)), kFigureKinds);
      fig.scenario = io::read_choice(f.require("scenario", "the name of one of the scenarios"), scenario_names);
      if (fig.kind == "observer") {
        fig.controller = io::read_choice(f.require("controller", "the name of the controller whose observer is drawn"),
                                         controller_names);
        f.restrict_keys({"name", "kind", "scenario", "controller", "title"},
                        "of an observer figure (it draws one controller)");
      } else {
        f.restrict_keys({"name", "kind", "scenario", "title", "controllers"}, "of a " + fig.kind + " figure");
        if (auto cv = f.get("controllers")) {
          std::set<std::string> drawn;
          for (const Value& c : io::read_list(*cv, -1, "a list of controller names (the entries drawn)")) {
            fig.controllers.push_back(io::read_choice(c, controller_names));
            unique(c, fig.controllers.back(), drawn);
          }
        }
      }
      fig.title = io::read_string(f.require("title", "the figure's title (text)"));
      study.figures.push_back(std::move(fig));
    }
  }
  return study;
}

}  // namespace mrm
