// bp.algorithm through `quadevo evolve`: every optimiser is the same run for 1
// and 2 workers and after a kill and resume, and stops within bp.budget.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <sys/wait.h>

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli/cli_util.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;

std::string tiny(const std::string& algorithm, int budget = 0) {
  return "seed = 7\n[bp]\nindividuals = 6\ngenerations = 3\nclones = 2\ninfections = 2\nalgorithm = \"" + algorithm +
         "\"\nbudget = " + std::to_string(budget) +
         "\n[genome]\njoints_max = 2\nneurons_max = 2\n[episode]\nseconds = 0.5\n";
}

// Everything but wall times (the csv's last column; the checkpoint's
// wall_seconds, rows and checksum).
std::string comparable(const fs::path& run) {
  std::string out;
  std::istringstream csv(slurp(run / "generations.csv"));
  for (std::string line; std::getline(csv, line);) out += line.substr(0, line.rfind(',')) + "\n";
  auto j = nlohmann::json::parse(slurp(run / "checkpoint.json"));
  for (const char* k : {"wall_seconds", "rows", "checksum"}) j.erase(k);
  return out + j.dump() + slurp(run / "best.json") + slurp(run / "phenotypes.bin");
}

int run_stopped_at(const fs::path& cfg, const fs::path& run, const std::string& stop_at) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::setenv("QUADEVO_TEST_STOP_AT", stop_at.c_str(), 1);
    std::freopen("/dev/null", "w", stderr);
    ::execl(QUADEVO_BINARY, QUADEVO_BINARY, "evolve", "--config", cfg.c_str(), "--out", run.c_str(), "--workers", "2",
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int st = 0;
  ::waitpid(pid, &st, WUNTRACED);
  const bool stopped = WIFSTOPPED(st);
  ::kill(-pid, SIGKILL);
  ::kill(-pid, SIGCONT);
  ::waitpid(pid, &st, 0);
  return stopped ? 0 : 1;
}

TEST(OptimiserRuns, EveryAlgorithmIsTheSameForOneAndTwoWorkersAndAfterKillAndResume) {
  const fs::path dir = scratch_dir("optimiser_runs");
  for (const char* algorithm : {"bacterial", "cmaes", "ga", "random"}) {
    SCOPED_TRACE(algorithm);
    const fs::path cfg = dir / (std::string(algorithm) + ".toml");
    write_text(cfg, tiny(algorithm));
    const fs::path w1 = dir / (std::string(algorithm) + "-w1"), w2 = dir / (std::string(algorithm) + "-w2"),
                   killed = dir / (std::string(algorithm) + "-killed");
    const auto a = run_quadevo("evolve --config " + cfg.string() + " --out " + w1.string() + " --workers 1");
    ASSERT_EQ(a.status, 0) << a.err;
    const auto b = run_quadevo("evolve --config " + cfg.string() + " --out " + w2.string() + " --workers 2");
    ASSERT_EQ(b.status, 0) << b.err;
    EXPECT_EQ(comparable(w1), comparable(w2));
    EXPECT_NE(slurp(w1 / "config.toml").find("algorithm = \"" + std::string(algorithm) + "\""), std::string::npos);
    // Killed inside generation 2 (generation 1's history written), then resumed.
    ASSERT_EQ(run_stopped_at(cfg, killed, "history/gen_0001.json"), 0) << "the run did not reach generation 1";
    const auto r = run_quadevo("evolve --resume " + killed.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(comparable(w1), comparable(killed));
    // The best genome replays its recorded score.
    const auto replay = run_quadevo("simulate " + (w1 / "best.json").string() + " --config " + (w1 / "config.toml").string());
    ASSERT_EQ(replay.status, 0) << replay.err;
    EXPECT_EQ(nlohmann::json::parse(replay.out)["fitness"],
              nlohmann::json::parse(slurp(w1 / "best.json"))["meta"]["result"]["fitness"]);
  }
  fs::remove_all(dir);
}

TEST(OptimiserRuns, EveryAlgorithmStopsWithinTheBudget) {
  const fs::path dir = scratch_dir("optimiser_budget");
  for (const char* algorithm : {"bacterial", "cmaes", "ga", "random"}) {
    SCOPED_TRACE(algorithm);
    const int budget = 15;
    const fs::path cfg = dir / (std::string(algorithm) + ".toml");
    std::string text = tiny(algorithm, budget);
    text.replace(text.find("generations = 3"), 15, "generations = 50");
    write_text(cfg, text);
    const fs::path run = dir / algorithm;
    const auto a = run_quadevo("evolve --config " + cfg.string() + " --out " + run.string() + " --workers 1");
    ASSERT_EQ(a.status, 0) << a.err;
    const auto ckpt = nlohmann::json::parse(slurp(run / "checkpoint.json"));
    EXPECT_EQ(ckpt["budget_reached"], true);
    EXPECT_LE(ckpt["total_evaluations"].get<long>(), budget);
    EXPECT_LT(ckpt["generation"].get<int>(), 50);
    // A resume has nothing left to do and changes nothing.
    const std::string before = comparable(run);
    const auto r = run_quadevo("evolve --resume " + run.string());
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(before, comparable(run));
  }
  fs::remove_all(dir);
}

// cmaes.structure = FILE: the file is copied into the run, so the run resumes
// the same after the file is gone; a missing file is refused before any
// directory is made.
TEST(OptimiserRuns, CmaesStructureFileTravelsWithTheRun) {
  const fs::path dir = scratch_dir("optimiser_structure");
  const fs::path structure = dir / "structure.json";
  fs::copy_file(fs::path(QUADEVO_SOURCE_DIR) / "tests/data/bad/fixtures/good_genome.json", structure);
  const std::string original = slurp(structure);
  const fs::path cfg = dir / "c.toml";
  write_text(cfg, tiny("cmaes") + "[cmaes]\nstructure = \"" + structure.string() + "\"\n");
  const fs::path whole = dir / "whole", killed = dir / "killed";
  const auto a = run_quadevo("evolve --config " + cfg.string() + " --out " + whole.string() + " --workers 1");
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(slurp(whole / "cmaes_structure.json"), original);
  EXPECT_NE(slurp(whole / "config.toml").find("structure = \"cmaes_structure.json\""), std::string::npos);
  ASSERT_EQ(run_stopped_at(cfg, killed, "history/gen_0001.json"), 0) << "the run did not reach generation 1";
  fs::remove(structure);
  const auto r = run_quadevo("evolve --resume " + killed.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(comparable(whole), comparable(killed));
  // The run searched that structure: its best has the file's joints.
  const auto shape = nlohmann::json::parse(original), best = nlohmann::json::parse(slurp(whole / "best.json"));
  EXPECT_EQ(best["joints"].size(), shape["joints"].size());

  write_text(cfg, tiny("cmaes") + "[cmaes]\nstructure = \"" + (dir / "missing.json").string() + "\"\n");
  const auto bad = run_quadevo("evolve --config " + cfg.string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("cmaes.structure"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("missing.json"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "bad")) << "refused before the run directory is made";
  fs::remove_all(dir);
}

// bp.seed_genome: generation 0 is the seed and its mutants for BP, the GA
// and random search; the file is copied into the run, so a kill and resume
// after the original is gone ends with the same files; a bad seed is refused
// before the run directory is made.
TEST(OptimiserRuns, SeedGenomeStartsGenerationZeroAndTravelsWithTheRun) {
  const fs::path dir = scratch_dir("optimiser_seed");
  const fs::path seed = dir / "seed.json";
  fs::copy_file(fs::path(QUADEVO_SOURCE_DIR) / "tests/data/bad/fixtures/good_genome.json", seed);
  const auto seed_joints = nlohmann::json::parse(slurp(seed))["joints"];
  auto seeded = [&](const std::string& algorithm, int generations, const fs::path& file) {
    std::string text = tiny(algorithm);
    text.replace(text.find("[bp]\n"), 5, "[bp]\nseed_genome = \"" + file.string() + "\"\n");
    text.replace(text.find("generations = 3"), 15, "generations = " + std::to_string(generations));
    return text;
  };
  for (const char* algorithm : {"bacterial", "ga", "random"}) {
    SCOPED_TRACE(algorithm);
    const fs::path cfg = dir / (std::string(algorithm) + ".toml"), run = dir / (std::string(algorithm) + "-g0");
    write_text(cfg, seeded(algorithm, 0, seed));
    const auto a = run_quadevo("evolve --config " + cfg.string() + " --out " + run.string() + " --workers 2");
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(slurp(run / "seed_genome.json"), slurp(seed));
    const auto population = nlohmann::json::parse(slurp(run / "checkpoint.json"))["population"];
    int copies = 0;
    for (const auto& b : population) copies += b["genome"]["joints"] == seed_joints;
    EXPECT_GE(copies, 1) << "the seed itself is in generation 0";
    EXPECT_LT(copies, static_cast<int>(population.size())) << "the others are mutants";
  }
  // Killed in generation 2 and resumed without the original file: the same run.
  const fs::path cfg = dir / "bp3.toml", whole = dir / "whole", killed = dir / "killed";
  write_text(cfg, seeded("bacterial", 3, seed));
  ASSERT_EQ(run_quadevo("evolve --config " + cfg.string() + " --out " + whole.string() + " --workers 1").status, 0);
  ASSERT_EQ(run_stopped_at(cfg, killed, "history/gen_0001.json"), 0) << "the run did not reach generation 1";
  fs::remove(seed);
  const auto r = run_quadevo("evolve --resume " + killed.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(comparable(whole), comparable(killed));

  write_text(cfg, seeded("bacterial", 3, dir / "missing.json"));
  const auto missing = run_quadevo("evolve --config " + cfg.string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("bp.seed_genome"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("missing.json"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "bad"));
  write_text(cfg, seeded("cmaes", 3, whole / "best.json"));
  const auto cmaes = run_quadevo("evolve --config " + cfg.string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(cmaes.status, 2);
  EXPECT_NE(cmaes.err.find("bp.seed_genome: expected empty with bp.algorithm = \"cmaes\""), std::string::npos) << cmaes.err;
  fs::remove_all(dir);
}

// bp.structure: the file travels with the run (bp_structure.json), every
// bacterium keeps its shape, 1 and 2 workers and a kill and resume without
// the original file give the same run; parsimony on top changes nothing of that.
TEST(OptimiserRuns, FixedStructureTravelsWithTheRunAndIsDeterministic) {
  const fs::path dir = scratch_dir("optimiser_structure");
  const fs::path structure = dir / "rough.json";
  fs::copy_file(fs::path(QUADEVO_SOURCE_DIR) / "configs/structures/paper-rough.json", structure);
  std::string text = tiny("bacterial");
  text.replace(text.find("[bp]\n"), 5, "[bp]\nstructure = \"" + structure.string() + "\"\nparsimony = \"lexicographic\"\n");
  text.replace(text.find("joints_max = 2"), 14, "joints_max = 3");
  const fs::path cfg = dir / "s.toml", one = dir / "one", two = dir / "two", killed = dir / "killed";
  write_text(cfg, text);
  ASSERT_EQ(run_quadevo("evolve --config " + cfg.string() + " --out " + one.string() + " --workers 1").status, 0);
  ASSERT_EQ(run_quadevo("evolve --config " + cfg.string() + " --out " + two.string() + " --workers 2").status, 0);
  EXPECT_EQ(comparable(one), comparable(two));
  EXPECT_EQ(slurp(one / "bp_structure.json"), slurp(structure));
  EXPECT_NE(slurp(one / "config.toml").find("structure = \"bp_structure.json\""), std::string::npos);
  const auto checkpoint = nlohmann::json::parse(slurp(one / "checkpoint.json"));  // outlives the loop below
  for (const auto& b : checkpoint["population"]) {
    std::string shape;
    for (const auto& j : b["genome"]["joints"]) {
      for (const auto& n : j["neurons"]) shape += n["op"].get<std::string>();
      shape += ";";
    }
    EXPECT_EQ(shape, "+;+-;+;");
  }
  ASSERT_EQ(run_stopped_at(cfg, killed, "history/gen_0001.json"), 0) << "the run did not reach generation 1";
  fs::remove(structure);
  const auto r = run_quadevo("evolve --resume " + killed.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(comparable(one), comparable(killed));

  write_text(cfg, text);  // names the removed file
  const auto missing = run_quadevo("evolve --config " + cfg.string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("bp.structure: " + structure.string()), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "bad"));
  std::string cmaes = tiny("cmaes");
  cmaes.replace(cmaes.find("[bp]\n"), 5, "[bp]\nstructure = \"paper\"\n");
  write_text(cfg, cmaes);
  const auto refused = run_quadevo("evolve --config " + cfg.string() + " --out " + (dir / "bad").string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("bp.structure: expected empty with bp.algorithm = \"cmaes\""), std::string::npos) << refused.err;
  fs::remove_all(dir);
}

TEST(OptimiserRuns, BadAlgorithmAndBudgetNameTheChoices) {
  const fs::path dir = scratch_dir("optimiser_bad");
  write_text(dir / "a.toml", "[bp]\nalgorithm = \"pso\"\n");
  const auto a = run_quadevo("evolve --config " + (dir / "a.toml").string() + " --out " + (dir / "r").string());
  EXPECT_EQ(a.status, 2);
  EXPECT_NE(a.err.find("a.toml: bp.algorithm: expected one of bacterial, cmaes, ga, random, got the string \"pso\""),
            std::string::npos)
      << a.err;
  write_text(dir / "b.toml", "[bp]\nindividuals = 10\nbudget = 5\n");
  const auto b = run_quadevo("evolve --config " + (dir / "b.toml").string() + " --out " + (dir / "r").string());
  EXPECT_EQ(b.status, 2);
  EXPECT_NE(b.err.find("bp.budget"), std::string::npos) << b.err;
  write_text(dir / "c.toml", "[bp]\nindividuals = 4\nalgorithm = \"cmaes\"\n");
  const auto c = run_quadevo("evolve --config " + (dir / "c.toml").string() + " --out " + (dir / "r2").string());
  EXPECT_EQ(c.status, 2);
  EXPECT_NE(c.err.find("bp.individuals"), std::string::npos) << c.err;
  EXPECT_FALSE(fs::exists(dir / "r"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadevo::test
