#pragma once
// A controller as a scenario file names it: its type, preset, gains and options, each with
// where it was written. The controller factory (controller_factory.hpp) builds it.
#include <memory>
#include <string>
#include <vector>

#include "mrm/core/source_location.hpp"

namespace mrm {

class ExternalControllerFactory;  // mrm/simulation/external_controller.hpp

// One controller gain as written in `controller.gains`: a scalar (all joints) or one per joint.
struct GainEntry {
  std::string name;
  std::vector<double> values;
  SourceLocation where;
};

// One boolean or word option in `controller.options` (ablation switches, variants).
struct OptionEntry {
  std::string name;
  std::string value;
  SourceLocation where;
};

// Where a controller's gains start before `gains` overrides them (docs/file_formats.md, controller):
// default = the engineered defaults (each Gains struct's default-constructed values), paper = the
// paper's literal values (each Gains struct's paper()).
inline constexpr const char* kControllerPresets[] = {"default", "paper"};

struct ControllerSpec {
  std::string type;                 // open_loop, nn_itsmc, pid_smc, nftsmc, pd_jtf, computed_torque, plugin, python
  std::string preset = "default";   // one of kControllerPresets
  std::vector<std::string> torque;  // open_loop: motor-side N m, one expression of t per joint
  std::vector<GainEntry> gains;
  std::vector<OptionEntry> options;
  SourceLocation where;
  // plugin only (docs/benchmark.md): the shared library's path as the loader opens it (the file's
  // `library`, relative to the file that names it, made absolute), the entry's `name`, and where
  // `library` was written. In a resolved spec, library_sha256 is the library file's SHA-256.
  std::string library;
  std::string name;
  SourceLocation library_where;
  std::string library_sha256;
  // python only (mrm/simulation/external_controller.hpp): the factory that builds it (set by the
  // module mrm_ftc; null in a spec read from a file by itself). name is then the class, library
  // the file that defines it and library_sha256 that file's SHA-256 (provenance).
  std::shared_ptr<const ExternalControllerFactory> external;
};

}  // namespace mrm
