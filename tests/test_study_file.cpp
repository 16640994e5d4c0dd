// Study files are data: a study other than the paper's (here a 2-joint arm, two controllers, one
// published column) runs through the same code as `mrm-ftc reproduce` and writes its tables with
// one column per joint; a bad study fails before anything runs, naming file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "input_error_checks.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/study/study.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using mrm::test_support::replace;

namespace {

class TempDir : public mrm::test_support::TempDir {
 public:
  TempDir() : mrm::test_support::TempDir("mrm_study_file") {}
};

const std::string kTwoJoints =
    "name: arm2\n"
    "modules:\n"
    "  - name: j1\n"
    "    joint: { axis: [0, 0, 1], origin: [0, 0, 0] }\n"
    "    link: { mass: 1.6, com: [0, 0, 0.06], inertia: [0.0035, 0.0035, 0.0020, 0, 0, 0] }\n"
    "    motor: { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-0.5, 0.5] }\n"
    "  - name: j2\n"
    "    joint: { axis: [0, 1, 0], origin: [0, 0, 0.12] }\n"
    "    link: { mass: 1.2, com: [0.15, 0, 0], inertia: [0.0006, 0.0095, 0.0095, 0, 0, 0] }\n"
    "    motor: { rotor_inertia: 3.45e-5, gear_ratio: 101, torque_limits: [-0.5, 0.5] }\n";

std::string scenario(const std::string& extra) {
  return "robot: arm2.yaml\n"
         "simulation: { duration: 0.05 }\n"
         "reference: { q: [\"0.3*sin(2*t)\", \"0.2*sin(t)\"] }\n" +
         extra + "controller: { type: pid_smc }\n";
}

// Line numbers in the comments.
const std::string kStudy =
    "controllers:\n"                                                                               // 1
    "  - { type: nftsmc, title: NFTSMC }\n"                                                        // 2
    "  - { type: nn_itsmc, title: Ours }\n"                                                        // 3
    "tables:\n"                                                                                    // 4
    "  - { name: rmse, title: \"RMSE (rad)\" }\n"                                                  // 5
    "scenarios:\n"                                                                                 // 6
    "  - { name: calm, file: calm.yaml, title: calm, table: rmse, published: ref }\n"              // 7
    "  - { name: fault, file: sub/fault.yaml, title: a fault, table: rmse }\n"                     // 8
    "published:\n"                                                                                 // 9
    "  ref: { nftsmc: [0.001, 0.002] }\n"                                                          // 10
    "figures:\n"                                                                                   // 11
    "  - { name: errs, kind: errors, scenario: fault, title: errors }\n"                           // 12
    "  - { name: obs, kind: observer, scenario: calm, controller: nn_itsmc, title: observer }\n";  // 13

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A study directory: the study file, its two scenarios and the 2-joint robot.
std::string write_study(const TempDir& dir, const std::string& study) {
  dir.write("arm2.yaml", kTwoJoints);
  dir.write("sub/arm2.yaml", kTwoJoints);
  dir.write("calm.yaml", scenario(""));
  dir.write("sub/fault.yaml",
            scenario("faults: [{ type: loss_of_effectiveness, joint: 2, at: 0.02, fraction: 0.5 }]\n"));
  dir.write("three.yaml", "robot: mrm3\nsimulation: { duration: 0.05 }\ncontroller: { type: pid_smc }\n");
  return dir.write("study.yaml", study);
}

void expect_bad(const std::string& study, int line, const std::string& key, const std::string& word) {
  TempDir dir;
  const std::string p = write_study(dir, study);
  try {
    (void)mrm::load_study_file(p);
    ADD_FAILURE() << "no InputError for:\n" << study;
  } catch (const mrm::InputError& e) {
    mrm::test_support::expect_input_error(e, p, line, key, word);
  }
}

}  // namespace

TEST(StudyFile, ATwoJointStudyRunsAndTablesEveryJoint) {
  TempDir dir;
  const mrm::Study study = mrm::load_study_file(write_study(dir, kStudy));
  ASSERT_EQ(study.scenarios.size(), 2u);
  EXPECT_EQ(study.scenarios[1].scenario.faults.size(), 1u);
  const fs::path out = dir.path() / "out";
  std::string staged;
  const mrm::StudyResult result =
      mrm::run_study(study, out.string(), 2, [&](const std::string& staging, const std::vector<mrm::StudyRun>& r) {
        staged = staging;
        return r.size() == 4 && !fs::exists(out);  // nothing appears in DIR before the commit
      });
  EXPECT_TRUE(result.finished);
  EXPECT_NE(staged, out.string());
  const std::vector<mrm::StudyRun>& runs = result.runs;
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[1].scenario, "calm");
  EXPECT_EQ(runs[1].controller, "nn_itsmc");
  EXPECT_EQ(runs[1].summary.joints.size(), 2u);
  for (const char* sc : {"calm", "fault"})
    for (const char* ctl : {"nftsmc", "nn_itsmc"}) {
      EXPECT_TRUE(fs::exists(out / sc / ctl / "trajectory.csv")) << sc << ctl;
      EXPECT_TRUE(fs::exists(out / sc / ctl / "summary.json")) << sc << ctl;
    }

  std::istringstream csv(read(out / "rmse.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "scenario,controller,joint,rmse,paper_rmse");
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("calm,nftsmc,1,", 0), 0u) << line;
  EXPECT_EQ(line.substr(line.size() - 6), ",0.001") << line;
  int rows = 1, published = 1;
  while (std::getline(csv, line)) {
    ++rows;
    if (line.back() != ',') ++published;
  }
  EXPECT_EQ(rows, 8);       // 2 scenarios x 2 controllers x 2 joints
  EXPECT_EQ(published, 2);  // calm with nftsmc, joints 1 and 2

  const std::string md = read(out / "rmse.md");
  EXPECT_NE(md.find("# RMSE (rad)\n"), std::string::npos) << md;
  EXPECT_NE(md.find("## a fault (`sub/fault.yaml`)\n\n| controller | joint 1 | joint 2 |\n|---|---|---|\n| NFTSMC |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| Ours |"), std::string::npos) << md;
  EXPECT_EQ(md.find("joint 3"), std::string::npos) << md;

  const nlohmann::json manifest = nlohmann::json::parse(read(out / "manifest.json"));
  EXPECT_EQ(manifest["dof"], 2);
  EXPECT_EQ(manifest["rated_limits_Nm"].size(), 2u);
  EXPECT_EQ(manifest["controllers"], (nlohmann::json{"nftsmc", "nn_itsmc"}));
  EXPECT_EQ(manifest["scenarios"][1]["fault_times"], (nlohmann::json{0.02}));
  // What each fault does, for the figures' labels: joint numbered from 1, as in the file.
  EXPECT_EQ(manifest["scenarios"][0]["faults"], nlohmann::json::array());
  EXPECT_EQ(manifest["scenarios"][1]["faults"],
            nlohmann::json::parse(R"([{"type": "loss_of_effectiveness", "joint": 2, "at": 0.02, "fraction": 0.5}])"));
  ASSERT_EQ(study.figures.size(), 2u);
  EXPECT_EQ(study.figures[0].kind, "errors");
  EXPECT_EQ(study.figures[1].controller, "nn_itsmc");
}

TEST(StudyFile, BadStudiesFailBeforeAnythingRuns) {
  expect_bad(replace(kStudy, "type: nn_itsmc", "type: nn_itsmcc"), 3, "controllers[1].type", "did you mean");
  expect_bad(replace(kStudy, "nftsmc: [0.001, 0.002]", "nftsmc: [0.001]"), 7, "scenarios[0].published",
             "one value per joint");
  expect_bad(replace(kStudy, "published: ref", "published: paper"), 7, "scenarios[0].published", "a column");
  expect_bad(replace(kStudy, "table: rmse }", "table: rmsee }"), 8, "scenarios[1].table", "did you mean");
  expect_bad(replace(kStudy, "sub/fault.yaml", "three.yaml"), 8, "scenarios[1].file", "like the study's first");
  expect_bad(replace(kStudy, "name: fault,", "name: calm,"), 8, "scenarios[1].name", "not used before");
  expect_bad(replace(kStudy, ", controller: nn_itsmc", ""), 13, "figures[1].controller", "missing");
  expect_bad(replace(kStudy, "scenario: fault, title", "scenario: fault, controller: nftsmc, title"), 12,
             "figures[0].controller", "errors figure");
  expect_bad(replace(kStudy, "kind: errors", "kind: error"), 12, "figures[0].kind", "did you mean");
}

// Controller entries: a plain type (its defaults) or a block {type, preset, gains, options} with
// a name (its runs' directory, its name in the CSV and the manifest) and a title (its row).
TEST(StudyFile, ControllerEntriesAreTypesOrNamedBlocks) {
  const std::string entries =
      "controllers:\n"                                                                            // 1
      "  - nftsmc\n"                                                                              // 2
      "  - { type: nftsmc, name: nftsmc_k150, title: \"NFTSMC, k = 150\", gains: { k: 150 } }\n"  // 3
      "  - { type: nn_itsmc, preset: paper, name: ours.paper, title: Ours }\n";                   // 4
  const std::string text = replace(kStudy, kStudy.substr(0, kStudy.find("tables:")), entries);
  TempDir dir;
  const mrm::Study study =
      mrm::load_study_file(write_study(dir, replace(text, "controller: nn_itsmc", "controller: ours.paper")));
  ASSERT_EQ(study.controllers.size(), 3u);
  EXPECT_EQ(study.controllers[0].name, "nftsmc");
  EXPECT_EQ(study.controllers[0].title, "nftsmc");
  EXPECT_EQ(study.controllers[0].spec.preset, "default");
  EXPECT_EQ(study.controllers[1].spec.type, "nftsmc");
  ASSERT_EQ(study.controllers[1].spec.gains.size(), 1u);
  EXPECT_EQ(study.controllers[1].spec.gains[0].where.key, "controllers[1].gains.k");
  EXPECT_EQ(study.controllers[1].spec.where.key, "controllers[1].type");
  EXPECT_EQ(study.controllers[2].spec.preset, "paper");
  EXPECT_EQ(study.figures[1].controller, "ours.paper");

  const fs::path out = dir.path() / "out";
  const mrm::StudyResult result = mrm::run_study(study, out.string(), 2);
  ASSERT_EQ(result.runs.size(), 6u);
  EXPECT_EQ(result.runs[1].controller, "nftsmc_k150");
  for (const char* ctl : {"nftsmc", "nftsmc_k150", "ours.paper"})
    EXPECT_TRUE(fs::exists(out / "calm" / ctl / "summary.json")) << ctl;
  // The entry's gain reached its runs: k = 150 tracks differently from the default k.
  EXPECT_NE(result.runs[0].summary.joints[0].rmse, result.runs[1].summary.joints[0].rmse);
  const std::string csv = read(out / "rmse.csv");
  // Both nftsmc entries are compared with the published nftsmc values.
  EXPECT_NE(csv.find("calm,nftsmc,1,"), std::string::npos) << csv;
  const std::size_t row = csv.find("calm,nftsmc_k150,2,");
  ASSERT_NE(row, std::string::npos) << csv;
  const std::string line = csv.substr(row, csv.find('\n', row) - row);
  EXPECT_EQ(line.substr(line.size() - 6), ",0.002") << line;
  const std::string md = read(out / "rmse.md");
  EXPECT_NE(md.find("| NFTSMC, k = 150 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Ours |"), std::string::npos) << md;
  const nlohmann::json manifest = nlohmann::json::parse(read(out / "manifest.json"));
  EXPECT_EQ(manifest["controllers"], (nlohmann::json{"nftsmc", "nftsmc_k150", "ours.paper"}));

  const std::string bad = replace(text, "controller: nn_itsmc", "controller: ours.paper");
  expect_bad(replace(bad, "name: nftsmc_k150", "name: nftsmc"), 3, "controllers[1].name", "not used before");
  expect_bad(replace(bad, "  - nftsmc\n", "  - nftsmc\n  - nftsmc\n"), 3, "controllers[1]", "not used before");
  expect_bad(replace(bad, "preset: paper", "preset: literal"), 4, "controllers[2].preset", "one of: default, paper");
  expect_bad(replace(bad, "name: ours.paper", "name: ../ours"), 4, "controllers[2].name", "directory name");
  expect_bad(replace(bad, "gains: { k: 150 }", "gain: { k: 150 }"), 3, "controllers[1].gain", "did you mean \"gains\"");
  expect_bad(replace(bad, "  - nftsmc\n", "  - nftsmcc\n"), 2, "controllers[0]", "did you mean");
  expect_bad(replace(bad, "controller: ours.paper", "controller: nn_itsmc"), 14, "figures[1].controller", "one of");
}
