// The paired-comparison statistics (mrm/campaign/statistics.hpp) on cases computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mrm/campaign/statistics.hpp"

namespace {

TEST(Statistics, HolmAdjustsAFamilyByHand) {
  // m = 4; sorted 0.005 (4x = 0.02), 0.01 (3x = 0.03), 0.03 (2x = 0.06), 0.04 (1x = 0.04, but
  // never below the step before: 0.06). In the input order:
  const std::vector<double> adj = mrm::holm_adjusted({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adj.size(), 4u);
  EXPECT_DOUBLE_EQ(adj[0], 0.03);
  EXPECT_DOUBLE_EQ(adj[1], 0.06);
  EXPECT_DOUBLE_EQ(adj[2], 0.06);
  EXPECT_DOUBLE_EQ(adj[3], 0.02);
}

TEST(Statistics, HolmKeepsTheOrderCapsAtOneAndSkipsTestsNotMade) {
  // The step-down maximum: 0.011 alone would be 0.011, but not below 2 x 0.01.
  EXPECT_EQ(mrm::holm_adjusted({0.011, 0.01}), (std::vector<double>{0.02, 0.02}));
  EXPECT_EQ(mrm::holm_adjusted({0.6, 0.7}), (std::vector<double>{1.0, 1.0}));
  // A NaN (no decided episode) is not a test: m = 2 here.
  const std::vector<double> adj = mrm::holm_adjusted({NAN, 0.2, 0.5});
  EXPECT_TRUE(std::isnan(adj[0]));
  EXPECT_DOUBLE_EQ(adj[1], 0.4);
  EXPECT_DOUBLE_EQ(adj[2], 0.5);
  EXPECT_TRUE(mrm::holm_adjusted({}).empty());
  // One test: unchanged.
  EXPECT_EQ(mrm::holm_adjusted({0.03}), (std::vector<double>{0.03}));
}

TEST(Statistics, SignTestByHand) {
  EXPECT_DOUBLE_EQ(mrm::sign_test_p(9, 1), 2.0 * 11.0 / 1024.0);  // 2 (C(10,0) + C(10,1)) / 2^10
  EXPECT_DOUBLE_EQ(mrm::sign_test_p(1, 9), 2.0 * 11.0 / 1024.0);
  EXPECT_DOUBLE_EQ(mrm::sign_test_p(10, 0), 2.0 / 1024.0);
  EXPECT_DOUBLE_EQ(mrm::sign_test_p(5, 5), 1.0);
  EXPECT_TRUE(std::isnan(mrm::sign_test_p(0, 0)));
}

TEST(Statistics, WilcoxonByHand) {
  // Ranks 1..10, the 6 negative: W+ = 55 - 6 = 49, mean 27.5, var 10*11*21/24 = 96.25,
  // z = (21.5 - 0.5)/sqrt(96.25); p = erfc(z/sqrt 2).
  EXPECT_NEAR(mrm::wilcoxon_signed_rank_p({1, 2, 3, 4, 5, -6, 7, 8, 9, 10}), 0.032312911243244105, 1e-12);
  // Nine equal |d|, one positive: average rank 5, var 9*10*19/24 - (9^3 - 9)/48 = 56.25.
  EXPECT_NEAR(mrm::wilcoxon_signed_rank_p({-0.5, -0.5, -0.5, -0.5, -0.5, -0.5, -0.5, -0.5, 0.5}), 0.023410596161116706,
              1e-12);
  EXPECT_TRUE(std::isnan(mrm::wilcoxon_signed_rank_p({})));
}

}  // namespace
