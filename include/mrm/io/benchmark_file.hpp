#pragma once
// The fault-tolerance benchmark's suite files (docs/benchmark.md, "The suite"): a suite index
// lists (fault class, arm, campaign file) entries, where its committed reference rows are and which
// tuned reference controllers run beside the campaign's own; and the controller files (a YAML
// file holding one `controller:` block) that name a submitted or a tuned controller. The campaign
// layer (mrm/campaign/benchmark.hpp) runs them.
#include <string>
#include <vector>

#include "mrm/core/source_location.hpp"
#include "mrm/io/campaign_file.hpp"
#include "mrm/simulation/controller_spec.hpp"
#include "mrm/simulation/scenario.hpp"

namespace mrm {

// One entry of a suite: a fault class on an arm, as a campaign (its base, seed and draws).
struct BenchmarkEntry {
  std::string fault_class;  // e.g. "loss_of_effectiveness"
  std::string arm;          // e.g. "mrm3"
  // The campaign file as loaded, with `episodes` set from the entry when it gives one (the first
  // episodes of the campaign: the same draws). Its `controllers` are the reference controllers with
  // their default gains.
  CampaignSpec campaign;
  // The tuned reference controllers: tuned_dir/ARM/NAME.yaml for each name of the suite's `tuned`,
  // as blocks named NAME_tuned, and their files with their SHA-256.
  std::vector<CampaignController> tuned;
  std::vector<SourceDigest> tuned_sources;
  SourceLocation where;  // the entry in the suite file
  // "CLASS_ARM": the entry's reference rows file (CLASS_ARM.csv) and its key in the outputs.
  std::string id() const { return fault_class + "_" + arm; }
};

struct BenchmarkSuite {
  std::string name;           // the suite file's stem ("standard", "ci")
  std::string file;           // the suite file
  std::string reference_dir;  // its committed reference rows (`reference`, relative to the suite file)
  std::vector<BenchmarkEntry> entries;
  std::vector<SourceDigest> sources;  // the suite file
  // The fault classes in order of first appearance.
  std::vector<std::string> classes() const;
};

// The directory of the shipped suite (shipped_data_dir("benchmarks"): campaigns/, suites/, ...).
std::string benchmarks_dir();

// The suite file a --suite argument names: a NAME (a word) is benchmarks_dir()/suites/NAME.yaml; a
// path (with a '/' or ending in .yaml) is itself. An unknown name or a missing file is an InputError
// at "command line: --suite" listing the shipped suites.
std::string benchmark_suite_file(const std::string& name_or_path);

// Loads and checks a suite file and every campaign and tuned controller file it names (strict:
// unknown keys, types, an entry's episodes above its campaign's, a (class, arm) twice; InputError
// FILE:LINE: KEY: EXPECTED). Runs nothing.
BenchmarkSuite load_benchmark_suite(const std::string& name_or_path);

// A controller file: a YAML map with the one key `controller`, a scenario's controller block
// (read by the scenario loader's reader: its gains checked when it is built, at their file, line
// and key; a plugin's `library` relative to this file). `dof` and `params` are the arm's (the
// open_loop torque list, its expressions' constants).
ControllerSpec load_controller_file(const std::string& path, int dof, const std::vector<NamedConstant>& params);

}  // namespace mrm
