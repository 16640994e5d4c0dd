// Equal-budget tuning (mrm/tuning/tuning.hpp, `mrm-ftc tune`): the fast case of tests/fixtures/tuning/
// (2 controllers, 2 training episodes of 0.3 s, 16 evaluations each, 4 held-out episodes).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "input_error_checks.hpp"
#include "mrm/campaign/campaign.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/core/number_text.hpp"
#include "mrm/io/scenario_file.hpp"
#include "mrm/multibody/batched_dynamics.hpp"
#include "mrm/simulation/lockstep.hpp"
#include "mrm/tuning/job.hpp"
#include "mrm/tuning/tuning.hpp"
#include "temp_dir.hpp"

using namespace mrm;
using mrm::test_support::expect_input_error;
using mrm::test_support::read_file;
using mrm::test_support::replace;
using mrm::test_support::TempDir;
namespace fs = std::filesystem;

namespace {

const std::string kDir = MRM_FIXTURES_DIR + "/tuning";

// The fixture's files copied into dir (the base's robot path made absolute), tune.yaml as `tune`.
void write_case(const TempDir& dir, const std::string& tune, const std::string& train = read_file(kDir + "/train.yaml"),
                const std::string& held = read_file(kDir + "/held.yaml")) {
  dir.write("base.yaml", replace(read_file(kDir + "/base.yaml"), "../../../models/", MRM_SOURCE_DIR + "/models/"));
  dir.write("train.yaml", train);
  dir.write("held.yaml", held);
  dir.write("tune.yaml", tune);
}

// Every regular file under root (relative path -> bytes).
std::map<std::string, std::string> files_under(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = read_file(e.path());
  return out;
}

// The names of the files that differ between a and b, or that only one has.
std::vector<std::string> differing(const std::map<std::string, std::string>& a,
                                   const std::map<std::string, std::string>& b) {
  std::vector<std::string> out;
  for (const auto& [name, bytes] : a)
    if (!b.count(name) || b.at(name) != bytes) out.push_back(name);
  for (const auto& [name, bytes] : b)
    if (!a.count(name)) out.push_back(name);
  return out;
}

int run_cli(const std::string& args, const fs::path& dir) {
  const std::string cmd = "'" + MRM_CLI + "' tune " + args + " > '" + (dir / "stdout.txt").string() + "' 2> '" +
                          (dir / "stderr.txt").string() + "'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(Tuning, TheFixtureLoads) {
  const TuningSpec s = load_tuning_file(kDir + "/tune.yaml");
  ASSERT_EQ(s.controllers.size(), 2u);
  EXPECT_EQ(s.controllers[0].name, "pid_smc");
  EXPECT_EQ(s.controllers[1].name, "nftsmc_fast");
  EXPECT_EQ(s.budget, 16);
  EXPECT_EQ(s.generations(), 1);
  EXPECT_EQ(s.training_episodes(), 2);
  EXPECT_EQ(s.dof, 3);
  ASSERT_EQ(s.held_out.size(), 1u);
  EXPECT_EQ(s.held_out[0].name, "loss_of_effectiveness");
}

TEST(Tuning, LogAndLinearRangesMapTheUnitInterval) {
  TuningController c;
  c.tuned = {{"a", 10.0, 1000.0, TuningScale::log, {}}, {"b", -1.0, 3.0, TuningScale::linear, {}}};
  const auto mid = gains_of(c, {0.5, 0.5});
  EXPECT_NEAR(mid[0], 100.0, 1e-12);
  EXPECT_DOUBLE_EQ(mid[1], 1.0);
  EXPECT_EQ(gains_of(c, {0.0, 1.0}), (std::vector<double>{10.0, 3.0}));
  EXPECT_EQ(gains_of(c, {1.0, 0.0}), (std::vector<double>{1000.0, -1.0}));
}

// Episode metrics built by hand (one joint).
EpisodeMetrics one_joint(double rmse, double total_variation, bool diverged, double diverged_at) {
  EpisodeMetrics m;
  m.joints.assign(1, JointStats{});
  m.joints[0].rmse = rmse;
  m.joints[0].u_total_variation = total_variation;
  m.rmse_total = rmse;
  m.diverged = diverged;
  m.diverged_at = diverged_at;
  m.diverged_cause = diverged ? DivergenceCause::speed_limit : DivergenceCause::none;
  return m;
}

TEST(Tuning, ADivergedEpisodeCostsMoreThanAnyFinishedOne) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  TuningObjective o;
  const EpisodeMetrics good = one_joint(0.01, 2000.0, false, nan);
  EXPECT_DOUBLE_EQ(episode_cost_single(good, 2.0, o), 0.01 + 1e-6 * 1000.0);  // TV per second
  const EpisodeMetrics awful = one_joint(1e9, 1e12, false, nan);
  EXPECT_EQ(episode_cost_single(awful, 2.0, o), o.rmse_cap);  // capped
  // Diverged at the very end with a tiny error up to then: still 1.5 times the cap.
  const EpisodeMetrics late = one_joint(1e-9, 0.0, true, 2.0);
  EXPECT_EQ(episode_cost_single(late, 2.0, o), 1.5 * o.rmse_cap);
  const EpisodeMetrics early = one_joint(1e-9, 0.0, true, 0.0);
  EXPECT_EQ(episode_cost_single(early, 2.0, o), 2.0 * o.rmse_cap);
  const auto p = episode_cost_pareto(late, 2.0, o);
  EXPECT_EQ(p[0], 1.5 * o.rmse_cap);
  EXPECT_EQ(p[1], 1.5 * o.tv_cap);
  const auto q = episode_cost_pareto(good, 2.0, o);
  EXPECT_EQ(q[0], 0.01);
  EXPECT_EQ(q[1], 1000.0);
}

// tuned.yaml pasted into the base scenario in place of its controller block gives, on the
// training episodes, exactly the objective the tuner recorded for its best evaluation.
TEST(Tuning, TunedYamlIsAControllerBlockAScenarioUsesAsItIs) {
  const TuningSpec spec = load_tuning_file(kDir + "/tune.yaml");
  const TuningResult result = run_tuning(spec, 2, 1);
  for (std::size_t c = 0; c < spec.controllers.size(); ++c) {
    const ControllerTuning& t = result.controllers[c];
    ASSERT_EQ(t.history.size(), 16u);
    TempDir dir("tuning_yaml");
    std::string base = replace(read_file(kDir + "/base.yaml"), "../../../models/", MRM_SOURCE_DIR + "/models/");
    base = replace(base, "controller: { type: nn_itsmc }\n", "");
    dir.write("base.yaml", base + tuned_yaml(spec, result, c));
    dir.write("train.yaml", replace(read_file(kDir + "/train.yaml"), "controllers: [pid_smc]",
                                    "controllers: [" + spec.controllers[c].spec.type + "]"));
    const CampaignSpec campaign = load_campaign_file((dir.path() / "train.yaml").string());
    const CampaignResult rows = run_campaign(campaign, CampaignOptions{});
    double objective = 0.0;
    for (const auto& row : rows.rows) objective += episode_cost_single(row.metrics, 0.3, spec.objective);
    EXPECT_EQ(objective, t.history[t.best].objectives[0]) << spec.controllers[c].name;
    for (const auto& ev : t.history) EXPECT_GE(ev.objectives[0], objective);
  }
}

// The outputs are the same bytes for 1 and 2 workers; another seed gives another history.
TEST(TuningCli, SameBytesForOneOrTwoWorkersAndTheSeedMatters) {
  TempDir dir("tuning_cli");
  write_case(dir, read_file(kDir + "/tune.yaml"));
  const std::string tune = (dir.path() / "tune.yaml").string();
  ASSERT_EQ(run_cli("'" + tune + "' --out '" + (dir.path() / "w1").string() + "' --workers 1 --no-figures", dir.path()),
            0)
      << read_file(dir.path() / "stderr.txt");
  ASSERT_EQ(run_cli("'" + tune + "' --out '" + (dir.path() / "w2").string() + "' --workers 2 --no-figures", dir.path()),
            0)
      << read_file(dir.path() / "stderr.txt");
  const auto a = files_under(dir.path() / "w1"), b = files_under(dir.path() / "w2");
  for (const char* f : {"history.csv", "tuning.json", "pid_smc/tuned.yaml", "nftsmc_fast/tuned.yaml",
                        "held_out/loss_of_effectiveness/episodes.csv", "held_out/loss_of_effectiveness/summary.json"})
    EXPECT_TRUE(a.count(f)) << f;
  EXPECT_EQ(a, b);
  EXPECT_EQ(std::count(a.at("history.csv").begin(), a.at("history.csv").end(), '\n'), 1 + 2 * 16);
  // The held-out table has the file's controller and each tuned one.
  EXPECT_NE(a.at("held_out/loss_of_effectiveness/episodes.csv").find("\n0,nftsmc_fast_tuned,"), std::string::npos);

  write_case(dir, replace(read_file(kDir + "/tune.yaml"), "seed: 3", "seed: 4"));
  ASSERT_EQ(run_cli("'" + tune + "' --out '" + (dir.path() / "s4").string() + "' --workers 2 --no-figures", dir.path()),
            0);
  const auto c = files_under(dir.path() / "s4");
  EXPECT_NE(c.at("history.csv"), a.at("history.csv"));
}

// Lockstep (docs/performance.md, "Episodes in lockstep"): every file run_tuning_job writes (the
// history, tuning.json, tuned.yaml, front.csv, the held-out tables) is the same bytes with the
// (candidate, episode) runs in lockstep batches as one at a time, for CMA-ES (one candidate per
// call but a whole first population) and NSGA-II (whole generations through the batch
// evaluator), on 1 and 2 workers; a deliberate lane mix-up in the batches changes them.
TEST(Tuning, LanesGiveTheSameFilesAndALaneMixUpIsSeen) {
  const std::string nsga2 =
      replace(read_file(kDir + "/tune.yaml"), "algorithm: { name: cmaes, population: 8 }",
              "objective: { form: pareto }\nalgorithm: { name: nsga2, population: 8 }\nheld_out_front: 2");
  for (const std::string& tune : {read_file(kDir + "/tune.yaml"), nsga2}) {
    TempDir dir("tuning_lanes");
    write_case(dir, tune);
    auto run = [&](const std::string& name, int workers, int lanes) {
      TuningJob job{(dir.path() / "tune.yaml").string(), (dir.path() / name).string(), workers, false};
      job.lanes = lanes;
      (void)run_tuning_job(job);
      return files_under(dir.path() / name);
    };
    const auto one = run("lanes1", 2, 1);
    EXPECT_TRUE(one.count("history.csv") && one.count("tuning.json") && one.count("pid_smc/tuned.yaml"));
    EXPECT_TRUE(one.count("held_out/loss_of_effectiveness/episodes.csv"));
    for (const auto& [workers, lanes] : std::vector<std::pair<int, int>>{{1, lane_width()}, {2, 3}, {2, lane_width()}})
      EXPECT_EQ(run("w" + std::to_string(workers) + "l" + std::to_string(lanes), workers, lanes), one)
          << workers << " workers, " << lanes << " lanes";
    mix_up_lanes_in_run_all_for_tests(0, 1);
    const auto mixed = run("mixed", 2, lane_width());
    mix_up_lanes_in_run_all_for_tests(-1, -1);
    EXPECT_NE(mixed.at("history.csv"), one.at("history.csv"));
    EXPECT_NE(mixed.at("held_out/loss_of_effectiveness/episodes.csv"),
              one.at("held_out/loss_of_effectiveness/episodes.csv"));
  }
  const TuningSpec spec = load_tuning_file(kDir + "/tune.yaml");
  EXPECT_THROW(run_tuning(spec, 1, 0), std::invalid_argument);
  EXPECT_THROW(run_tuning(spec, 1, kMaxLanes + 1), std::invalid_argument);
}

// CMA-ES a generation at a time (src/tuning/optimizer.cpp: a scout names a generation's
// candidates, they run together, the algorithm is answered from their results): every file is
// the bytes of pagmo's own loop over all generations, one candidate a call, for several
// generations (budget 48 of population 8, and 30 of 5: 5 each), on 1 lane and in lockstep; and with population 5 and
// 3 gains (15 normal draws a generation, odd: pagmo's normal distribution would keep one over
// from a generation to the next, so that controller runs in one evolve()) beside 2 gains (even:
// a generation at a time). Every candidate the algorithm asked for was one the scout had named.
// A generation evaluated together is counted: 2 controllers x 5, then 1 x 5 (the odd one alone).
TEST(Tuning, CmaesGenerationsTogetherGiveTheSameFiles) {
  const std::string base = read_file(kDir + "/tune.yaml");
  const std::string five =
      replace(replace(replace(base, "budget: 16", "budget: 30"), "population: 8", "population: 5"),
              "      kp: { range: [10, 1000], scale: log }\n",
              "      kp: { range: [10, 1000], scale: log }\n      ki: { range: [1, 1000], scale: log }\n");
  ASSERT_NE(five.find("ki: {"), std::string::npos);
  const std::vector<std::pair<std::string, long>> cases{{replace(base, "budget: 16", "budget: 48"), 10}, {five, 5}};
  for (const auto& [tune, together] : cases) {
    TempDir dir("tuning_generations");
    write_case(dir, tune);
    auto run = [&](const std::string& name, int lanes, bool split) {
      cmaes_whole_generations_for_tests(split);
      TuningJob job{(dir.path() / "tune.yaml").string(), (dir.path() / name).string(), 2, false};
      job.lanes = lanes;
      (void)run_tuning_job(job);
      cmaes_whole_generations_for_tests(true);
      return files_under(dir.path() / name);
    };
    const auto reference = run("pagmo", 1, false);
    ASSERT_TRUE(reference.count("history.csv"));
    const CmaesGenerationCounts before = cmaes_generation_counts_for_tests();
    const std::vector<std::string> none;
    EXPECT_EQ(differing(run("generations1", 1, true), reference), none);
    EXPECT_EQ(differing(run("generations", lane_width(), true), reference), none);
    const CmaesGenerationCounts after = cmaes_generation_counts_for_tests();
    EXPECT_EQ(after.together - before.together, 2 * together);
    EXPECT_EQ(after.answered_late, before.answered_late);
  }
}

// --lanes: the default (the dispatched width) and --lanes 1 write the same bytes; the first line
// says the batches; a bad count is one message, exit 2, no DIR.
TEST(TuningCli, LanesDefaultAndOneWriteTheSameBytes) {
  TempDir dir("tuning_cli_lanes");
  write_case(dir, read_file(kDir + "/tune.yaml"));
  const std::string tune = "'" + (dir.path() / "tune.yaml").string() + "' --no-figures --workers 2 --out '";
  ASSERT_EQ(run_cli(tune + (dir.path() / "l1").string() + "' --lanes 1", dir.path()), 0)
      << read_file(dir.path() / "stderr.txt");
  EXPECT_EQ(read_file(dir.path() / "stdout.txt").find("lockstep"), std::string::npos);
  ASSERT_EQ(run_cli(tune + (dir.path() / "ld").string() + "'", dir.path()), 0) << read_file(dir.path() / "stderr.txt");
  EXPECT_NE(read_file(dir.path() / "stdout.txt").find(", in lockstep batches of up to " + std::to_string(lane_width())),
            std::string::npos)
      << read_file(dir.path() / "stdout.txt");
  EXPECT_EQ(files_under(dir.path() / "l1"), files_under(dir.path() / "ld"));
  for (const char* bad : {"0", "257", "2.5", "x"}) {
    EXPECT_EQ(run_cli(tune + (dir.path() / "bad").string() + "' --lanes " + bad, dir.path()), 2) << bad;
    EXPECT_EQ(read_file(dir.path() / "stderr.txt"),
              std::string("mrm-ftc tune: --lanes: a whole number of episodes per batch from 1 to 256; got \"") + bad +
                  "\" (see mrm-ftc tune --help)\n");
    EXPECT_FALSE(fs::exists(dir.path() / "bad"));
  }
}

TEST(TuningCli, TheTwoObjectiveFormWritesFronts) {
  TempDir dir("tuning_pareto");
  std::string t = replace(read_file(kDir + "/tune.yaml"), "algorithm: { name: cmaes, population: 8 }",
                          "objective: { form: pareto }\nalgorithm: { name: nsga2, population: 8 }");
  write_case(dir, replace(t, "held_out: { loss_of_effectiveness: held.yaml }\n", ""));
  ASSERT_EQ(run_cli("'" + (dir.path() / "tune.yaml").string() + "' --out '" + (dir.path() / "out").string() +
                        "' --workers 2 --no-figures",
                    dir.path()),
            0)
      << read_file(dir.path() / "stderr.txt");
  const auto out = files_under(dir.path() / "out");
  EXPECT_EQ(out.at("history.csv").substr(0, 45), "controller,evaluation,objective,objective2,kp");
  const std::string& front = out.at("pid_smc/front.csv");
  EXPECT_EQ(front.rfind("evaluation,rmse,total_variation,kp,k_switch\n", 0), 0u) << front;
  EXPECT_GE(std::count(front.begin(), front.end(), '\n'), 2);
}

// held_out_front: n points spread along the front by row, both ends included.
TEST(Tuning, HeldOutFrontRowsSpreadAlongTheFront) {
  TuningSpec spec;
  spec.controllers.resize(1);
  TuningResult result;
  result.controllers.resize(1);
  auto rows = [&](std::size_t front, long n) {
    spec.held_out_front = n;
    result.controllers[0].front.assign(front, 0);
    return held_out_front_rows(spec, result, 0);
  };
  EXPECT_EQ(rows(10, 4), (std::vector<std::size_t>{0, 3, 6, 9}));
  EXPECT_EQ(rows(10, 3), (std::vector<std::size_t>{0, 5, 9}));  // 4.5 rounds up
  EXPECT_EQ(rows(5, 8), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(rows(7, 7), (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(rows(7, 1), (std::vector<std::size_t>{0}));
  EXPECT_EQ(rows(7, 0), (std::vector<std::size_t>{}));
  EXPECT_EQ(rows(0, 4), (std::vector<std::size_t>{}));
}

// Two objectives with held_out_front: each selected front point runs on the held-out episodes as
// NAME_fR, and its rows are those of a scenario run with front.csv's gains for that row.
TEST(TuningCli, FrontPointsRunOnTheHeldOutEpisodes) {
  TempDir dir("tuning_front_held_out");
  std::string t = replace(read_file(kDir + "/tune.yaml"), "algorithm: { name: cmaes, population: 8 }",
                          "objective: { form: pareto }\nalgorithm: { name: nsga2, population: 8 }\nheld_out_front: 2");
  write_case(dir, t);
  ASSERT_EQ(run_cli("'" + (dir.path() / "tune.yaml").string() + "' --out '" + (dir.path() / "out").string() +
                        "' --workers 2 --no-figures",
                    dir.path()),
            0)
      << read_file(dir.path() / "stderr.txt");
  const auto out = files_under(dir.path() / "out");
  const std::string& csv = out.at("held_out_front/loss_of_effectiveness/episodes.csv");
  const TuningSpec spec = load_tuning_file((dir.path() / "tune.yaml").string());
  for (const std::string name : {"pid_smc", "nftsmc_fast"}) {
    SCOPED_TRACE(name);
    // front.csv's last row: the other end of the front (the first row is the least RMSE).
    const std::string& front = out.at(name + "/front.csv");
    const long points = std::count(front.begin(), front.end(), '\n') - 1;
    ASSERT_GE(points, 1);
    EXPECT_NE(csv.find("," + name + "_f1,"), std::string::npos) << csv.substr(0, 400);
    EXPECT_NE(csv.find("," + name + "_f" + std::to_string(points) + ","), std::string::npos);
    if (points > 2) {
      EXPECT_EQ(csv.find("," + name + "_f2,"), std::string::npos);
    }
  }
  // Rerun held-out episode 0 with pid_smc's first and last front rows' gains: the same rmse_total text.
  const std::string& front = out.at("pid_smc/front.csv");
  std::vector<std::string> lines;
  for (std::size_t a = front.find('\n') + 1, b; a < front.size(); a = b + 1) {
    b = front.find('\n', a);
    lines.push_back(front.substr(a, b - a));
  }
  for (const std::size_t row : {std::size_t{1}, lines.size()}) {
    SCOPED_TRACE("pid_smc_f" + std::to_string(row));
    std::vector<double> cells;
    const std::string& text = lines[row - 1];
    for (std::size_t a = 0, b; a <= text.size(); a = b + 1) {
      b = text.find(',', a);
      if (b == std::string::npos) b = text.size();
      cells.push_back(std::stod(text.substr(a, b - a)));
    }
    ASSERT_EQ(cells.size(), 5u);  // evaluation, rmse, total_variation, kp, k_switch
    Scenario sc = episode_scenario(spec.held_out[0].spec, 0, 0);
    sc.controller = spec_with(spec.controllers[0], {cells[3], cells[4]});
    const EpisodeMetrics m = run_metrics(sc);
    const std::string key = "\n0,pid_smc_f" + std::to_string(row) + ",";
    const std::size_t at = csv.find(key);
    ASSERT_NE(at, std::string::npos);
    const std::string line = csv.substr(at + 1, csv.find('\n', at + 1) - at - 1);
    EXPECT_NE(line.find("," + fmt_number(m.rmse_total) + ","), std::string::npos) << line;
  }
}

// Bad tuning files: one line FILE:LINE: KEY: EXPECTED, exit 2, no DIR.
TEST(TuningFile, BadFilesAreOneMessageAtTheirLine) {
  struct Case {
    std::string file, from, to;
    int line;
    std::string key, word;
  };
  const std::string tune = read_file(kDir + "/tune.yaml");
  const std::vector<Case> cases{
      {"tune.yaml", "budget: 16", "budget: 17", 5, "budget", "multiple of the population"},
      {"tune.yaml", "budget: 16", "budget: 8", 5, "budget", "at least 2 populations"},
      {"tune.yaml", "budget: 16", "budgett: 16", 5, "budgett", "did you mean"},
      // issue 18, class 6: a fixed limit (2^31 allocated and ran for hours)
      {"tune.yaml", "budget: 16", "budget: 2147483648", 5, "budget", "from 1 to 100000"},
      {"tune.yaml", "range: [10, 1000], scale: log", "range: [0, 1000], scale: log", 11, "controllers[0].tune.kp.range",
       "0 < lo"},
      {"tune.yaml", "range: [10, 1000], scale: log", "range: [1000, 10], scale: linear", 11,
       "controllers[0].tune.kp.range", "lo < hi"},
      {"tune.yaml", "kp: { range", "kpp: { range", 11, "controllers[0].tune.kpp", "kp"},
      {"tune.yaml", "k: { range", "lambda: { range", 17, "controllers[1].tune.lambda", "not also fixed"},
      {"tune.yaml", "name: cmaes, population: 8", "name: nsga2, population: 8", 7, "algorithm.name",
       "single objective"},
      {"tune.yaml", "name: cmaes, population: 8", "name: cmaes, population: 4", 7, "algorithm.population",
       "at least 5"},
      {"tune.yaml", "name: nftsmc_fast", "name: pid_smc", 13, "controllers[1]", "not used before"},
      {"held.yaml", "seed: 6", "seed: 5", 4, "held_out.loss_of_effectiveness", "another seed"},
      {"tune.yaml", "budget: 16", "held_out_front: 4\nbudget: 16", 5, "held_out_front", "objective.form: pareto"},
      {"held.yaml", "uniform: [0.0, 0.6]", "uniform: [0.0, 0.5]", 4, "held_out.loss_of_effectiveness", "the same"},
      {"train.yaml", "parameters.A:", "controller.gains.kp:", 9, "controller.gains.kp", "outside controller"},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.file + ": " + k.to);
    TempDir dir("tuning_bad");
    const std::string train = read_file(kDir + "/train.yaml"), held = read_file(kDir + "/held.yaml");
    write_case(dir, k.file == "tune.yaml" ? replace(tune, k.from, k.to) : tune,
               k.file == "train.yaml" ? replace(train, k.from, k.to) : train,
               k.file == "held.yaml" ? replace(held, k.from, k.to) : held);
    const std::string tune_path = (dir.path() / "tune.yaml").string();
    const std::string blamed = (dir.path() / (k.key.rfind("held_out", 0) == 0 ? "tune.yaml" : k.file)).string();
    try {
      load_tuning_file(tune_path);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      expect_input_error(e, blamed, k.line, k.key, k.word);
    }
    EXPECT_EQ(run_cli("'" + tune_path + "' --out '" + (dir.path() / "out").string() + "'", dir.path()), 2);
    const std::string err = read_file(dir.path() / "stderr.txt");
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(fs::exists(dir.path() / "out"));
  }
}
