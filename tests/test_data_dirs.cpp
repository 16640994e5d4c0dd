// Where shipped data is found (mrm/core/data_dirs.hpp): the kind's own variable, then MRM_DATA_DIR,
// then BUILD/share/mrm beside the program (links to the source tree's directories).
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>

#include "mrm/core/data_dirs.hpp"
#include "mrm/io/robot_file.hpp"

namespace fs = std::filesystem;

namespace {
void clear_data_variables() {
  for (const char* v : {"MRM_DATA_DIR", "MRM_MODELS_DIR", "MRM_SCENARIOS_DIR", "MRM_SCRIPTS_DIR"}) ::unsetenv(v);
}
struct CleanEnvironment {
  CleanEnvironment() { clear_data_variables(); }
  ~CleanEnvironment() { clear_data_variables(); }
};
}  // namespace

TEST(DataDirs, BesideTheProgramInTheBuildTreeAreTheSourceDirectories) {
  CleanEnvironment clean;
  const std::string source = MRM_SOURCE_DIR;
  for (const char* kind : {"models", "scenarios", "scripts"}) {
    const fs::path dir = mrm::shipped_data_dir(kind);
    EXPECT_EQ(dir.parent_path().filename(), "mrm") << dir;
    EXPECT_EQ(dir.parent_path().parent_path().filename(), "share") << dir;
    EXPECT_TRUE(fs::equivalent(dir, fs::path(source) / kind)) << dir;
  }
  EXPECT_TRUE(fs::is_regular_file(fs::path(mrm::shipped_models_dir()) / "mrm3.yaml"));
}

TEST(DataDirs, TheKindsOwnVariableWinsOverMrmDataDir) {
  CleanEnvironment clean;
  ::setenv("MRM_DATA_DIR", "/opt/data", 1);
  EXPECT_EQ(mrm::shipped_data_dir("scenarios"), "/opt/data/scenarios");
  EXPECT_EQ(mrm::shipped_data_dir("models"), "/opt/data/models");
  ::setenv("MRM_MODELS_DIR", "/elsewhere/models", 1);
  EXPECT_EQ(mrm::shipped_data_dir("models"), "/elsewhere/models");
  EXPECT_EQ(mrm::shipped_data_dir("scripts"), "/opt/data/scripts");
}
