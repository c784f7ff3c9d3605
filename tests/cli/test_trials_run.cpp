// Runs with [trials] (docs/deploy.md#trials): the same bytes for 1 and 2
// workers and after a kill and resume, best.json lists every trial's result,
// `simulate --config` replays them to the recorded score bit for bit, and bad
// trial settings stop with status 2 naming the file and the key.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_util.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;

// Two listed worlds (one in MuJoCo) and two drawn ones, scored by the worst.
const char* const kTrialsConfig =
    "seed = 5\n"
    "[bp]\nindividuals = 4\ngenerations = 2\nclones = 2\ninfections = 2\n"
    "[genome]\njoints_max = 2\nneurons_max = 2\n"
    "[episode]\nseconds = 1.0\naggregate = \"worst\"\n"
    "[trials]\nworlds = [\"nominal\", \"engine=mujoco,friction=0.6\"]\ncount = 2\n"
    "servo_torque_min = 0.7\nservo_torque_max = 1.0\ndelay_min = 0\ndelay_max = 2\ntilt_noise_max = 3.0\n";

TEST(TrialsRun, WorkersKillAndResumeGiveTheSameRunAndSimulateReplaysEveryTrial) {
  const fs::path dir = scratch_dir("trials_run");
  write_text(dir / "trials.toml", kTrialsConfig);
  const fs::path cfg = dir / "trials.toml";
  const auto one = run_quadevo("evolve --config " + cfg.string() + " --out " + (dir / "w1").string() + " --workers 1");
  ASSERT_EQ(one.status, 0) << one.err;
  const auto two = run_quadevo("evolve --config " + cfg.string() + " --out " + (dir / "w2").string() + " --workers 2");
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(without_wall_seconds(slurp(dir / "w1/generations.csv")), without_wall_seconds(slurp(dir / "w2/generations.csv")));
  EXPECT_EQ(slurp(dir / "w1/best.json"), slurp(dir / "w2/best.json"));

  // Killed after generation 1's history file, resumed with 1 worker.
  const pid_t pid = start_evolve_stopped_at(cfg, dir / "killed", "history/gen_0001.json");
  ASSERT_FALSE(HasFailure());
  ::kill(-pid, SIGKILL);
  int st = 0;
  ::waitpid(pid, &st, 0);
  const auto resumed = run_quadevo("evolve --resume " + (dir / "killed").string() + " --workers 1");
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_EQ(without_wall_seconds(slurp(dir / "killed/generations.csv")), without_wall_seconds(slurp(dir / "w1/generations.csv")));
  EXPECT_EQ(slurp(dir / "killed/best.json"), slurp(dir / "w1/best.json"));

  // best.json: the aggregate is the score, and every trial is listed.
  const auto best = nlohmann::json::parse(slurp(dir / "w1/best.json"));
  const auto& meta = best["meta"];
  EXPECT_EQ(meta["aggregate"], "worst");
  ASSERT_EQ(meta["trials"].size(), 4u);
  EXPECT_EQ(meta["trials"][0]["world"], "nominal");
  EXPECT_EQ(meta["trials"][1]["world"], "engine=mujoco,friction=0.6");
  double largest = -1e300;
  for (const auto& t : meta["trials"]) largest = std::max(largest, t["result"]["fitness"].get<double>());
  EXPECT_EQ(meta["result"]["fitness"].get<double>(), largest) << "worst: the largest f";

  // simulate --config replays every trial to the recorded scores, bit for bit.
  const auto sim = run_quadevo("simulate " + (dir / "w1/best.json").string() + " --config " + (dir / "w1/config.toml").string());
  ASSERT_EQ(sim.status, 0) << sim.err;
  const auto j = nlohmann::json::parse(sim.out);
  EXPECT_EQ(j["fitness"].get<double>(), meta["result"]["fitness"].get<double>());
  EXPECT_EQ(j["aggregate"], "worst");
  ASSERT_EQ(j["trials"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(j["trials"][i]["fitness"].get<double>(), meta["trials"][i]["result"]["fitness"].get<double>()) << i;
    EXPECT_EQ(j["trials"][i]["world"], meta["trials"][i]["world"]) << i;
    ASSERT_TRUE(j["trials"][i]["gait"].contains("stride_hz")) << "each trial has its gait measures";
  }
  // The nominal trial's gait measures are the nominal replay's.
  EXPECT_EQ(j["trials"][0]["gait"], j["nominal"]["gait"]);
  // report replays every trial too: the best's score is their aggregate, bit for bit.
  const auto rep = run_quadevo("report " + (dir / "w1").string() + " --out " + (dir / "report").string());
  ASSERT_EQ(rep.status, 0) << rep.err;
  const auto summary = nlohmann::json::parse(slurp(dir / "report/summary.json"));
  EXPECT_EQ(summary["best"]["reproduced"], true);
  EXPECT_EQ(summary["aggregate"], "worst");
  ASSERT_EQ(summary["trials"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(summary["trials"][i]["world"], meta["trials"][i]["world"]) << i;
    EXPECT_EQ(summary["trials"][i]["result"]["fitness"].get<double>(), meta["trials"][i]["result"]["fitness"].get<double>()) << i;
  }
  EXPECT_NE(slurp(dir / "report/index.html").find("<h3>Trials</h3>"), std::string::npos);
  EXPECT_EQ(j["nominal"]["fitness"].get<double>(), meta["trials"][0]["result"]["fitness"].get<double>())
      << "the nominal trial is the run's own world";
  fs::remove_all(dir);
}

// Exact racing: the same selected populations, bests and generations with
// racing on and off (all but the simulated counts: a raced result is not
// cached), and bench --from on the same checkpoint simulates fewer samples with it.
TEST(TrialsRun, RacingSelectsTheSamePopulationsAndSimulatesLess) {
  const fs::path dir = scratch_dir("trials_racing");
  const std::string config = std::string(kTrialsConfig);
  write_text(dir / "on.toml", config);
  std::string off = config;
  off.replace(off.find("aggregate = \"worst\"\n"), 20, "aggregate = \"worst\"\nracing = false\n");
  write_text(dir / "off.toml", off);
  for (const char* name : {"on", "off"}) {
    const auto r = run_quadevo("evolve --config " + (dir / (std::string(name) + ".toml")).string() + " --out " +
                               (dir / name).string() + " --workers 2");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_EQ(slurp(dir / "on/best.json"), slurp(dir / "off/best.json"));
  // generations.csv without simulated (the 12th column) and wall_seconds (the last).
  auto without_counts = [](const std::string& csv) {
    std::istringstream in(csv);
    std::string out;
    for (std::string line; std::getline(in, line);) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      for (std::size_t c = 0; c + 1 < f.size(); ++c)
        if (c != 11) out += f[c] + ",";
      out += "\n";
    }
    return out;
  };
  EXPECT_EQ(without_counts(slurp(dir / "on/generations.csv")), without_counts(slurp(dir / "off/generations.csv")));
  auto population = [](const fs::path& run) {
    auto j = nlohmann::json::parse(slurp(run / "checkpoint.json"));
    return j["population"].dump();
  };
  EXPECT_EQ(population(dir / "on"), population(dir / "off"));
  EXPECT_LE(fs::file_size(dir / "on/phenotypes.bin"), fs::file_size(dir / "off/phenotypes.bin")) << "raced results are not cached";

  // The generation after the last checkpoint, timed on the same population both ways.
  auto bench = [&](const char* racing) {
    const auto r = run_quadevo("bench --json --workers 2 --individuals 4 --from " + (dir / "off").string() + " --racing " + racing);
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(r.out.empty() ? "{}" : r.out);
  };
  const auto with = bench("on"), without = bench("off");
  EXPECT_EQ(with["generation_racing"], true);
  EXPECT_EQ(without["generation_racing"], false);
  EXPECT_EQ(with["generation_evaluations"], without["generation_evaluations"]) << "the same episodes requested";
  EXPECT_LT(with["generation_samples"].get<long>(), without["generation_samples"].get<long>()) << "racing stopped some trials";
  // --trials off: the same population's generation in the nominal world, re-scored there first.
  const auto r = run_quadevo("bench --json --workers 2 --individuals 4 --from " + (dir / "off").string() + " --trials off");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto nominal = nlohmann::json::parse(r.out);
  EXPECT_EQ(nominal["generation_racing"], false);
  EXPECT_NE(nominal["generation_source"].get<std::string>().find("without its trials"), std::string::npos);
  EXPECT_LT(nominal["generation_samples"].get<long>(), with["generation_samples"].get<long>()) << "one world, not four";
  fs::remove_all(dir);
}

TEST(TrialsRun, BadTrialSettingsStopWithStatusTwoNamingTheKey) {
  const fs::path dir = scratch_dir("trials_bad");
  const std::string base = "[bp]\nindividuals = 2\ngenerations = 1\n[episode]\nseconds = 0.2\n";
  const struct {
    std::string text, must_say;
  } cases[] = {
      {base + "[trials]\ncount = 2\nmass_min = 0.5\n", "trials.mass_min"},
      {base + "[trials]\ncount = 2\nfriction_min = 1.2\nfriction_max = 0.8\n", "trials.friction_max: expected at least trials.friction_min"},
      {base + "[trials]\nfriction_min = 0.5\n", "trials.count: expected K >= 1"},
      {base + "[trials]\nworlds = [\"engine=bullet\"]\n", "trials.worlds[0]: engine"},
      {base + "[trials]\ncount = 1\nengines = [\"bullet\"]\n", "trials.engines[0]"},
      {base + "[trials]\nworlds = [\"gravity=2\"]\n", "trials.worlds[0]: gravity"},
      {base + "[trials]\ncount = -1\n", "trials.count"},
      {base.substr(0, base.find("[episode]")) + "[episode]\naggregate = \"median\"\n[trials]\ncount = 1\n", "episode.aggregate"},
  };
  int i = 0;
  for (const auto& c : cases) {
    const fs::path file = dir / ("bad" + std::to_string(i++) + ".toml");
    write_text(file, c.text);
    const auto r = run_quadevo("evolve --config " + file.string() + " --out " + (dir / "run").string());
    EXPECT_EQ(r.status, 2) << c.text << r.err;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.must_say), std::string::npos) << c.text << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "run")) << "refused before the run starts";
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadevo::test
