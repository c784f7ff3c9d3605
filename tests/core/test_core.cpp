#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <set>

#include "core/error.hpp"
#include "core/files.hpp"
#include "core/rng.hpp"

namespace quadevo {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    EXPECT_NE(x, c.next());
  }
}

TEST(Rng, StreamsDifferByTag) {
  std::set<std::uint64_t> firsts;
  for (std::uint64_t g = 0; g < 10; ++g)
    for (std::uint64_t i = 0; i < 10; ++i) firsts.insert(Rng::stream(7, {g, i}).next());
  EXPECT_EQ(firsts.size(), 100u);
  EXPECT_EQ(Rng::stream(7, {1, 2}).next(), Rng::stream(7, {1, 2}).next());
  EXPECT_NE(Rng::stream(7, {1, 2}).next(), Rng::stream(7, {2, 1}).next());
}

TEST(Rng, UniformAndBelowInRange) {
  Rng r(1);
  double sum = 0;
  int counts[5] = {};
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    const auto k = r.below(5);
    ASSERT_LT(k, 5u);
    ++counts[k];
    const int v = r.range(-2, 2);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 2);
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
  for (int c : counts) EXPECT_NEAR(c, 20000, 800);
}

TEST(Files, AtomicWriteReplacesWholeFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("quadevo_test_files_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto p = dir / "a.txt";
  write_file_atomic(p, "first version, long");
  write_file_atomic(p, "second");
  EXPECT_EQ(read_file(p), "second");
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "a.txt") << "temporary file left behind";
  std::filesystem::remove_all(dir);
}

TEST(Files, ReadMissingFileIsInputError) {
  EXPECT_THROW(read_file("/nonexistent/quadevo/x"), InputError);
}

TEST(Files, FormatDoubleRoundTrips) {
  Rng r(3);
  for (int i = 0; i < 1000; ++i) {
    const double x = r.uniform(-1e6, 1e6) * std::pow(10.0, r.range(-20, 5));
    EXPECT_EQ(std::stod(format_double(x)), x);
  }
}

TEST(Error, MessageNamesFileFieldAndExpectation) {
  EXPECT_EQ(input_error_message("c.toml", "bp.clones", "an integer in [1, 100]", "0"),
            "c.toml: bp.clones: expected an integer in [1, 100], got 0");
}

}  // namespace
}  // namespace quadevo
