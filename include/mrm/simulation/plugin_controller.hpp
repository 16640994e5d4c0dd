#pragma once
// Controllers from outside the library: one joint's controller in a shared library that
// implements the plugin part of mrm/controllers/joint_controller.h (docs/benchmark.md). The
// controller factory builds `type: plugin` here (make_plugin_controller, registered in
// controller_factory.cpp); everything else (simulate, campaign, tune, Python) goes through it.
#include <memory>
#include <string>
#include <vector>

#include "mrm/controllers/arm_controller.hpp"
#include "mrm/core/source_location.hpp"
#include "mrm/simulation/controller_factory.hpp"

namespace mrm {

// One gain of a plugin's schema (mrm_jc_gain_schema), as the loader checked it.
struct PluginGain {
  std::string name;
  std::string unit;
  double default_value = 0.0;
  double min = 0.0;
  double max = 0.0;
};

// A loaded plugin library as it describes itself (mrm_jc_plugin_info).
struct PluginDescription {
  std::string path;    // as opened
  std::string name;    // the library's own name for its controller
  std::string sha256;  // of the library file
  std::vector<PluginGain> gains;
};

// Opens the library at `path` once per process (later calls return the same; libraries are
// never unloaded) and checks it: it loads, exports the five functions, declares
// MRM_JC_PLUGIN_ABI_VERSION and real_size 8, and its gain schema is well formed. Throws
// InputError at `where` (the scenario's `library` key) with one line saying what is wrong.
PluginDescription describe_plugin(const std::string& path, const SourceLocation& where);

// `type: plugin`: the gains of spec (checked against the library's schema: names, one number or
// one per joint, within [min, max]) and one plugin state per module (create(); a gain it refuses
// is an InputError at the gain's entry).
std::unique_ptr<ArmController> make_plugin_controller(const ControllerSpec& spec, const ControllerContext& ctx);

}  // namespace mrm
