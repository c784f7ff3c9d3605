// BatchCmaes (bp/batch_cmaes.hpp): ask and tell around pagmo's CMA-ES. It
// minimises a sphere, the same seed asks for the same points, and a replay
// of the told fitness reaches the state an uninterrupted search had.
#include <gtest/gtest.h>

#include <algorithm>

#include "bp/batch_cmaes.hpp"
#include "core/error.hpp"

namespace quadevo::test {
namespace {

double sphere(const std::vector<double>& x) {
  double s = 0.0;
  for (double v : x) s += (v - 0.3) * (v - 0.3);
  return s;
}

std::vector<BatchCmaes::Point> corners(std::size_t n, std::size_t dim) {
  std::vector<BatchCmaes::Point> p;
  for (std::size_t i = 0; i < n; ++i) p.push_back(BatchCmaes::Point(dim, static_cast<double>(i % 2)));
  return p;
}

std::vector<double> scores(const std::vector<BatchCmaes::Point>& points) {
  std::vector<double> f;
  for (const auto& p : points) f.push_back(sphere(p));
  return f;
}

TEST(BatchCmaes, MinimisesASphereInTheUnitBox) {
  BatchCmaes c(4, 8, 0.3, 5);
  const auto start = corners(8, 4);
  c.start(start, scores(start));
  double best = *std::min_element(c.history().begin(), c.history().end());
  const double first = best;
  for (int g = 0; g < 40; ++g) {
    const auto points = c.ask();
    ASSERT_EQ(points.size(), 8u);
    for (const auto& p : points)
      for (double x : p) EXPECT_TRUE(x >= 0.0 && x <= 1.0);
    const auto f = scores(points);
    c.tell(f);
    best = std::min(best, *std::min_element(f.begin(), f.end()));
  }
  EXPECT_LT(best, 1e-3 * first);
  EXPECT_EQ(c.history().size(), 41u * 8u);
}

TEST(BatchCmaes, AReplayAsksForThePointsTheUninterruptedSearchAsksFor) {
  const auto start = corners(6, 3);
  BatchCmaes whole(3, 6, 0.3, 9);
  whole.start(start, scores(start));
  for (int g = 0; g < 3; ++g) whole.tell(scores(whole.ask()));
  BatchCmaes resumed(3, 6, 0.3, 9);
  resumed.replay(start, resumed.parse_history(whole.history_text(), "checkpoint.json", "cmaes"));
  EXPECT_EQ(resumed.history(), whole.history());
  EXPECT_EQ(resumed.ask(), whole.ask());
  // Another seed asks for other points.
  BatchCmaes other(3, 6, 0.3, 10);
  other.replay(start, whole.history());
  EXPECT_NE(other.ask(), whole.ask());
}

TEST(BatchCmaes, ABadHistoryIsAnInputErrorNamingTheField) {
  BatchCmaes c(3, 6, 0.3, 9);
  try {
    c.parse_history("quadevo-cmaes-fitness 1 7\n", "checkpoint.json", "cmaes");
    FAIL() << "7 values are not a multiple of 6";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoint.json: cmaes: expected"), std::string::npos) << e.what();
  }
  EXPECT_THROW(c.parse_history("quadevo-cmaes-fitness 1 6\n0x1p+0 0x1p+0 0x1p+0 0x1p+0 0x1p+0 nope\n", "f", "cmaes"), InputError);
}

}  // namespace
}  // namespace quadevo::test
