// Evolving a library entry in the adaptive loop (config [adapt];
// docs/adaptive.md#evolving-an-entry-in-the-loop), through the binary as a
// user runs it: the run keeps its library, is the same for any number of
// workers and after a kill and resume, simulates every genome (no phenotype
// cache), and replays its best to the recorded score.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_util.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;

const std::string kLibrary = QUADEVO_SOURCE_DIR "/tests/data/library/library.json";

fs::path loop_config(const fs::path& dir) {
  write_text(dir / "loop.toml",
             "seed = 3\n"
             "[bp]\nindividuals = 3\ngenerations = 2\nclones = 2\ninfections = 1\n"
             "[genome]\njoints_max = 2\nneurons_max = 2\n"
             "[world]\nterrain = \"course:flat(1m),slope:5(3m)\"\n"
             "[episode]\nseconds = 6.0\n"
             "[adapt]\nlibrary = \"" + kLibrary + "\"\nentry = \"slope:5\"\nincline_window_seconds = 0.5\n");
  return dir / "loop.toml";
}

TEST(EvolveInLoop, KeepsItsLibraryIsDeterministicAndReplaysItsScore) {
  const fs::path dir = scratch_dir("in_loop");
  const fs::path cfg = loop_config(dir);
  const auto whole = run_quadevo("evolve --config " + cfg.string() + " --out " + (dir / "whole").string() + " --workers 1");
  ASSERT_EQ(whole.status, 0) << whole.err;
  // The library is the run's own copy.
  EXPECT_EQ(slurp(dir / "whole/adapt_library.json"), slurp(kLibrary));
  EXPECT_NE(slurp(dir / "whole/config.toml").find("library = \"adapt_library.json\""), std::string::npos);
  // Every requested genome was simulated: the cache is off in the loop.
  const std::string csv = slurp(dir / "whole/generations.csv");
  std::istringstream rows(csv);
  std::string line;
  std::getline(rows, line);
  int checked = 0;
  bool candidates_differ = false;
  while (std::getline(rows, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 14u) << line;
    EXPECT_EQ(f[10], f[11]) << "requested and simulated: " << line;
    candidates_differ = candidates_differ || f[2] != f[4];
    ++checked;
  }
  EXPECT_EQ(checked, 3);
  EXPECT_TRUE(candidates_differ) << "the slot's genome must matter: the course hands over to it";
  const auto best = nlohmann::json::parse(slurp(dir / "whole/best.json"));

  // Killed inside generation 1 with 2 workers, resumed with 1: the same run.
  const fs::path run = dir / "killed";
  const pid_t pid = start_evolve_stopped_at(cfg, run, "history/gen_0000.json");
  ASSERT_FALSE(HasFailure());
  ::kill(-pid, SIGKILL);
  int st = 0;
  ::waitpid(pid, &st, 0);
  const auto resumed = run_quadevo("evolve --resume " + run.string() + " --workers 1");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(without_wall_seconds(slurp(run / "generations.csv")), without_wall_seconds(csv));
  EXPECT_EQ(slurp(run / "best.json"), slurp(dir / "whole/best.json"));

  // simulate with the run's config replays in the loop, to the recorded score.
  const auto sim = run_quadevo("simulate " + (dir / "whole/best.json").string() + " --config " +
                               (dir / "whole/config.toml").string());
  ASSERT_EQ(sim.status, 0) << sim.err;
  const auto replay = nlohmann::json::parse(sim.out);
  EXPECT_EQ(replay.at("fitness").get<double>(), best.at("meta").at("result").at("fitness").get<double>());
  EXPECT_EQ(replay.at("adapt_entry"), "slope:5");
  // The gait measures of the loop's episode (the first terrain's).
  const double duty = replay.at("gait").at("duty_factor").get<double>();
  EXPECT_GE(duty, 0.0);
  EXPECT_LE(duty, 1.0);
  EXPECT_GE(replay.at("gait").at("stride_hz").get<double>(), 0.0);
  const auto diagnose = run_quadevo("simulate " + (dir / "whole/best.json").string() + " --config " +
                                    (dir / "whole/config.toml").string() + " --diagnose");
  EXPECT_EQ(diagnose.status, 2) << diagnose.err;
  EXPECT_NE(diagnose.err.find("--diagnose"), std::string::npos) << diagnose.err;

  // library add takes the run's adapt.entry as the label (its terrain is a course).
  write_text(dir / "lib.json", slurp(kLibrary));
  const auto add = run_quadevo("library add " + (dir / "lib.json").string() + " " + (dir / "whole").string() + " --replace");
  ASSERT_EQ(add.status, 0) << add.err;
  const auto lib = nlohmann::json::parse(slurp(dir / "lib.json"));
  ASSERT_EQ(lib.at("entries").size(), 3u) << "slope:5 replaced, not added";
  EXPECT_EQ(lib.at("entries")[2].at("label"), "slope:5");
  fs::remove_all(dir);
}

TEST(EvolveInLoop, RefusesWhatCannotRunTheLoopWithStatus2) {
  const fs::path dir = scratch_dir("in_loop_bad");
  const fs::path cfg = loop_config(dir);
  const auto bench = run_quadevo("bench --config " + cfg.string() + " --seconds 0.1");
  EXPECT_EQ(bench.status, 2) << bench.err;
  EXPECT_NE(bench.err.find("adapt.library"), std::string::npos) << bench.err;
  write_text(dir / "missing.toml", slurp(cfg).replace(slurp(cfg).find(kLibrary), kLibrary.size(), "/nonexistent/lib.json"));
  const auto missing = run_quadevo("evolve --config " + (dir / "missing.toml").string() + " --out " + (dir / "r").string());
  EXPECT_EQ(missing.status, 2) << missing.err;
  EXPECT_NE(missing.err.find("adapt.library"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("/nonexistent/lib.json"), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(dir / "r/config.toml")) << "nothing written for a refused run";
  fs::remove_all(dir);
}

// adapt.extra_terrains: the run scores the mean over its terrains, and simulate
// with the run's config replays every terrain to that score.
// Generation 0 of loop_config plus `adapt_keys` in DIR/r, then `quadevo
// simulate` of its best with the run's config: the replay's JSON, whose
// fitness must be the recorded one.
nlohmann::json evolve_and_replay(const fs::path& dir, const std::string& adapt_keys) {
  std::string text = slurp(loop_config(dir));
  text.replace(text.find("generations = 2"), 15, "generations = 0");
  write_text(dir / "run.toml", text + adapt_keys);
  const auto run = run_quadevo("evolve --config " + (dir / "run.toml").string() + " --out " + (dir / "r").string() +
                               " --workers 2");
  EXPECT_EQ(run.status, 0) << run.err;
  const auto best = nlohmann::json::parse(slurp(dir / "r/best.json"));
  const auto sim = run_quadevo("simulate " + (dir / "r/best.json").string() + " --config " + (dir / "r/config.toml").string());
  EXPECT_EQ(sim.status, 0) << sim.err;
  const auto replay = nlohmann::json::parse(sim.out);
  EXPECT_EQ(replay.at("fitness").get<double>(), best.at("meta").at("result").at("fitness").get<double>());
  return replay;
}

TEST(EvolveInLoop, ExtraTerrainsAreScoredAndReplayedAsTheMean) {
  const fs::path dir = scratch_dir("in_loop_terrains");
  const auto replay = evolve_and_replay(dir, "extra_terrains = [\"course:flat(0.5m),slope:5(3m)\"]\n");
  EXPECT_NE(slurp(dir / "r/config.toml").find("extra_terrains = [\"course:flat(0.5m),slope:5(3m)\"]"), std::string::npos);
  ASSERT_EQ(replay.at("terrains").size(), 2u);
  EXPECT_EQ(replay.at("terrains")[1].at("terrain"), "course:flat(0.5m),slope:5(3m)");
  const double a = replay.at("terrains")[0].at("fitness").get<double>();
  const double b = replay.at("terrains")[1].at("fitness").get<double>();
  EXPECT_NE(a, b) << "the terrains must differ, or the mean proves nothing";
  EXPECT_DOUBLE_EQ(replay.at("fitness").get<double>(), (a + b) / 2.0);
  fs::remove_all(dir);
}

// adapt.score = "crossed": the run records the crossed score, and simulate
// replays it, with each terrain's `crossed`; the score exceeds the mean by
// one equal penalty per course not crossed.
TEST(EvolveInLoop, CrossedScoreIsRecordedAndReplayedWithEachTerrainsCrossing) {
  const fs::path dir = scratch_dir("in_loop_crossed");
  const std::string keys =
      "extra_terrains = [\"course:flat(0.2m),flat(0.3m)\", \"course:flat(0.5m),slope:5(3m)\"]\nscore = \"crossed\"\n";
  const auto replay = evolve_and_replay(dir, keys);
  const std::string sim_out = replay.dump();
  EXPECT_NE(slurp(dir / "r/config.toml").find("score = \"crossed\""), std::string::npos);
  const auto& terrains = replay.at("terrains");
  ASSERT_EQ(terrains.size(), 3u);
  double mean = 0.0;
  int uncrossed = 0;
  for (const auto& t : terrains) {
    mean += t.at("fitness").get<double>() / 3.0;
    uncrossed += t.at("crossed").get<bool>() ? 0 : 1;
  }
  EXPECT_TRUE(terrains[1].at("crossed").get<bool>()) << "0.5 m of flat ground in 6 s: " << sim_out;
  EXPECT_FALSE(terrains[0].at("crossed").get<bool>()) << "4 m in 6 s: " << sim_out;
  const double penalty = (replay.at("fitness").get<double>() - mean) / uncrossed;
  EXPECT_GT(penalty, 3000.0) << "more than three fall penalties: " << sim_out;
  // A terrain that is no course is refused, naming the key.
  std::string bad = slurp(dir / "run.toml");
  bad.replace(bad.find("\"course:flat(0.2m),flat(0.3m)\""), 30, "\"flat\"");
  write_text(dir / "bad.toml", bad);
  const auto refused = run_quadevo("evolve --config " + (dir / "bad.toml").string() + " --out " + (dir / "b").string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("adapt.extra_terrains[0]: expected a course of at least two segments"), std::string::npos)
      << refused.err;
  EXPECT_FALSE(fs::exists(dir / "b")) << "nothing written";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadevo::test
