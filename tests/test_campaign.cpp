// Campaigns: parsing, draws, the runner and the command line's guarantees (docs/campaigns.md).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "mrm/campaign/campaign.hpp"
#include "mrm/campaign/statistics.hpp"
#include "mrm/core/input_error.hpp"
#include "mrm/io/scenario_file.hpp"
#include "temp_dir.hpp"

using namespace mrm;
using test_support::read_file;
using test_support::replaced;
using test_support::TempDir;
namespace fs = std::filesystem;

namespace {

// The acceptance base scenario, shortened to `duration` s, written into dir as base.yaml.
std::string short_base(const TempDir& dir, const std::string& duration = "0.2") {
  return dir.write_short_campaign_base(duration);
}

// A Monte Carlo campaign on the short base: every distribution kind.
std::string monte_carlo(const TempDir& dir, int episodes, const std::string& extra = "") {
  short_base(dir);
  return dir.write("campaign.yaml",
                   "base: base.yaml\n"
                   "controllers: [nn_itsmc, pid_smc]\n"
                   "episodes: " +
                       std::to_string(episodes) +
                       "\n"
                       "seed: 2026\n"
                       "vary:\n"
                       "  faults[0].joint: { choice: [1, 2, 3] }\n"
                       "  faults[0].at: { uniform: [0.05, 0.15] }\n"
                       "  faults[0].fraction: { normal: [0.3, 0.2, 0.0, 0.6] }\n"
                       "  parameters.A: { uniform: [0.1, 0.4] }\n"
                       "  robot.modules[2].link.mass: { uniform: [0.6, 1.2] }\n"
                       "  sensors.noise.q: { log_uniform: [1.0e-6, 1.0e-4] }\n" +
                       extra);
}

std::string message_of(const std::string& file) {
  try {
    load_campaign_file(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Campaign, AcceptanceFixturesParse) {
  const CampaignSpec mc = load_campaign_file(MRM_FIXTURES_DIR + "/campaigns/fault_robustness.yaml");
  EXPECT_EQ(mc.episode_count(), 40);
  EXPECT_EQ(mc.controller_names(), (std::vector<std::string>{"nn_itsmc", "pid_smc", "nftsmc"}));
  EXPECT_EQ(mc.parameter_columns(),
            (std::vector<std::string>{"faults[0].joint", "faults[0].at", "faults[0].fraction", "parameters.A",
                                      "robot.modules[2].link.mass", "sensors.noise.q"}));
  const CampaignSpec grid = load_campaign_file(MRM_FIXTURES_DIR + "/campaigns/gain_grid.yaml");
  EXPECT_EQ(grid.episode_count(), 6);
  // Cartesian product, the last path fastest.
  EXPECT_EQ(episode_values(grid, 0), (std::vector<std::string>{"20", "0.0"}));
  EXPECT_EQ(episode_values(grid, 1), (std::vector<std::string>{"20", "0.3"}));
  EXPECT_EQ(episode_values(grid, 5), (std::vector<std::string>{"500", "0.3"}));
  // Every drawn scenario of both fixtures loads and builds.
  EXPECT_EQ(validate_campaign(mc, 2), 3);
  EXPECT_EQ(validate_campaign(grid, 2), 3);
}

TEST(Campaign, DrawsArePinnedAndDependOnSeedAndEpisodeOnly) {
  TempDir dir("campaign");
  const CampaignSpec a = load_campaign_file(monte_carlo(dir, 10));
  const CampaignSpec b = load_campaign_file(monte_carlo(dir, 1000));
  for (long e : {0L, 3L, 9L}) EXPECT_EQ(episode_values(a, e), episode_values(b, e));
  // The exact values: SplitMix64 + std::mt19937_64 (specified by the standard) and this
  // library's transforms. Any change of algorithm (e.g. std::uniform_real_distribution, which
  // differs between standard libraries) changes them. Checked against an independent Python
  // implementation of SplitMix64, mt19937_64 and the transforms (statistics.NormalDist.inv_cdf).
  EXPECT_EQ(episode_values(a, 0),
            (std::vector<std::string>{"1", "0.11625943006561981", "0.13696389540199716", "0.319850211429097",
                                      "0.9680341447577179", "2.982716416556748e-05"}));
  for (long e = 0; e < 1000; ++e) {
    const auto v = episode_values(b, e);
    const double at = std::stod(v[1]), frac = std::stod(v[2]), noise = std::stod(v[5]);
    ASSERT_TRUE(v[0] == "1" || v[0] == "2" || v[0] == "3");
    ASSERT_TRUE(at >= 0.05 && at <= 0.15) << at;
    ASSERT_TRUE(frac >= 0.0 && frac <= 0.6) << frac;
    ASSERT_TRUE(noise >= 1e-6 && noise <= 1e-4) << noise;
  }
}

TEST(Campaign, BadFilesNameTheLineAndThePath) {
  TempDir dir("campaign");
  short_base(dir);
  auto msg = [&](const std::string& text) { return message_of(dir.write("c.yaml", "base: base.yaml\n" + text)); };
  EXPECT_EQ(msg("controllers: [pid_smc]\nseed: 1\nvary:\n  faults[0].at: { uniform: [2, 1] }\n"),
            dir.path().string() +
                "/c.yaml:5: vary.faults[0].at.uniform: a list [a, b] of 2 finite numbers with a < b; got [2, 1]");
  EXPECT_NE(msg("controllers: [pid_smc]\nseeds: 1\n").find("c.yaml:3: seeds: unknown key"), std::string::npos);
  EXPECT_NE(msg("controllers: [pid_smc]\nseeds: 1\n").find("did you mean \"seed\""), std::string::npos);
  EXPECT_NE(msg("controllers: [pid_smc]\nvary:\n  faults[0].at: { uniform: [0, 1] }\n").find("seed: missing"),
            std::string::npos);
  EXPECT_NE(msg("controllers: [pid_smc]\nseed: 1\nvary:\n  faults[0].at: { gauss: [0, 1] }\n").find("c.yaml:5"),
            std::string::npos);
  EXPECT_NE(msg("controllers: [pid_smx]\n").find("did you mean \"pid_smc\""), std::string::npos);
  EXPECT_NE(msg("controllers: [pid_smc]\ngrid:\n  controller.type: [pid_smc]\n").find("c.yaml:4: controller.type: "),
            std::string::npos);
  EXPECT_NE(msg("controllers: [pid_smc]\nseed: 1\nvary:\n  x: { log_uniform: [0, 1] }\n").find("0 < a < b"),
            std::string::npos);
}

TEST(Campaign, ADrawTheScenarioCannotTakeIsReportedAtTheCampaignLine) {
  TempDir dir("campaign");
  short_base(dir);
  // A word for a number, a path that does not exist, a fraction beyond 1 in some episode.
  const std::vector<std::pair<std::string, std::string>> cases{
      {"grid:\n  faults[0].at: [soon]\n", "c.yaml:4: faults[0].at: "},
      {"grid:\n  faults[3].at: [0.1]\n", "c.yaml:4: faults[3].at: "},
      {"grid:\n  faults[0]..at: [0.1]\n", "c.yaml:4: faults[0]..at: a key path"},
      {"grid:\n  robot.modules[2].link.mass: [heavy]\n", "c.yaml:4: robot.modules[2].link.mass: "},
      {"seed: 1\nepisodes: 50\nvary:\n  faults[0].fraction: { uniform: [0.5, 1.5] }\n",
       "c.yaml:6: faults[0].fraction: "},
  };
  for (const auto& [text, where] : cases) {
    const CampaignSpec spec =
        load_campaign_file(dir.write("c.yaml", "base: base.yaml\ncontrollers: [pid_smc]\n" + text));
    try {
      validate_campaign(spec, 2);
      ADD_FAILURE() << "no error for " << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(dir.path().string() + "/" + where), std::string::npos) << e.what();
    }
  }
}

// The MPI ranks' split of the pre-check (check_campaign_share): every share checks episode 0 and
// its own episodes; the lowest first_bad over the shares of any stride is validate_campaign's
// error, and each share's first bad episode is one of its own.
TEST(Campaign, ShareChecksSplitThePreCheckAndFindTheSameFirstBadEpisode) {
  TempDir dir("campaign");
  short_base(dir);
  // Link masses below 0 (rejected) in about 30 % of the episodes; seed 1's first is episode 3.
  const CampaignSpec spec =
      load_campaign_file(dir.write("c.yaml",
                                   "base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 16\nseed: 1\nvary:\n"
                                   "  robot.modules[2].link.mass: { uniform: [-0.5, 1.2] }\n"));
  std::string whole;
  try {
    validate_campaign(spec, 1);
    FAIL() << "no bad episode: the test checks nothing";
  } catch (const InputError& e) {
    whole = e.what();
  }
  const long n = spec.episode_count();
  for (long stride : {1L, 2L, 3L, 5L}) {
    long lowest = n;
    std::string lowest_message;
    for (long offset = 0; offset < stride; ++offset) {
      long checked = 0;
      const CampaignShareCheck r = check_campaign_share(spec, 2, stride, offset, [&](long done, long total) {
        checked = done;
        EXPECT_EQ(total, 1 + (n - 1 - (offset > 0 ? offset : stride)) / stride + 1);
      });
      if (r.first_bad < n) {
        EXPECT_TRUE(r.first_bad == 0 || r.first_bad % stride == offset)
            << stride << " " << offset << " " << r.first_bad;
        ASSERT_TRUE(r.error);
        if (r.first_bad < lowest) {
          lowest = r.first_bad;
          try {
            std::rethrow_exception(r.error);
          } catch (const InputError& e) {
            lowest_message = e.what();
          }
        }
      } else {
        EXPECT_FALSE(r.error);
        EXPECT_GT(r.dof, 0);
      }
      EXPECT_GE(checked, 1);
    }
    EXPECT_EQ(lowest_message, whole) << "stride " << stride;
  }
  EXPECT_THROW(check_campaign_share(spec, 1, 0, 0), std::logic_error);
  EXPECT_THROW(check_campaign_share(spec, 1, 2, 2), std::logic_error);
}

TEST(Campaign, TheTableIsTheSameBytesForOneOrTwoWorkers) {
  TempDir dir("campaign");
  const CampaignSpec spec = load_campaign_file(monte_carlo(dir, 6));
  CampaignOptions one, two;
  one.workers = 1;
  two.workers = 2;
  const CampaignResult r1 = run_campaign(spec, one);
  const CampaignResult r2 = run_campaign(spec, two);
  ASSERT_EQ(r1.rows.size(), 12u);
  EXPECT_EQ(episodes_csv(spec, r1), episodes_csv(spec, r2));
  EXPECT_EQ(summary_json(spec, r1), summary_json(spec, r2));
  // Finished rows handed in are kept, not rerun: the same table.
  CampaignOptions resumed;
  resumed.workers = 2;
  resumed.finished.assign(r1.rows.begin(), r1.rows.begin() + 6);
  long ran = 0;
  resumed.on_episode = [&](const std::vector<EpisodeRow>&) { ++ran; };
  EXPECT_EQ(episodes_csv(spec, run_campaign(spec, resumed)), episodes_csv(spec, r1));
  EXPECT_EQ(ran, 3);
}

TEST(Campaign, ADivergingEpisodeIsARow) {
  TempDir dir("campaign");
  short_base(dir);
  // max_speed 1e-3 rad/s: the arm "diverges" by the simulator's criterion in its first period.
  const CampaignSpec spec = load_campaign_file(dir.write(
      "c.yaml", "base: base.yaml\ncontrollers: [pid_smc, nn_itsmc]\ngrid:\n  simulation.max_speed: [1000, 1.0e-3]\n"));
  const CampaignResult r = run_campaign(spec, {});
  ASSERT_EQ(r.rows.size(), 4u);
  EXPECT_FALSE(r.rows[0].metrics.diverged);
  EXPECT_TRUE(std::isnan(r.rows[0].metrics.diverged_at));
  EXPECT_EQ(r.rows[0].metrics.diverged_cause, DivergenceCause::none);
  EXPECT_TRUE(r.rows[2].metrics.diverged);
  EXPECT_TRUE(r.rows[3].metrics.diverged);
  EXPECT_GT(r.rows[2].metrics.diverged_at, 0.0);
  // The cause travels with the row (it was dropped before the metrics were typed).
  EXPECT_EQ(r.rows[2].metrics.diverged_cause, DivergenceCause::speed_limit);
  EXPECT_NE(summary_json(spec, r).find("\"divergence_rate\": 0.5"), std::string::npos);
}

TEST(Campaign, StatisticsOfAKnownTable) {
  TempDir dir("campaign");
  short_base(dir);
  const CampaignSpec spec =
      load_campaign_file(dir.write("c.yaml", "base: base.yaml\ncontrollers: [pid_smc, nn_itsmc]\nepisodes: 10\n"));
  // Hand-made rows: nn_itsmc has the smaller total in 9 of 10 episodes, pid_smc diverges in 2.
  std::vector<EpisodeRow> rows;
  for (long e = 0; e < 10; ++e)
    for (std::size_t c = 0; c < 2; ++c) {
      EpisodeRow r{e, c, {}};
      r.metrics.joints.assign(3, JointStats{0, 0, 0, 0, 0, 0});
      r.metrics.rmse_total = c == 0 ? 1.0 + e : (e == 0 ? 5.0 : 0.5);
      r.metrics.diverged = c == 0 && e >= 8;
      r.metrics.diverged_at = r.metrics.diverged ? 0.1 : NAN;
      r.metrics.diverged_cause = r.metrics.diverged ? DivergenceCause::speed_limit : DivergenceCause::none;
      rows.push_back(r);
    }
  const std::string json = summary_json(spec, assemble_result(spec, 3, rows));
  // Divergence 2/10, Clopper-Pearson [0.02521, 0.5561].
  EXPECT_NE(json.find("\"diverged\": 2"), std::string::npos);
  EXPECT_NE(json.find("0.025210"), std::string::npos) << json;
  EXPECT_NE(json.find("0.556"), std::string::npos);
  // a = pid_smc wins 1 of 10 (episode 0: 1 < 5); exact sign test p = 2 * 11/1024.
  EXPECT_NE(json.find("\"a_wins\": 1"), std::string::npos);
  EXPECT_NE(json.find("\"sign_test_p\": 0.021484375"), std::string::npos) << json;
  // rmse_total of pid_smc over its 8 non-diverged episodes 1..8: median 4.5, max 8.
  EXPECT_NE(json.find("\"median\": 4.5"), std::string::npos);
}

// recovery_time_s: an episode that never recovered (+inf) is counted in "never", not dropped
// in silence and not in n, the mean or the quantiles.
TEST(Campaign, NeverRecoveredEpisodesAreCountedApart) {
  TempDir dir("campaign");
  short_base(dir);
  const CampaignSpec spec =
      load_campaign_file(dir.write("c.yaml", "base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 5\n"));
  std::vector<EpisodeRow> rows;
  for (long e = 0; e < 5; ++e) {
    EpisodeRow r{e, 0, {}};
    r.metrics.joints.assign(3, JointStats{0, 0, 0, 0, 0, 0});
    // joint 1 recovers in 0.1, 0.2, 0.3 s and never in episodes 3 and 4
    r.metrics.joints[0].recovery_time = e < 3 ? 0.1 * static_cast<double>(e + 1) : INFINITY;
    r.metrics.rmse_total = 1.0;
    rows.push_back(r);
  }
  const auto json = nlohmann::json::parse(summary_json(spec, assemble_result(spec, 3, rows)));
  const auto& m = json["per_controller"]["pid_smc"]["metrics"]["recovery_time_s1"];
  EXPECT_EQ(m["n"], 3) << m.dump();
  EXPECT_EQ(m["never"], 2) << m.dump();
  EXPECT_NEAR(m["mean"].get<double>(), 0.2, 1e-15);
  EXPECT_NEAR(m["max"].get<double>(), 0.3, 1e-15);
  EXPECT_EQ(json["per_controller"]["pid_smc"]["metrics"]["rmse_total"]["never"], 0);
}

TEST(Campaign, PairsCarryHolmAdjustedPValuesAndTheVerdictUsesThem) {
  TempDir dir("campaign");
  short_base(dir);
  const CampaignSpec spec = load_campaign_file(
      dir.write("c.yaml", "base: base.yaml\ncontrollers: [pid_smc, nn_itsmc, nftsmc]\nepisodes: 10\n"));
  // Hand-made totals, none diverged: pid_smc 1.0 always; nn_itsmc 1.5 in episodes 0-7, 0.5 in 8,
  // 1.0 (a tie) in 9; nftsmc 2.0 in 0-2 and 1.2 in 3-9.
  //   pid_smc/nn_itsmc: 8 wins to 1, sign p = 2 (1 + 9)/2^9 = 0.0390625
  //   pid_smc/nftsmc:  10 wins to 0, sign p = 2/2^10 = 0.001953125
  //   nn_itsmc/nftsmc:  5 wins to 5, sign p = 1
  // Holm over the 3: 3 x 0.001953125 = 0.005859375, 2 x 0.0390625 = 0.078125, max(1 x 1, ...) = 1.
  // So pid_smc beats nn_itsmc at the raw p < 0.05 but not after the correction.
  std::vector<EpisodeRow> rows;
  for (long e = 0; e < 10; ++e)
    for (std::size_t c = 0; c < 3; ++c) {
      EpisodeRow r{e, c, {}};
      const double total[3] = {1.0, e < 8 ? 1.5 : (e == 8 ? 0.5 : 1.0), e < 3 ? 2.0 : 1.2};
      r.metrics.joints.assign(3, JointStats{0, 0, 0, 0, 0, 0});
      r.metrics.rmse_total = total[c];
      r.metrics.diverged = false;
      r.metrics.diverged_at = NAN;
      rows.push_back(r);
    }
  const CampaignResult result = assemble_result(spec, 3, rows);
  const nlohmann::json pairs = nlohmann::json::parse(summary_json(spec, result))["pairs"];
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs[0]["sign_test_p"], 0.0390625);
  EXPECT_EQ(pairs[0]["sign_test_p_holm"], 0.078125);
  EXPECT_EQ(pairs[0]["verdict"], "no difference shown");
  EXPECT_EQ(pairs[1]["sign_test_p_holm"], 0.005859375);
  EXPECT_EQ(pairs[1]["verdict"], "pid_smc better");
  EXPECT_EQ(pairs[2]["sign_test_p_holm"], 1.0);
  EXPECT_EQ(pairs[2]["verdict"], "no difference shown");
  // The Wilcoxon tests are their own family, adjusted the same way.
  std::vector<double> raw, holm;
  for (const auto& p : pairs) {
    raw.push_back(p["wilcoxon_p"].get<double>());
    holm.push_back(p["wilcoxon_p_holm"].get<double>());
  }
  EXPECT_EQ(holm, holm_adjusted(raw));
  const std::string md = summary_md(spec, result);
  EXPECT_NE(md.find("| pid_smc | nn_itsmc | 8 | 1 | 1 | 0.8889 | 0.03906 | 0.07812 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| no difference shown |"), std::string::npos) << md;
  EXPECT_NE(md.find("| pid_smc better |"), std::string::npos) << md;
}

// Smoothness pairs: the total variation of u summed over the joints, on the episodes where
// neither diverged, its own family of sign tests with Holm's adjustment.
TEST(Campaign, PairsCompareSmoothnessOnEpisodesWhereNeitherDiverged) {
  TempDir dir("campaign");
  short_base(dir);
  const CampaignSpec spec =
      load_campaign_file(dir.write("c.yaml", "base: base.yaml\ncontrollers: [pid_smc, nn_itsmc]\nepisodes: 10\n"));
  // Per joint TV (3 joints): pid_smc 2 everywhere (total 6); nn_itsmc 1 (total 3) in episodes 0-7,
  // 2 (a tie) in 8, and it diverges in 9 (left out). So nn_itsmc is smoother in 8, pid_smc in 0:
  // sign p = 2/2^8 = 0.0078125, one test in the family so Holm changes nothing.
  std::vector<EpisodeRow> rows;
  for (long e = 0; e < 10; ++e)
    for (std::size_t c = 0; c < 2; ++c) {
      EpisodeRow r{e, c, {}};
      const double tv = c == 0 ? 2.0 : (e < 8 ? 1.0 : 2.0);
      r.metrics.joints.assign(3, JointStats{0, 0, 0, 0, tv, 0});
      r.metrics.rmse_total = 1.0;
      r.metrics.diverged = c == 1 && e == 9;
      r.metrics.diverged_at = r.metrics.diverged ? 0.1 : NAN;
      r.metrics.diverged_cause = r.metrics.diverged ? DivergenceCause::speed_limit : DivergenceCause::none;
      rows.push_back(r);
    }
  const nlohmann::json pairs = nlohmann::json::parse(summary_json(spec, assemble_result(spec, 3, rows)))["pairs"];
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0]["a_smoother"], 0);
  EXPECT_EQ(pairs[0]["b_smoother"], 8);
  EXPECT_EQ(pairs[0]["smoothness_sign_test_p"], 0.0078125);
  EXPECT_EQ(pairs[0]["smoothness_sign_test_p_holm"], 0.0078125);
}

// A controller entry may be a named block (interfaces 2): it replaces the base's controller, its
// rows carry its name, and it runs exactly what a base with that block runs under a plain type.
TEST(Campaign, NamedBlockEntriesRunTheirOwnGains) {
  TempDir dir("campaign");
  short_base(dir);
  const std::string vary = "episodes: 2\nseed: 4\nvary:\n  parameters.A: { uniform: [0.1, 0.4] }\n";
  const CampaignSpec blocks = load_campaign_file(dir.write(
      "c.yaml",
      "base: base.yaml\ncontrollers:\n  - pid_smc\n  - { name: pid_k150, type: pid_smc, gains: { k_switch: 150 } }\n" +
          vary));
  ASSERT_EQ(blocks.controller_names(), (std::vector<std::string>{"pid_smc", "pid_k150"}));
  const CampaignResult r = run_campaign(blocks, {});
  EXPECT_NE(episodes_csv(blocks, r).find("\n1,pid_k150,"), std::string::npos);

  std::string base = read_file(dir.path() / "base.yaml");
  dir.write("base150.yaml", replaced(base, "controller: { type: nn_itsmc }",
                                     "controller: { type: pid_smc, gains: { k_switch: 150 } }"));
  const CampaignSpec plain =
      load_campaign_file(dir.write("p.yaml", "base: base150.yaml\ncontrollers: [pid_smc]\n" + vary));
  const CampaignResult p = run_campaign(plain, {});
  ASSERT_EQ(p.rows.size(), 2u);
  auto same = [](const EpisodeMetrics& ma, const EpisodeMetrics& mb) {  // bitwise, NaN = NaN
    const std::vector<double> a = metric_row(ma), b = metric_row(mb);
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) {
             return x == y || (std::isnan(x) && std::isnan(y));
           });
  };
  for (std::size_t e = 0; e < 2; ++e) {
    EXPECT_TRUE(same(r.rows[2 * e + 1].metrics, p.rows[e].metrics)) << e;
    EXPECT_FALSE(same(r.rows[2 * e].metrics, p.rows[e].metrics)) << e;
  }
}

TEST(Campaign, ABlockEntryReplacesABaseControllerOfAnotherShape) {
  // The base's controller is open_loop with its torque list: a block entry of another type
  // replaces it whole (a plain type would edit it, and nn_itsmc takes no torque).
  TempDir dir("campaign");
  short_base(dir);
  const std::string base = read_file(dir.path() / "base.yaml");
  dir.write("open.yaml", replaced(base, "controller: { type: nn_itsmc }",
                                  "controller: { type: open_loop, torque: [\"0\", \"0\", \"0\"] }"));
  const CampaignSpec spec = load_campaign_file(
      dir.write("c.yaml",
                "base: open.yaml\ncontrollers: [{ name: nn, type: nn_itsmc, preset: paper }]\nepisodes: 2\nseed: 1\n"
                "vary:\n  parameters.A: { uniform: [0.1, 0.4] }\n"));
  const CampaignResult r = run_campaign(spec, {});
  ASSERT_EQ(r.rows.size(), 2u);
  EXPECT_EQ(episode_scenario(spec, 0, 0).controller.type, "nn_itsmc");
  EXPECT_EQ(episode_scenario(spec, 0, 0).controller.preset, "paper");
}

TEST(Campaign, BadBlockEntriesAreReportedAtTheirLine) {
  TempDir dir("campaign");
  short_base(dir);
  const std::string head = "base: base.yaml\ncontrollers:\n  - pid_smc\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"  - { type: pid_smc, gains: { k_switch: 150 } }\n", "c.yaml:4: controllers[1]: each name once"},
      {"  - { name: x, type: pid_smk }\n", "c.yaml:4: controllers[1].type: "},
      {"  - { name: x, type: pid_smc, preset: papr }\n", "c.yaml:4: controllers[1].preset: "},
      {"  - { name: x, type: pid_smc, colour: red }\n", "c.yaml:4: controllers[1].colour: "},
  };
  for (const auto& [entry, where] : cases) {
    const std::string m = message_of(dir.write("c.yaml", head + entry));
    EXPECT_NE(m.find(dir.path().string() + "/" + where), std::string::npos) << m;
  }
  // An unknown gain is found when the episodes are built, at the block's own line.
  const CampaignSpec spec =
      load_campaign_file(dir.write("c.yaml", head + "  - name: x\n    type: pid_smc\n    gains: { k_swich: 150 }\n"));
  try {
    validate_campaign(spec, 1);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(dir.path().string() + "/c.yaml:6: controllers[1].gains.k_swich: "),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("k_switch"), std::string::npos) << e.what();
  }
  // A block with a drawn controller.* path: refused.
  EXPECT_NE(
      message_of(
          dir.write(
              "c.yaml",
              head + "  - { name: x, type: pid_smc }\nseed: 1\nvary:\n  controller.gains.kp: { uniform: [1, 2] }\n"))
          .find("c.yaml:7: controller.gains.kp: a path outside controller"),
      std::string::npos);
}

// Episodes without text (issue 17): the base scenario, its robot file and their URDF are read and
// parsed once per campaign; every episode applies its draws to the parsed documents. Removing the
// files after the campaign is loaded changes nothing in its table (a campaign that re-read them
// per episode would fail), and the table equals that of a spec without the parsed base (each
// episode reading the files, as load_scenario_file does).
TEST(Campaign, TheBaseIsReadOncePerCampaignAndEpisodesLoadFromItsParse) {
  TempDir dir("campaign");
  const CampaignSpec spec = load_campaign_file(monte_carlo(dir, 4));
  ASSERT_TRUE(spec.base_source);
  CampaignSpec reading = spec;
  reading.base_source = nullptr;  // each episode reads and parses the base file again
  const std::string expected = episodes_csv(reading, run_campaign(reading, {}));

  // The robot file too: copy it beside the base and point the base at the copy, then delete both.
  TempDir moved("campaign_moved");
  std::string base = read_file(dir.path() / "base.yaml");
  const std::string robot = MRM_FIXTURES_DIR + "/robots/mrm3_viscous.yaml";
  moved.write("robot.yaml", read_file(robot));
  moved.write("base.yaml", replaced(base, "robot: " + robot, "robot: robot.yaml"));
  moved.write("c.yaml", read_file(dir.path() / "campaign.yaml"));
  const CampaignSpec once = load_campaign_file((moved.path() / "c.yaml").string());
  ASSERT_TRUE(once.base_source);
  const CampaignResult first = run_campaign(once, {});  // reads the robot file at the first load
  fs::remove(moved.path() / "robot.yaml");
  fs::remove(moved.path() / "base.yaml");
  EXPECT_EQ(episodes_csv(once, run_campaign(once, {})), episodes_csv(once, first));
  EXPECT_EQ(episodes_csv(once, first), expected);
}

TEST(Campaign, AURDFRobotIsReadOncePerCampaign) {
  TempDir dir("campaign_urdf");
  // The UR5 from its URDF: copy the robot file and the URDF, and a short base on them.
  const std::string models = MRM_SOURCE_DIR + "/models";
  dir.write("ur5.urdf", read_file(models + "/urdf/ur5_robot.urdf"));
  dir.write("ur5.yaml", replaced(read_file(models + "/ur5.yaml"), "urdf: urdf/ur5_robot.urdf", "urdf: ur5.urdf"));
  dir.write("base.yaml",
            "robot: ur5.yaml\nsimulation: { duration: 0.02, control_period: 1.0e-3 }\n"
            "reference: { q: ['0.1*sin(t)', '0', '0', '0', '0', '0'] }\ncontroller: { type: pid_smc }\n");
  dir.write("c.yaml",
            "base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 3\nseed: 1\n"
            "vary:\n  robot.motor.rotor_inertia: { uniform: [1.0e-5, 4.0e-5] }\n");
  const CampaignSpec spec = load_campaign_file((dir.path() / "c.yaml").string());
  fs::remove(dir.path() / "ur5.urdf");  // the campaign's load read it; the episodes do not
  fs::remove(dir.path() / "ur5.yaml");
  const CampaignResult r = run_campaign(spec, {});
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_NE(metric_row(r.rows[0].metrics), metric_row(r.rows[1].metrics));  // the draws reach the model
}

// A draw is put into the parsed scenario as the number it is (ScenarioOverride::number), not as
// text: the number wins over the override's text, which is only for messages and tables.
TEST(Campaign, ADrawnNumberIsPutAsANumber) {
  TempDir dir("campaign");
  const std::string base = short_base(dir);
  const ScenarioSource source(base);
  const Scenario typed = source.load({{"faults[0].at", "(text only shown)", {}, 0.125}});
  EXPECT_EQ(typed.faults[0].at, 0.125);
  const Scenario text = source.load({{"faults[0].at", "0.125", {}}});
  EXPECT_EQ(text.faults[0].at, 0.125);
  // The same checks as a file's: a number out of range at the override's place.
  try {
    source.load({{"faults[0].fraction", "1.5", {"c.yaml", 7, "faults[0].fraction"}, 1.5}});
    ADD_FAILURE() << "no error for a fraction of 1.5";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("c.yaml:7: faults[0].fraction: ", 0), 0u) << e.what();
  }
}

// Issue 18, class 4: a range wider than the largest double (b - a overflows) is drawn over the
// whole range, not at b every time; ranges that do not overflow keep their draws (the fixtures'
// episodes.csv are compared byte for byte by scripts/compare_outputs.sh).
TEST(Campaign, AUniformRangeWiderThanTheLargestDoubleIsDrawnOverIt) {
  TempDir dir("campaign");
  short_base(dir);
  const CampaignSpec spec = load_campaign_file(
      dir.write("c.yaml",
                "base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 200\nseed: 3\n"
                "vary:\n  parameters.A: { uniform: [-1.0e308, 1.0e308] }\n  parameters.B: { uniform: [0.1, 0.4] }\n"));
  int negative = 0, positive = 0;
  for (long e = 0; e < 200; ++e) {
    const double a = std::stod(episode_values(spec, e)[0]);
    ASSERT_TRUE(std::isfinite(a));
    EXPECT_LT(a, 1.0e308) << e;  // before the fix: 1e308 in every episode
    (a < 0 ? negative : positive) += 1;
  }
  EXPECT_GT(negative, 50);
  EXPECT_GT(positive, 50);
}

// Issue 18, class 6: the limits are fixed numbers, checked at the file's line with the limit.
TEST(Campaign, EpisodeGridAndBudgetLimitsAreCheckedAtTheirLine) {
  TempDir dir("campaign");
  short_base(dir);
  std::string m = message_of(dir.write("c.yaml", "base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 2147483647\n"));
  EXPECT_NE(m.find("c.yaml:3: episodes: "), std::string::npos) << m;
  EXPECT_NE(m.find("1000000"), std::string::npos) << m;
  EXPECT_EQ(load_campaign_file(dir.write("ok.yaml", "base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 1000000\n"))
                .episode_count(),
            1000000);
  // A grid of 10^21 points (seven lists of 1000 values): the count is named exactly.
  std::string grid = "base: base.yaml\ncontrollers: [pid_smc]\ngrid:\n";
  std::string list = "[";
  for (int i = 0; i < 1000; ++i) list += (i ? ", " : "") + std::to_string(i);
  list += "]";
  for (const char* p : {"parameters.A", "parameters.B", "faults[0].at", "faults[0].fraction", "faults[0].joint",
                        "simulation.max_speed", "sensors.noise.q"})
    grid += std::string("  ") + p + ": " + list + "\n";
  m = message_of(dir.write("g.yaml", grid));
  EXPECT_NE(m.find("g.yaml:3: grid: "), std::string::npos) << m.substr(0, 300);
  EXPECT_NE(m.find("it has 1000000000000000000000 "), std::string::npos) << m.substr(0, 300);
  // Within the grid's limit, but not with the episodes per point.
  m = message_of(
      dir.write("e.yaml", "base: base.yaml\ncontrollers: [pid_smc]\nepisodes: 1000\ngrid:\n  parameters.A: " + list +
                              "\n  parameters.B: [1, 2]\n"));
  EXPECT_NE(m.find("e.yaml:3: episodes: "), std::string::npos) << m.substr(0, 300);
  EXPECT_NE(m.find("2000 x 1000 = 2000000"), std::string::npos) << m.substr(0, 300);
}

// Issue 18, class 7: a reference or disturbance that yields NaN is its own cause, at its own time,
// and is kept out of the controller's divergence rate.
TEST(Campaign, ANonFiniteInputIsNotTheControllersDivergence) {
  TempDir dir("campaign");
  std::string base = read_file(short_base(dir));
  // q of joint 2 is NaN from t = 0.1 s on (sqrt of a negative number); the finite differences
  // reach that sample 4 x 0.01 s earlier.
  dir.write("ref.yaml", replaced(base, "\"0.5*sin(0.4*t) + 0.5*(cos(2*t) - 1)\"", "\"sqrt(0.1 - t)\""));
  dir.write("dist.yaml", replaced(base, "\"A*sin(t) - B*cos(t)^2\"", "\"A / (t < 0.1 ? 1 : 0)\""));
  for (const auto& [file, cause] : {std::pair{"ref.yaml", DivergenceCause::reference_non_finite},
                                    std::pair{"dist.yaml", DivergenceCause::disturbance_non_finite}}) {
    const CampaignSpec spec = load_campaign_file(
        dir.write("c.yaml", std::string("base: ") + file + "\ncontrollers: [pid_smc, nn_itsmc]\nepisodes: 2\n"));
    const CampaignResult r = run_campaign(spec, {});
    ASSERT_EQ(r.rows.size(), 4u);
    for (const EpisodeRow& row : r.rows) {
      EXPECT_EQ(row.metrics.diverged_cause, cause) << file << " " << divergence_cause_name(row.metrics.diverged_cause);
      EXPECT_TRUE(row.metrics.diverged);
      // the expression's own time: the first sample past 0.1 s
      EXPECT_GE(row.metrics.diverged_at, 0.1) << file;
      EXPECT_LT(row.metrics.diverged_at, 0.1 + 2e-3) << file;
    }
    const std::string json = summary_json(spec, r);
    EXPECT_NE(json.find("\"input_non_finite\": 2"), std::string::npos) << json;
    EXPECT_EQ(json.find("\"diverged\": 2"), std::string::npos) << json;  // not the controllers' divergences
    EXPECT_NE(json.find("\"diverged\": 0"), std::string::npos) << json;
    EXPECT_NE(summary_md(spec, r).find("reference or disturbance went non-finite"), std::string::npos);
  }
}

// Issue 18, class 8: messages quote only keys and short tokens of the input's own grammar.
TEST(Campaign, MessagesQuoteNeitherOtherFilesNorHugeValues) {
  TempDir dir("campaign");
  short_base(dir);
  // A robot "file" that is some other readable file: its first line is not shown.
  dir.write("secret.txt", "root:$6$saltsalt$hashhashhashhash:19000:0:99999:7:::\n");
  std::string base = read_file(dir.path() / "base.yaml");
  const auto at = base.find("robot: ");
  base.replace(at, base.find('\n', at) - at, "robot: secret.txt");
  dir.write("leak.yaml", base);
  std::string m = message_of(dir.write("c1.yaml", "base: leak.yaml\ncontrollers: [pid_smc]\n"));
  EXPECT_NE(m.find("secret.txt"), std::string::npos) << m;
  EXPECT_EQ(m.find("hash"), std::string::npos) << m;
  EXPECT_EQ(m.find("root:"), std::string::npos) << m;
  // An empty base names the file, the line and the key.
  m = message_of(dir.write("c2.yaml", "controllers: [pid_smc]\nbase: ''\n"));
  EXPECT_NE(m.find("c2.yaml:2: base: "), std::string::npos) << m;
  // A 100 KB choice value that the scenario cannot take: a short line.
  const std::string huge(100000, 'x');
  TempDir d2("campaign");
  short_base(d2);
  const CampaignSpec spec = load_campaign_file(d2.write(
      "c.yaml",
      "base: base.yaml\ncontrollers: [pid_smc]\nseed: 1\nvary:\n  faults[0].joint: { choice: [" + huge + "] }\n"));
  try {
    (void)validate_campaign(spec, 1);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_LT(std::string(e.what()).size(), 600u) << std::string(e.what()).substr(0, 700);
  }
}

// Issue 18, class 4: a quoted grid value is a string, refused where the key takes a number (as
// the scenario file refuses `at: "0.3"`).
TEST(Campaign, AQuotedGridValueIsAStringNotANumber) {
  TempDir dir("campaign");
  short_base(dir);
  const CampaignSpec spec = load_campaign_file(
      dir.write("c.yaml", "base: base.yaml\ncontrollers: [pid_smc]\ngrid:\n  parameters.A: [0.1, \"0.3\"]\n"));
  EXPECT_EQ(episode_values(spec, 0)[0], "0.1");
  try {
    (void)validate_campaign(spec, 1);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("quoted"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(episode 1"), std::string::npos) << e.what();
  }
}

// The new fault classes' keys are campaign paths like any other: a grid over an intermittent
// fault's period and duty and a sensor fault's value reaches the episodes' scenarios, and a
// drawn value the type cannot take is reported at the campaign file's line.
TEST(Campaign, FaultClassKeysAreCampaignPaths) {
  const TempDir dir("campaign_fault_classes");
  std::string base = read_file(MRM_FIXTURES_DIR + "/campaign_base.yaml");
  base = replaced(base, "duration: 2.0", "duration: 0.05");
  base = replaced(base, "robot: robots/", "robot: " + MRM_FIXTURES_DIR + "/robots/");
  base = replaced(base, "  - { type: loss_of_effectiveness, joint: 2, at: 1.0, fraction: 0.0 }",
                  "  - { type: bias, joint: 2, at: 0.01, torque: 0.1, period: 0.02, duty: 0.5 }\n"
                  "  - { type: sensor_bias, joint: 1, at: 0.01, signal: tau_s, value: 0.0 }\n"
                  "  - { type: stuck, joint: 3, at: 0.02 }");
  dir.write("base.yaml", base);
  const std::string file = dir.write("c.yaml",
                                     "base: base.yaml\ncontrollers: [pd_jtf]\ngrid:\n"
                                     "  faults[0].period: [0.01, 0.03]\n"
                                     "  faults[0].duty: [0.25]\n"
                                     "  faults[1].value: [2.5]\n"
                                     "  faults[2].at: [0.015]\n");
  const CampaignSpec spec = load_campaign_file(file);
  ASSERT_EQ(spec.episode_count(), 2);
  for (long e = 0; e < 2; ++e) {
    const Scenario s = episode_scenario(spec, e, 0);
    ASSERT_EQ(s.faults.size(), 3U);
    EXPECT_EQ(s.faults[0].period, e == 0 ? 0.01 : 0.03);
    EXPECT_EQ(s.faults[0].duty, 0.25);
    EXPECT_EQ(std::get<SensorBias>(s.faults[1].kind).value, 2.5);
    EXPECT_EQ(s.faults[2].at, 0.015);
    EXPECT_TRUE(std::holds_alternative<StuckActuator>(s.faults[2].kind));
    const std::vector<EpisodeRow> rows = run_episode(spec, e);
    ASSERT_EQ(rows.size(), 1U);
    EXPECT_FALSE(rows[0].metrics.diverged);
  }
  const std::string bad = dir.write("bad.yaml",
                                    "base: base.yaml\ncontrollers: [pd_jtf]\ngrid:\n"
                                    "  faults[0].duty: [0.5, 1.5]\n");
  const CampaignSpec bad_spec = load_campaign_file(bad);
  try {
    episode_scenario(bad_spec, 1, 0);
    FAIL() << "duty 1.5 was accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml:4"), std::string::npos) << m;
    EXPECT_NE(m.find("faults[0].duty"), std::string::npos) << m;
    EXPECT_NE(m.find("strictly between 0 and 1"), std::string::npos) << m;
  }
}
