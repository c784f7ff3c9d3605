// The Mann–Whitney U test of the optimiser comparison, against counts worked
// out by hand: for 5 + 5 values there are 252 splits, and the numbers of
// splits with U = 0, 1, 2, 3 are 1, 1, 2, 3 (the partitions of U into at most
// 5 parts of at most 5), symmetric about U = 12.5.
#include <gtest/gtest.h>

#include <cmath>

#include "study/rank_test.hpp"

namespace quadevo::test {
namespace {

TEST(RankTest, ExactPValuesAreTheHandCountedShares) {
  const RankTest apart = mann_whitney({1, 2, 3, 4, 5}, {6, 7, 8, 9, 10});
  EXPECT_TRUE(apart.exact);
  EXPECT_EQ(apart.n_a, 5);
  EXPECT_EQ(apart.u_a, 25.0) << "a is the lower in every pair";
  EXPECT_DOUBLE_EQ(apart.p, 2.0 / 252.0);

  const RankTest reversed = mann_whitney({6, 7, 8, 9, 10}, {1, 2, 3, 4, 5});
  EXPECT_EQ(reversed.u_a, 0.0);
  EXPECT_DOUBLE_EQ(reversed.p, 2.0 / 252.0) << "two-sided";

  // U = 2 is the largest U significant at 5 % two-sided for 5 + 5; U = 3 is not.
  const RankTest u2 = mann_whitney({5, 6, 8, 9, 10}, {1, 2, 3, 4, 7});  // 5 < 7, 6 < 7
  EXPECT_EQ(u2.u_a, 2.0);
  EXPECT_DOUBLE_EQ(u2.p, 2.0 * (1 + 1 + 2) / 252.0);
  EXPECT_LT(u2.p, 0.05);
  const RankTest u3 = mann_whitney({5, 6, 7, 9, 10}, {1, 2, 3, 4, 8});  // 5, 6, 7 < 8
  EXPECT_EQ(u3.u_a, 3.0);
  EXPECT_DOUBLE_EQ(u3.p, 2.0 * (1 + 1 + 2 + 3) / 252.0);
  EXPECT_GT(u3.p, 0.05);
}

TEST(RankTest, TiesCountOneHalfAndEqualSamplesShowNoDifference) {
  // 1 and 2 are below all of 3, 4, 5; 3 is below 4 and 5 and ties 3.
  const RankTest ties = mann_whitney({1, 2, 3}, {3, 4, 5});
  EXPECT_EQ(ties.u_a, 8.5);
  EXPECT_LT(ties.p, 0.25);
  const RankTest same = mann_whitney({1, 1, 1}, {1, 1, 1});
  EXPECT_EQ(same.u_a, 4.5);
  EXPECT_DOUBLE_EQ(same.p, 1.0);
  EXPECT_DOUBLE_EQ(mann_whitney({1, 1, 1}, {1, 1, 1}, 0).p, 1.0) << "the normal approximation too";
}

TEST(RankTest, NormalApproximationAgreesWithTheExactTest) {
  const std::vector<double> a = {0.3, 1.2, 2.5, 0.9, 3.1, 1.7, 0.4, 2.2};
  const std::vector<double> b = {2.8, 3.5, 1.9, 4.2, 3.3, 2.6, 5.0, 1.1};
  const RankTest exact = mann_whitney(a, b);
  const RankTest normal = mann_whitney(a, b, 0);
  ASSERT_TRUE(exact.exact);
  ASSERT_FALSE(normal.exact);
  EXPECT_EQ(exact.u_a, normal.u_a);
  EXPECT_GT(exact.u_a, 32.0) << "a is mostly lower";
  EXPECT_NEAR(normal.p, exact.p, 0.01);
  EXPECT_LT(exact.p, 0.05);
}

TEST(RankTest, NonFiniteValuesAreLeftOutAndEmptySamplesGiveNoEvidence) {
  const RankTest t = mann_whitney({1, NAN, 2, INFINITY}, {3, 4});
  EXPECT_EQ(t.n_a, 2);
  EXPECT_EQ(t.u_a, 4.0);
  const RankTest empty = mann_whitney({}, {1, 2});
  EXPECT_EQ(empty.n_a, 0);
  EXPECT_EQ(empty.p, 1.0);
}

}  // namespace
}  // namespace quadevo::test
