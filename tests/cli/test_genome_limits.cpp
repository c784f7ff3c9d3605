// A run may evolve outside file_limits() (neurons_max = 6, weight_max = 8:
// the config accepts it). Every command that reads a genome and takes
// --config must then read that run's best.json under the run's own limits,
// and without --config still refuse it (exit 2, naming the file and field).
#include <gtest/gtest.h>

#include "cli/cli_util.hpp"
#include "core/rng.hpp"
#include "genome/json.hpp"
#include "genome/ops.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;

class WideRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = scratch_dir(std::string("limits_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    write_text(dir_ / "config.toml",
               "[genome]\njoints_max = 2\nneurons_min = 5\nneurons_max = 6\nweight_max = 8.0\n"
               "[episode]\nseconds = 0.3\n");
    GenomeLimits wide = file_limits();
    wide.joints_max = 2;
    wide.neurons_min = 5;
    wide.neurons_max = 6;
    wide.weight_max = 8.0;
    Rng rng(5);
    Genome g = random_genome(rng, wide, 2, 5);
    // One motor synapse above file_limits()' weight 4, whatever the draw gave.
    g.joints[0].neurons[0].motor.push_back({LegRelation::kLateral, 1, 4, 7.5});
    ASSERT_EQ(validate(g, wide), std::nullopt);
    ASSERT_NE(validate(g, file_limits()), std::nullopt);
    write_text(dir_ / "best.json", genome_to_text(g));
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string best() const { return (dir_ / "best.json").string(); }
  std::string config() const { return " --config " + (dir_ / "config.toml").string(); }

  // Without --config: refused, naming the file; with it: read.
  void expect_limits_govern(const std::string& before, const std::string& after = "") {
    const auto refused = run_quadevo(before + " " + best() + " " + after);
    EXPECT_EQ(refused.status, 2) << refused.err;
    EXPECT_NE(refused.err.find("best.json"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("neurons"), std::string::npos) << refused.err;
    const auto read = run_quadevo(before + " " + best() + " " + after + config());
    EXPECT_EQ(read.status, 0) << read.err;
  }

  fs::path dir_;
};

TEST_F(WideRun, GenomeCheck) {
  expect_limits_govern("genome check");
  const auto r = run_quadevo("genome check " + best() + config());
  EXPECT_NE(r.out.find("neurons per joint:     5;5\n"), std::string::npos) << r.out;
}

TEST_F(WideRun, Cpg) { expect_limits_govern("cpg", "--seconds 0.1"); }

TEST_F(WideRun, Simulate) { expect_limits_govern("simulate", "--seconds 0.2"); }

TEST_F(WideRun, Replay) {
  expect_limits_govern("replay", "--seconds 0.2 --html " + (dir_ / "r.html").string());
}

TEST_F(WideRun, Export) { expect_limits_govern("export", "--out " + (dir_ / "g.h").string()); }

TEST_F(WideRun, Robustness) { expect_limits_govern("robustness", "--seeds 1"); }

// The run's limits govern both ways: a run that allowed 1..2 joints refuses a 3-joint genome.
TEST(GenomeLimitsCli, NarrowRunRefusesWhatFileLimitsAllow) {
  const fs::path dir = scratch_dir("limits_narrow");
  write_text(dir / "config.toml", "[genome]\njoints_max = 2\n");
  write_text(dir / "g.json", run_quadevo("genome random --seed 2 --joints 3 --neurons-per-joint 1").out);
  EXPECT_EQ(run_quadevo("genome check " + (dir / "g.json").string()).status, 0);
  const auto r = run_quadevo("genome check " + (dir / "g.json").string() + " --config " + (dir / "config.toml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("g.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("joints"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadevo::test
