#pragma once
// Scenario files (YAML): see docs/file_formats.md; an example is tests/fixtures/open_loop_viscous.yaml
// (a copy of the acceptance fixture), and the paper study's are in scenarios/.
#include <memory>
#include <string>
#include <vector>

#include "mrm/io/overrides.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm {

namespace io {
class Value;        // src/io/yaml_reader.hpp: a YAML value with its file, line and key (the loaders' own)
class SourceFiles;  // src/io/source_files.hpp: files read and parsed once
}  // namespace io

// Loads a scenario and the robot it names, and checks everything that can be checked without
// running anything: keys, types, ranges, list lengths against the robot's joint count,
// fault joints. Throws InputError (file, line, key, expected) on the first problem.
// `overrides` edit the file's keys (and, with the prefix "robot.", the robot file's) before the
// checks, in order; an overridden value is checked like the file's own and its problems are
// reported at the override's `where` (see ScenarioOverride).
Scenario load_scenario_file(const std::string& path, const std::vector<ScenarioOverride>& overrides = {});

// A scenario file read once: the file, the robot file and the URDF it names are read and parsed at
// their first load and kept; each load() applies its overrides to the parsed documents (new nodes
// only along the overrides' paths) and checks the result exactly as load_scenario_file does,
// which is one load() of a new ScenarioSource. A campaign loads every episode from one. Loads
// may run on several threads at once. (An edit of the files after their first use is not seen.)
class ScenarioSource {
 public:
  explicit ScenarioSource(std::string path);
  Scenario load(const std::vector<ScenarioOverride>& overrides = {}) const;
  const std::string& path() const noexcept { return path_; }
  // Every file its loads have read so far (the scenario file, robot files, URDFs), by path, with
  // the SHA-256 of the bytes they were read with.
  std::vector<SourceDigest> digests() const;

 private:
  std::string path_;
  std::shared_ptr<io::SourceFiles> files_;
};

// The same from YAML (or JSON) text; relative paths inside resolve against base_dir; `file_label`
// names the source in messages.
Scenario load_scenario_text(const std::string& text, const std::string& file_label, const std::string& base_dir,
                            const std::vector<ScenarioOverride>& overrides = {});

// The one reader of a controller block ({type, preset, torque, gains, options}): a scenario's
// `controller:` and the controller entries of study and campaign files. dof sizes the open_loop
// torque list, `params` are the constants its expressions may use; `extra_keys` are further keys
// the caller reads itself from the same map (e.g. a study entry's name and title). Throws
// InputError at the offending key: an unknown key, an unknown preset, `torque` on a controller
// other than open_loop (or missing on it), a preset on open_loop (it has no gains), a gain that
// is not a number or a list of numbers. The type and the gain names are checked when the
// controller is built (make_controller).
ControllerSpec read_controller_block(const io::Value& block, int dof, const std::vector<NamedConstant>& params,
                                     const std::vector<std::string>& extra_keys = {});

}  // namespace mrm
