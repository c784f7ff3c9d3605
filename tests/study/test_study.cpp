// quadevo study: a tiny grid end to end, a resume after SIGKILL that ends with
// the bytes of an uninterrupted study, bad study files, and summary values
// checked against the run files they come from.
#include <gtest/gtest.h>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>


#include <nlohmann/json.hpp>

#include "cli/cli_util.hpp"
#include "report/analysis.hpp"
#include "study/study.hpp"
#include "study/rank_test.hpp"
#include "study/summary.hpp"
#include "study/summary_figures.hpp"
#include "study/summary_tables.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;

const char* kTinyStudy =
    "name = \"tiny\"\n"
    "seeds = [1, 2]\n"
    "[[group]]\nname = \"flat\"\npreset = \"quick\"\n"
    "[group.set]\nbp.individuals = 4\nbp.generations = 2\nbp.clones = 2\nbp.infections = 2\nepisode.seconds = 1.0\n"
    "[[group]]\nname = \"rough\"\npreset = \"quick\"\nseeds = [3]\n"
    "[group.set]\n\"bp.individuals\" = 4\nbp.generations = 2\nbp.clones = 2\nepisode.terrain = \"rough\"\n"
    "episode.seconds = 1.0\n";

// A file without its wall_seconds column (the one column that differs between identical runs).
std::string without_column(const fs::path& p, const std::string& column) {
  std::istringstream in(slurp(p));
  std::string line, out;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) header.push_back(c);
  }
  const auto at = std::find(header.begin(), header.end(), column) - header.begin();
  auto drop = [&](const std::string& l) {
    std::stringstream ss(l);
    std::string c, o;
    for (int i = 0; std::getline(ss, c, ','); ++i)
      if (i != at) o += c + ",";
    return o + "\n";
  };
  out += drop(line);
  while (std::getline(in, line)) out += drop(line);
  return out;
}

const std::vector<std::string> kCells = {"flat-s1", "rough-s3", "flat-s2"};

void expect_same_study(const fs::path& a, const fs::path& b) {
  for (const auto& cell : kCells) {
    SCOPED_TRACE(cell);
    const fs::path ra = a / "runs" / cell, rb = b / "runs" / cell;
    EXPECT_EQ(without_column(ra / "generations.csv", "wall_seconds"), without_column(rb / "generations.csv", "wall_seconds"));
    EXPECT_EQ(slurp(ra / "best.json"), slurp(rb / "best.json"));
    EXPECT_EQ(slurp(ra / "phenotypes.bin"), slurp(rb / "phenotypes.bin"));
    auto without_workers = [](std::string text) { return text.erase(text.find("workers = "), text.find('\n', text.find("workers = ")) - text.find("workers = ")); };
    EXPECT_EQ(without_workers(slurp(ra / "config.toml")), without_workers(slurp(rb / "config.toml")));
  }
}

TEST(Study, RunsEveryCellAndSummarizesFromTheRunFiles) {
  const fs::path dir = scratch_dir("study_tiny");
  write_text(dir / "tiny.toml", kTinyStudy);
  const auto r = run_quadevo("study " + (dir / "tiny.toml").string() + " --out " + (dir / "s").string() + " --workers 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("3 of 3 runs done"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("flat-s2 gen 2/2"), std::string::npos) << "the progress line names the run and its generation";
  for (const auto& cell : kCells) EXPECT_TRUE(fs::exists(dir / "s/runs" / cell / "best.json")) << cell;
  // Each cell is an ordinary run: its config is the preset with the group's keys and the seed.
  const std::string cfg = slurp(dir / "s/runs/rough-s3/config.toml");
  EXPECT_EQ(cfg.find("seed = 3  #"), cfg.find("seed = "));
  EXPECT_NE(cfg.find("individuals = 4 "), std::string::npos);
  EXPECT_NE(cfg.find("terrain = \"rough\""), std::string::npos);

  const auto s = run_quadevo("study summarize " + (dir / "s").string());
  ASSERT_EQ(s.status, 0) << s.err;
  const std::vector<SummaryRow> rows = parse_summary_csv(slurp(dir / "s/summary.csv"), "summary.csv");
  ASSERT_EQ(rows.size(), 3u);
  for (const SummaryRow& row : rows) {
    SCOPED_TRACE(row.run);
    const fs::path run = dir / "s/runs" / row.run;
    const auto best = nlohmann::json::parse(slurp(run / "best.json"));
    const auto ckpt = nlohmann::json::parse(slurp(run / "checkpoint.json"));
    EXPECT_EQ(row.status, "finished");
    EXPECT_EQ(row.generations_done, 2);
    EXPECT_EQ(row.best_fitness, best["meta"]["result"]["fitness"].get<double>()) << "the replay is the episode evolve scored";
    EXPECT_EQ(row.distance, best["meta"]["result"]["distance"].get<double>());
    EXPECT_EQ(row.joints, static_cast<int>(best["joints"].size()));
    EXPECT_EQ(row.episodes, ckpt["total_evaluations"].get<std::int64_t>());
    EXPECT_EQ(row.simulated, ckpt["total_simulated"].get<std::int64_t>());
    EXPECT_EQ(row.cost_neurons, row.total_neurons / 24.0);
    // The gait measures are simulate's of the same replay; an ODE run's best is replayed in MuJoCo.
    const std::string genome = (run / "best.json").string(), config = (run / "config.toml").string();
    const auto sim = run_quadevo("simulate " + genome + " --config " + config);
    ASSERT_EQ(sim.status, 0) << sim.err;
    const auto gait = nlohmann::json::parse(sim.out)["gait"];
    ASSERT_TRUE(row.stride_hz && row.duty_factor && row.slip_share);
    EXPECT_EQ(*row.stride_hz, gait["stride_hz"].get<double>());
    EXPECT_EQ(*row.duty_factor, gait["duty_factor"].get<double>());
    EXPECT_EQ(*row.slip_share, gait["slip_share"].get<double>());
    if (gait["cost_of_transport"].is_null()) EXPECT_FALSE(row.cost_of_transport);
    else EXPECT_EQ(row.cost_of_transport.value_or(-1.0), gait["cost_of_transport"].get<double>());
    EXPECT_EQ(row.engine, "ode");
    EXPECT_FALSE(row.ode_distance);
    const auto mujoco = run_quadevo("simulate " + genome + " --config " + config + " --engine mujoco");
    ASSERT_EQ(mujoco.status, 0) << mujoco.err;
    ASSERT_TRUE(row.mujoco_distance && row.mujoco_fell);
    EXPECT_EQ(*row.mujoco_distance, nlohmann::json::parse(mujoco.out)["distance"].get<double>());
    EXPECT_FALSE(row.battery_distance[0]) << "the transfer cases run only with the study's battery = true";
    EXPECT_FALSE(transfer_cases_kept(row));
  }
  EXPECT_EQ(rows[1].terrain.rfind("rough", 0), 0u);
  // The markdown is a function of the csv alone.
  EXPECT_EQ(summary_markdown(rows, "Study tiny"), slurp(dir / "s/summary.md"));
  EXPECT_TRUE(fs::exists(dir / "s/index.html"));
  EXPECT_TRUE(fs::exists(dir / "s/figures/fitness_flat.csv"));

  // Figs. 10 and 11 of every best: the pitch of its replay after the
  // transient (its last 3 s, every other sample) and the section maxima whose
  // return map gives pitch_return_slope; simulate's trace is the reference.
  std::vector<BestTilt> tilts;
  ASSERT_EQ(summarize_study(dir / "s", &tilts).size(), rows.size());
  ASSERT_EQ(tilts.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(rows[i].run);
    const fs::path run = dir / "s/runs" / rows[i].run, trace = dir / (rows[i].run + "-trace.csv");
    ASSERT_EQ(run_quadevo("simulate " + (run / "best.json").string() + " --config " + (run / "config.toml").string() +
                          " --trace " + trace.string())
                  .status,
              0);
    std::istringstream in(slurp(trace));
    std::string line;
    std::getline(in, line);
    std::size_t column = 0;
    for (std::size_t at = 0; line.substr(at, line.find(',', at) - at) != "pitch"; at = line.find(',', at) + 1) ++column;
    std::vector<double> pitch;
    while (std::getline(in, line)) {
      std::size_t at = 0;
      for (std::size_t c = 0; c < column; ++c) at = line.find(',', at) + 1;
      pitch.push_back(std::stod(line.substr(at, line.find(',', at) - at)));
    }
    ASSERT_EQ(pitch.size(), 100u);  // 1 s at 10 ms
    const std::size_t transient = 30;  // min(2 s, 30 % of the episode)
    std::vector<double> want;
    for (std::size_t k = transient; k < pitch.size(); k += 2) want.push_back(pitch[k] * 180.0 / M_PI);
    EXPECT_EQ(tilts[i].run, rows[i].run);
    EXPECT_NEAR(tilts[i].from, 0.3, 1e-12);
    EXPECT_EQ(tilts[i].dt, 0.02);
    ASSERT_EQ(tilts[i].pitch_deg.size(), want.size());
    for (std::size_t k = 0; k < want.size(); ++k) EXPECT_NEAR(tilts[i].pitch_deg[k], want[k], 1e-9) << k;
    const std::vector<report::Peak> peaks =
        report::section_maxima(std::vector<double>(pitch.begin() + transient, pitch.end()), 0.01);
    ASSERT_EQ(tilts[i].maxima_deg.size(), peaks.size());
    for (std::size_t k = 0; k < peaks.size(); ++k) EXPECT_NEAR(tilts[i].maxima_deg[k], peaks[k].value * 180.0 / M_PI, 1e-9);
    std::vector<report::Peak> in_deg = peaks;
    for (report::Peak& p : in_deg) p.value *= 180.0 / M_PI;
    const auto fit = report::fit_return_map(in_deg);
    EXPECT_EQ(fit.has_value() && std::isfinite(fit->slope), rows[i].pitch_return_slope.has_value());
    if (fit && rows[i].pitch_return_slope) EXPECT_NEAR(fit->slope, *rows[i].pitch_return_slope, 1e-9);
  }
  const std::string tilt_csv = slurp(dir / "s/figures/tilt_flat.csv");
  EXPECT_EQ(tilt_csv.substr(0, tilt_csv.find('\n')), "t_s,flat-s1.pitch_deg,flat-s2.pitch_deg");
  EXPECT_TRUE(fs::exists(dir / "s/figures/return_rough.csv"));
  EXPECT_TRUE(fs::exists(dir / "s/figures/stability.gp"));
  if (fs::exists(dir / "s/figures/stability.svg")) {  // gnuplot is there
    EXPECT_FALSE(fs::exists(dir / "s/figures/stability.png")) << "an SVG alone";
    EXPECT_NE(slurp(dir / "s/index.html").find("figures/stability.svg"), std::string::npos);
  }

  // Running it again refuses; a resume of a finished study changes nothing.
  const auto again = run_quadevo("study " + (dir / "tiny.toml").string() + " --out " + (dir / "s").string());
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("study --resume"), std::string::npos) << again.err;
  const std::string before = slurp(dir / "s/runs/flat-s1/generations.csv");
  ASSERT_EQ(run_quadevo("study --resume " + (dir / "s").string()).status, 0);
  EXPECT_EQ(slurp(dir / "s/runs/flat-s1/generations.csv"), before);

  // A group whose runs are deleted (to be run again) leaves no figure data behind.
  fs::remove_all(dir / "s/runs/flat-s1");
  fs::remove_all(dir / "s/runs/flat-s2");
  ASSERT_EQ(run_quadevo("study summarize " + (dir / "s").string()).status, 0);
  EXPECT_FALSE(fs::exists(dir / "s/figures/fitness_flat.csv"));
  EXPECT_FALSE(fs::exists(dir / "s/figures/structure_flat.csv"));
  EXPECT_TRUE(fs::exists(dir / "s/figures/fitness_rough.csv"));
  fs::remove_all(dir);
}

// Run `quadevo study FILE --out OUT --workers N` until the write_file_atomic
// hook stops it at `stop_at` (a path under OUT), then kill it there.
void kill_study_at(const fs::path& file, const fs::path& out, const std::string& stop_at, const char* workers) {
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setpgid(0, 0);
    ::setenv("QUADEVO_TEST_STOP_AT", stop_at.c_str(), 1);
    std::freopen("/dev/null", "w", stderr);
    const std::string f = file.string(), o = out.string();
    ::execl(QUADEVO_BINARY, QUADEVO_BINARY, "study", f.c_str(), "--out", o.c_str(), "--workers", workers,
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int st = 0;
  ASSERT_EQ(::waitpid(pid, &st, WUNTRACED), pid);  // a hang is left to ctest's TIMEOUT
  ASSERT_TRUE(WIFSTOPPED(st)) << "the study never got to " << stop_at << " (status " << st << ")";
  ::kill(-pid, SIGKILL);
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &st, 0);
}

TEST(Study, TimeLeftIsTheMedianOfTheGroupsFinishedRuns) {
  // One slow run (the machine was shared) does not move the estimate of the rest.
  EXPECT_EQ(expected_run_seconds({400, 6000, 500}, {400, 6000, 500, 90}, 1), 500);
  EXPECT_EQ(expected_run_seconds({400, 600}, {400, 600, 5}, 1), 500) << "an even count takes the middle two";
  EXPECT_EQ(expected_run_seconds({}, {100, 300, 200}, 1), 200) << "a group with no finished run takes every group's";
  EXPECT_EQ(expected_run_seconds({}, {}, 42), 42) << "no run finished: the current run's projection";
}

TEST(Study, KilledAtAKnownPointAndResumedEqualsUninterrupted) {
  const fs::path dir = scratch_dir("study_kill");
  write_text(dir / "tiny.toml", kTinyStudy);
  ASSERT_EQ(run_quadevo("study " + (dir / "tiny.toml").string() + " --out " + (dir / "whole").string()).status, 0);
  // Kill inside the second run (after its first generation) and inside the third.
  for (const std::string& kill_after : {std::string("runs/rough-s3/history/gen_0001.json"),
                                        std::string("runs/flat-s2/history/gen_0000.json")}) {
    SCOPED_TRACE(kill_after);
    const fs::path out = dir / "killed";
    fs::remove_all(out);
    ASSERT_NO_FATAL_FAILURE(kill_study_at(dir / "tiny.toml", out, kill_after, "2"));
    ASSERT_TRUE(fs::exists(out / kill_after));
    ASSERT_FALSE(fs::exists(out / "runs/flat-s2/history/gen_0002.json")) << "killed after the end";
    const auto resumed = run_quadevo("study --resume " + out.string() + " --workers 1");
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    expect_same_study(out, dir / "whole");
  }
  fs::remove_all(dir);
}

// `study status` on a study stopped inside its second run: each cell's state
// and last generation as its files say, the time left as the rule gives it
// from those files, and after the resume every run finished with none left.
TEST(Study, StatusReadsEachCellsStateAndTheTimeLeftFromTheRunFiles) {
  const fs::path dir = scratch_dir("study_status");
  write_text(dir / "tiny.toml", kTinyStudy);
  const fs::path out = dir / "stopped";
  // Killed once rough-s3's generation 1 is written.
  ASSERT_NO_FATAL_FAILURE(kill_study_at(dir / "tiny.toml", out, "runs/rough-s3/history/gen_0002.json", "1"));

  // The last row of a run's generations.csv: (generation, wall seconds, episodes requested so far).
  struct Last { int generation = -1; double wall = 0; std::int64_t requested = 0; };
  auto last_row = [](const fs::path& run) {
    Last l;
    std::istringstream in(slurp(run / "generations.csv"));
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
      l.generation = std::stoi(f[0]);
      l.requested += std::stoll(f[10]);
      l.wall = std::stod(f[13]);
    }
    return l;
  };
  const Last flat1 = last_row(out / "runs/flat-s1"), rough3 = last_row(out / "runs/rough-s3");
  ASSERT_EQ(flat1.generation, 2);
  ASSERT_EQ(rough3.generation, 1) << "stopped before its last generation, after its first";

  const auto r = run_quadevo("study status " + out.string() + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["study"], "tiny");
  EXPECT_EQ(j["runs"], 3);
  EXPECT_EQ(j["finished"], 1);
  ASSERT_EQ(j["cells"].size(), 3u);
  const auto& cells = j["cells"];
  EXPECT_EQ(cells[0]["name"], "flat-s1");
  EXPECT_EQ(cells[0]["state"], "finished");
  EXPECT_EQ(cells[0]["generation"], 2);
  EXPECT_DOUBLE_EQ(cells[0]["wall_seconds"].get<double>(), flat1.wall);
  EXPECT_EQ(cells[1]["name"], "rough-s3");
  EXPECT_EQ(cells[1]["state"], "unfinished");
  EXPECT_EQ(cells[1]["generation"], rough3.generation);
  EXPECT_EQ(cells[1]["progress"], "gen 1/2");
  EXPECT_EQ(cells[2]["name"], "flat-s2");
  EXPECT_EQ(cells[2]["state"], "not started");
  EXPECT_EQ(cells[2]["generation"], -1);
  EXPECT_DOUBLE_EQ(cells[1]["done"].get<double>(), 0.5);
  // rough-s3 at its own pace (half done in rough3.wall seconds); flat-s2 the
  // median of its group's finished runs, flat-s1's alone.
  EXPECT_NEAR(j["seconds_left"].get<double>(), rough3.wall + flat1.wall, 1e-9);

  const auto text = run_quadevo("study status " + out.string());
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("1 of 3 runs finished"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("unfinished: rough-s3"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("next: flat-s2"), std::string::npos) << text.out;

  ASSERT_EQ(run_quadevo("study --resume " + out.string() + " --workers 1").status, 0);
  const auto done = nlohmann::json::parse(run_quadevo("study status " + out.string() + " --json").out);
  EXPECT_EQ(done["finished"], 3);
  EXPECT_EQ(done["seconds_left"], 0.0);
  for (const auto& c : done["cells"]) EXPECT_EQ(c["state"], "finished");

  const auto bad = run_quadevo("study status " + (dir / "no-such-study").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("no-such-study"), std::string::npos) << bad.err;
  fs::remove_all(dir);
}

// Two optimisers on one terrain: the comparison table tests the bacterial
// group against the other, the figure's last point is the median of the runs'
// best, and episodes to a walking gait agree with the run's history.
TEST(Study, ComparesOptimisersOnEqualBudgetsFromTheRunFiles) {
  const fs::path dir = scratch_dir("study_optimisers");
  const std::string common =
      "bp.individuals = 4\nbp.generations = 1000\nbp.budget = 40\nbp.clones = 2\nbp.infections = 2\n"
      "genome.joints_max = 2\nepisode.seconds = 1.0\n";
  write_text(dir / "o.toml", "name = \"o\"\nseeds = [1, 2, 3]\n"
                             "[[group]]\nname = \"bp\"\npreset = \"quick\"\n[group.set]\nbp.algorithm = \"bacterial\"\n" +
                                 common + "[[group]]\nname = \"rs\"\npreset = \"quick\"\n[group.set]\n"
                                          "bp.algorithm = \"random\"\n" + common);
  const auto r = run_quadevo("study " + (dir / "o.toml").string() + " --out " + (dir / "s").string() + " --workers 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("rs-s3 episodes "), std::string::npos) << "a budget run's progress is in episodes: " << r.err;
  EXPECT_NE(r.err.find("/40 (gen "), std::string::npos) << r.err;
  ASSERT_EQ(run_quadevo("study summarize " + (dir / "s").string()).status, 0);
  const std::vector<SummaryRow> rows = parse_summary_csv(slurp(dir / "s/summary.csv"), "summary.csv");
  ASSERT_EQ(rows.size(), 6u);
  std::vector<double> bp, rs;
  for (const SummaryRow& row : rows) {
    SCOPED_TRACE(row.run);
    EXPECT_EQ(row.status, "finished");
    EXPECT_EQ(row.budget, 40);
    EXPECT_LE(row.episodes, 40);
    EXPECT_EQ(row.algorithm, row.group == "bp" ? "bacterial" : "random");
    (row.group == "bp" ? bp : rs).push_back(row.best_fitness);
    // Episodes to a walking gait, recounted from generations.csv and history/.
    std::istringstream csv(slurp(dir / "s/runs" / row.run / "generations.csv"));
    std::string line;
    std::getline(csv, line);
    std::optional<std::int64_t> walked;
    std::int64_t episodes = 0;
    while (!walked && std::getline(csv, line)) {
      const int generation = std::stoi(line.substr(0, line.find(',')));
      episodes += std::stoll(line.substr(line.find(',') + 1));
      char name[32];
      std::snprintf(name, sizeof name, "gen_%04d.json", generation);
      const auto result = nlohmann::json::parse(slurp(dir / "s/runs" / row.run / "history" / name))["meta"]["result"];
      if (!result["fell"].get<bool>() && !result["diverged"].get<bool>() && result["distance"].get<double>() >= 0.2)
        walked = episodes;
    }
    EXPECT_EQ(row.episodes_to_walk, walked);
  }
  // The figure's curve ends at the median of the best of the three runs.
  for (const auto& [group, best] : {std::pair{std::string("bp"), bp}, std::pair{std::string("rs"), rs}}) {
    const std::string fig = slurp(dir / "s/figures" / ("fitness_" + group + ".csv"));
    const std::string last = fig.substr(fig.rfind('\n', fig.size() - 2) + 1);
    std::vector<double> sorted = best;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::stod(last.substr(last.find(',') + 1)), sorted[1]) << group << ": " << last;
    EXPECT_EQ(last.substr(last.rfind(',') + 1), "3\n") << "all three runs count at the end";
  }
  // U against bacterial, counted pair by pair.
  double u = 0.0;
  for (double a : bp)
    for (double b : rs) u += a < b ? 1.0 : a == b ? 0.5 : 0.0;
  const summary::Table t = summary::optimiser_table(rows);
  ASSERT_EQ(t.size(), 3u);
  auto column = [&](const std::string& name) {
    const auto at = std::find(t[0].begin(), t[0].end(), name);
    EXPECT_NE(at, t[0].end()) << name;
    return static_cast<std::size_t>(at - t[0].begin());
  };
  const std::size_t u_col = column("U against bacterial"), p_col = column("p (two-sided)");
  EXPECT_EQ(t[1][1], "bp");
  EXPECT_EQ(t[1][u_col], "–") << "no test of the reference against itself";
  EXPECT_EQ(t[2][1], "rs");
  EXPECT_EQ(t[2][column("replayed in ODE: distance (m), falls")], "–") << "an ODE search is not replayed in ODE";
  char u_text[32];
  std::snprintf(u_text, sizeof u_text, "%.1f of 9", u);
  EXPECT_EQ(t[2][u_col], u_text);
  EXPECT_EQ(t[2][p_col].rfind(" (exact)"), t[2][p_col].size() - 8) << t[2][p_col];
  EXPECT_DOUBLE_EQ(std::stod(t[2][p_col]), std::round(mann_whitney(bp, rs).p * 1000) / 1000);
  const std::string md = slurp(dir / "s/summary.md");
  EXPECT_NE(md.find("## Optimisers"), std::string::npos);
  const std::string claims = md.substr(md.find("## The paper's findings"), md.find("## Runs") - md.find("## The paper's findings"));
  EXPECT_EQ(claims.find("| rs |"), std::string::npos) << "the paper's claims are about Bacterial Programming";
  EXPECT_NE(claims.find("| bp |"), std::string::npos);
  fs::remove_all(dir);
}

// world.robot in a group's set is relative to the study file's folder, so the
// study reads the same from any working directory (and so does its summary).
TEST(Study, FilePathsInSetAreRelativeToTheStudyFile) {
  const fs::path dir = scratch_dir("study_paths");
  std::string robot = slurp(fs::path(QUADEVO_SOURCE_DIR) / "robots/paper-quadruped.toml");
  const std::string name = "name = \"paper-quadruped\"";
  robot.replace(robot.find(name), name.size(), "name = \"next-to-the-study\"");
  fs::create_directories(dir / "files");
  write_text(dir / "files/r.toml", robot);
  write_text(dir / "files/s.toml",
             "seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\n[group.set]\nbp.individuals = 2\n"
             "bp.generations = 0\nepisode.seconds = 0.5\nworld.robot = \"r.toml\"\n"
             "[[group]]\nname = \"b\"\npreset = \"quick\"\n[group.set]\nbp.individuals = 2\n"
             "bp.generations = 0\nepisode.seconds = 0.5\nbp.structure = \"st.json\"\ngenome.joints_max = 3\n");
  fs::copy_file(fs::path(QUADEVO_SOURCE_DIR) / "configs/structures/paper-rough.json", dir / "files/st.json");
  const auto r = run_quadevo("study " + (dir / "files/s.toml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(dir / "out/runs/a-s1/config.toml").find("name = \"next-to-the-study\""), std::string::npos)
      << "the run embeds the robot next to the study file";
  EXPECT_EQ(slurp(dir / "out/runs/b-s1/bp_structure.json"), slurp(dir / "files/st.json")) << "bp.structure next to the study file";
  ASSERT_EQ(run_quadevo("study summarize " + (dir / "out").string()).status, 0);
  fs::remove_all(dir);
}

// seed_from: a curriculum. Each run of the later group starts from the best
// genome of the earlier group's run with the same seed, copied into the run.
TEST(Study, SeedFromStartsEachRunFromTheEarlierGroupsBestOfTheSameSeed) {
  const fs::path dir = scratch_dir("study_seed_from");
  write_text(dir / "c.toml",
             "seeds = [1, 2]\n"
             "[[group]]\nname = \"first\"\npreset = \"quick\"\n[group.set]\nbp.individuals = 3\nbp.generations = 1\n"
             "bp.clones = 2\nepisode.seconds = 0.5\n"
             "[[group]]\nname = \"next\"\npreset = \"quick\"\nseed_from = \"first\"\ndescription = \"on 5 degrees, from first\"\n[group.set]\nbp.individuals = 3\n"
             "bp.generations = 1\nbp.clones = 2\nepisode.seconds = 0.5\nepisode.terrain = \"slope:5\"\n");
  const auto r = run_quadevo("study " + (dir / "c.toml").string() + " --out " + (dir / "s").string() + " --workers 2");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* seed : {"1", "2"}) {
    SCOPED_TRACE(seed);
    const fs::path next = dir / "s/runs" / (std::string("next-s") + seed);
    EXPECT_EQ(slurp(next / "seed_genome.json"), slurp(dir / "s/runs" / (std::string("first-s") + seed) / "best.json"));
    EXPECT_NE(slurp(next / "config.toml").find("seed_genome = \"seed_genome.json\""), std::string::npos);
  }
  EXPECT_NE(slurp(dir / "s/runs/next-s1/seed_genome.json"), slurp(dir / "s/runs/next-s2/seed_genome.json"))
      << "each seed starts from its own seed's best";
  // The summary says where each run started, and what its group is.
  ASSERT_EQ(run_quadevo("study summarize " + (dir / "s").string()).status, 0);
  const std::vector<SummaryRow> rows = parse_summary_csv(slurp(dir / "s/summary.csv"), "summary.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].seed_from, "");
  EXPECT_EQ(rows[1].group, "next");
  EXPECT_EQ(rows[1].seed_from, "first");
  EXPECT_EQ(rows[1].description, "on 5 degrees, from first");
  EXPECT_NE(slurp(dir / "s/summary.md").find("- **next**: on 5 degrees, from first; each run starts from the best of first's run"),
            std::string::npos);
  fs::remove_all(dir);
}

// Every study file shipped in studies/ reads, and the files it names exist.
TEST(Study, ShippedStudyFilesReadAndNameExistingFiles) {
  int read = 0;
  for (const auto& e : fs::directory_iterator(fs::path(QUADEVO_SOURCE_DIR) / "studies")) {
    if (e.path().extension() != ".toml") continue;
    SCOPED_TRACE(e.path().string());
    Study study;
    ASSERT_NO_THROW(study = load_study_file(e.path()));
    for (const StudyGroup& g : study.groups)
      for (const RunConfig& c : g.cells) {
        if (!c.bp.seed_genome.empty()) EXPECT_TRUE(fs::is_regular_file(c.bp.seed_genome)) << g.name << ": " << c.bp.seed_genome;
        // adapt.library too is relative to the study file's folder (studies/handover.toml).
        if (!c.adapt.library.empty()) EXPECT_TRUE(fs::is_regular_file(c.adapt.library)) << g.name << ": " << c.adapt.library;
        if (c.bp.algorithm == "cmaes" && c.cmaes.structure != "paper")
          EXPECT_TRUE(fs::is_regular_file(c.cmaes.structure)) << g.name << ": " << c.cmaes.structure;
      }
    ++read;
  }
  EXPECT_GE(read, 5);
}

struct BadStudy {
  const char* text;
  const char* must_say;
};

// `stage`: every cell of stage 0 runs before any of stage 1; within a stage,
// seed by seed as before.
TEST(Study, StagesRunInOrderAndSeedBySeedWithin) {
  const Study study = parse_study(
      "seeds = [1, 2]\n"
      "[[group]]\nname = \"slope\"\npreset = \"quick\"\nstage = 1\nseed_from = \"flat\"\n"
      "[[group]]\nname = \"flat\"\npreset = \"quick\"\n"
      "[[group]]\nname = \"rough\"\npreset = \"quick\"\n",
      "s.toml", fs::path("."));
  std::vector<std::string> names;
  for (const StudyCell& c : study_cells(study, "out")) names.push_back(c.name);
  EXPECT_EQ(names, (std::vector<std::string>{"flat-s1", "rough-s1", "flat-s2", "rough-s2", "slope-s1", "slope-s2"}));
}

// battery = true: each best is also replayed in the five battery cases of
// the transfer bar, with the distances `quadevo robustness --seeds 1` gives.
TEST(Study, BatteryReplaysEachBestInTheTransferCases) {
  const fs::path dir = scratch_dir("study_battery");
  write_text(dir / "b.toml",
             "name = \"battery\"\nseeds = [1]\nbattery = true\n[[group]]\nname = \"flat\"\npreset = \"quick\"\n"
             "[group.set]\nbp.individuals = 4\nbp.generations = 1\nbp.clones = 2\nbp.infections = 2\nepisode.seconds = 2.0\n");
  ASSERT_EQ(run_quadevo("study " + (dir / "b.toml").string() + " --out " + (dir / "s").string() + " --workers 2").status, 0);
  const auto s = run_quadevo("study summarize " + (dir / "s").string());
  ASSERT_EQ(s.status, 0) << s.err;
  const std::vector<SummaryRow> rows = parse_summary_csv(slurp(dir / "s/summary.csv"), "summary.csv");
  ASSERT_EQ(rows.size(), 1u);
  const fs::path run = dir / "s/runs/flat-s1";
  const auto rob = run_quadevo("robustness " + (run / "best.json").string() + " --config " + (run / "config.toml").string() +
                               " --seeds 1");
  ASSERT_EQ(rob.status, 0) << rob.err;
  std::map<std::string, nlohmann::json> cases;
  const nlohmann::json report = nlohmann::json::parse(rob.out);
  for (const auto& c : report["cases"]) cases[c["name"].get<std::string>()] = c;
  for (std::size_t k = 0; k < kBatteryCases.size(); ++k) {
    SCOPED_TRACE(kBatteryCases[k]);
    ASSERT_TRUE(cases.count(kBatteryCases[k]));
    ASSERT_TRUE(rows[0].battery_distance[k] && rows[0].battery_fell[k]);
    EXPECT_EQ(*rows[0].battery_distance[k], cases[kBatteryCases[k]]["distance_mean"].get<double>());
    EXPECT_EQ(*rows[0].battery_fell[k], cases[kBatteryCases[k]]["falls"].get<int>() + cases[kBatteryCases[k]]["diverged"].get<int>() > 0);
  }
  EXPECT_TRUE(transfer_cases_kept(rows[0]));
  EXPECT_NE(slurp(dir / "s/summary.md").find("## Transfer"), std::string::npos);
  EXPECT_EQ(summary_markdown(rows, "Study battery"), slurp(dir / "s/summary.md"));
  fs::remove_all(dir);
}

// The transfer table counts per group, with the 70 % rule of the other engine.
TEST(StudySummary, TransferTableCountsTheCasesEachBestKeepsWalkingIn) {
  auto row = [](double own, double other, std::array<double, 5> cases) {
    SummaryRow r;
    r.group = "g";
    r.status = "finished";
    r.generations_done = 1;
    r.engine = "ode";
    r.distance = own;
    r.mujoco_distance = other;
    r.mujoco_fell = false;
    for (std::size_t k = 0; k < 5; ++k) {
      r.battery_distance[k] = cases[k];
      r.battery_fell[k] = false;
    }
    return r;
  };
  std::vector<SummaryRow> rows = {
      row(4.0, 4.0, {4.0, 4.0, 4.0, 4.0, 4.0}),  // keeps walking in all 6
      row(4.0, 2.5, {4.0, 4.0, 4.0, 4.0, 2.7}),  // other engine: walks, but 62 % of its distance; tilt noise 67 %
      row(1.0, 4.0, {4.0, 4.0, 4.0, 4.0, 4.0}),  // does not walk in its own world: keeps none
  };
  rows[0].battery_fell[1] = true;  // fell with weak servos: 5 of 6
  EXPECT_EQ(transfer_cases_kept(rows[0]), 5);
  EXPECT_EQ(transfer_cases_kept(rows[1]), 4);
  EXPECT_EQ(transfer_cases_kept(rows[2]), 0);
  const summary::Table t = summary::transfer_table(rows);
  ASSERT_EQ(t.size(), 2u);
  const std::vector<std::string> expected = {"g", "3", "2 of 3", "3 of 3", "2 of 3", "1 of 3", "2 of 3", "2 of 3", "1 of 3",
                                             "1 of 3", "1 of 3"};
  EXPECT_EQ(t[1], expected);
  SummaryRow none;
  none.group = "g";
  EXPECT_TRUE(summary::transfer_table({none}).size() == 1u) << "no row without the replays";
  // An unfinished run's best is not yet its answer: it is left out of the counts.
  SummaryRow unfinished = rows[0];
  unfinished.status = "unfinished";
  std::vector<SummaryRow> with_unfinished = rows;
  with_unfinished.push_back(unfinished);
  EXPECT_EQ(summary::transfer_table(with_unfinished), t);
  EXPECT_FALSE(summary::has_battery({unfinished})) << "only an unfinished run: no Transfer table";
  unfinished.pool = "p";
  EXPECT_FALSE(summary::has_pools({unfinished}));
  EXPECT_FALSE(summary::has_pools(rows)) << "no pool: no pooled table";

  // Pools: the groups of a pool counted together, in the groups' order; a
  // group without a pool stays out of every pooled row.
  for (SummaryRow& r : rows) r.pool = "p";
  rows[1].group = "h";
  SummaryRow other = row(4.0, 4.0, {4.0, 4.0, 4.0, 4.0, 4.0});
  other.group = "k";
  rows.push_back(other);
  ASSERT_TRUE(summary::has_pools(rows));
  const summary::Table pooled = summary::transfer_pool_table(rows);
  ASSERT_EQ(pooled.size(), 2u);
  EXPECT_EQ(pooled[0][0], "pool");
  EXPECT_EQ(pooled[0].size(), t[0].size() + 1);
  std::vector<std::string> all = {"p", "g, h"};
  all.insert(all.end(), expected.begin() + 1, expected.end());
  EXPECT_EQ(pooled[1], all);
  EXPECT_EQ(summary::transfer_table(rows).size(), 4u) << "g, h and k, each alone";
  // A group in two pools counts in both: g alone is also the first step of q.
  rows[0].pool = "p;q";
  const summary::Table two = summary::transfer_pool_table(rows);
  ASSERT_EQ(two.size(), 3u);
  EXPECT_EQ(two[1][0], "p");
  EXPECT_EQ(two[1][1], "g, h");
  EXPECT_EQ(two[1][2], "3");
  EXPECT_EQ(two[2][0], "q");
  EXPECT_EQ(two[2][1], "g");
  EXPECT_EQ(two[2][2], "2") << "g's two runs";
  rows[0].pool = "p";
  // The pool goes through summary.csv and back; a summary written before the
  // pool column still reads, with no pools.
  const std::string csv = summary_csv(rows);
  const std::vector<SummaryRow> back = parse_summary_csv(csv, "t.csv");
  ASSERT_EQ(back.size(), rows.size());
  EXPECT_EQ(back[0].pool, "p");
  EXPECT_EQ(back[3].pool, "");
  std::string old_csv;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) old_csv += line.substr(0, line.rfind(',')) + "\n";
  const std::vector<SummaryRow> old_rows = parse_summary_csv(old_csv, "old.csv");
  ASSERT_EQ(old_rows.size(), rows.size());
  EXPECT_EQ(old_rows[0].pool, "");
  EXPECT_EQ(old_rows[0].battery_distance, back[0].battery_distance);
  EXPECT_FALSE(summary::has_pools(old_rows));
  // Under a heading of its own, so that a page can inline it (scripts/inline_tables.py FILE#HEADING).
  EXPECT_NE(summary_markdown(rows, "t").find("\n### Transfer by pool\n"), std::string::npos);
  EXPECT_EQ(summary_markdown(old_rows, "t").find("Transfer by pool"), std::string::npos);
}

// A summary without a replayed best leaves no stability figure, not even an
// earlier summary's.
TEST(StudySummary, NoReplayedBestLeavesNoStabilityFigure) {
  const fs::path dir = scratch_dir("study_no_stability");
  const Study study = parse_study("seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\n", "s.toml", fs::path("."));
  for (const char* name : {"stability.gp", "stability.svg", "tilt_a.csv", "return_a.csv"}) write_text(dir / "figures" / name, "old");
  const std::vector<std::string> stems = summary::write_figures(dir, study, {});
  EXPECT_EQ(std::count(stems.begin(), stems.end(), "stability"), 0);
  for (const char* name : {"stability.gp", "stability.svg", "tilt_a.csv", "return_a.csv"})
    EXPECT_FALSE(fs::exists(dir / "figures" / name)) << name;
  fs::remove_all(dir);
}

// No two series of a panel look alike, up to the 20 seeds of the slopes
// study and beyond; the first 8 keep gnuplot's plain colours.
TEST(StudySummary, SeriesStylesAreDistinctPastEightSeries) {
  std::set<std::string> lines, points;
  for (std::size_t i = 0; i < 48; ++i) {
    EXPECT_TRUE(lines.insert(summary::series_line_style(i)).second) << i;
    EXPECT_TRUE(points.insert(summary::series_point_style(i)).second) << i;
  }
  EXPECT_EQ(summary::series_line_style(0), "lc 1");
  EXPECT_EQ(summary::series_line_style(7), "lc 8");
  EXPECT_EQ(summary::series_point_style(3), "pt 7 ps 0.6 lc 4");
  EXPECT_EQ(summary::series_line_style(8), "lc 1 dt 4");
}

// `pool` is read per group and named in the error when it is no name.
TEST(Study, PoolIsReadPerGroup) {
  const Study study = parse_study(
      "seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\npool = \"worst\"\n"
      "[[group]]\nname = \"b\"\npreset = \"quick\"\n",
      "s.toml", fs::path("."));
  ASSERT_EQ(study.groups.size(), 2u);
  EXPECT_EQ(study.groups[0].pool, "worst");
  EXPECT_EQ(study.groups[1].pool, "");
  const Study two = parse_study("seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\npool = [\"worst\", \"cur\"]\n",
                                "s.toml", fs::path("."));
  EXPECT_EQ(two.groups[0].pool, "worst;cur");
  EXPECT_EQ(summary::pools_of(two.groups[0].pool), (std::vector<std::string>{"worst", "cur"}));
  EXPECT_TRUE(summary::pools_of("").empty());
}

TEST(Study, BadStudyFilesExitWithStatus2NamingTheFileAndKey) {
  const fs::path dir = scratch_dir("study_bad");
  const std::vector<BadStudy> cases = {
      {"seeds = [1]\n", "group: expected at least one [[group]] table"},
      {"seed = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\n", "seed: expected a known key"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\n[group.set]\nbp.individual = 4\n", "bp.individual: expected a known key"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\n[group.set]\nbp.individuals = 1\n",
       "bp.individuals: expected an integer in [2, 100000], got 1"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\n[group.set]\nepisode.terrain = \"lava\"\n", "terrain"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\nconfig = \"x.toml\"\n", "group[0].preset: expected either preset"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"nope\"\n", "group[0].preset"},
      {"seeds = [1]\n[[group]]\nname = \"a b\"\npreset = \"quick\"\n", "group[0].name"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\n[[group]]\nname = \"a\"\npreset = \"quick\"\n", "group[1].name"},
      {"[[group]]\nname = \"a\"\npreset = \"quick\"\n", "group[0].seeds"},
      {"seeds = [1, 1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\n", "seeds: expected a non-empty array of distinct"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\n[group.set]\nseed = 4\n", "set.seed"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\nconfig = \"missing.toml\"\n", "group[0].config: expected a config file"},
      {"seeds = [1\n", "expected valid TOML"},
      {"seeds = [1]\nbattery = 1\n[[group]]\nname = \"a\"\npreset = \"quick\"\n", "battery: expected true or false"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\nstage = -1\n", "group[0].stage: expected an integer in [0, 100]"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\nstage = 1\n[[group]]\nname = \"b\"\npreset = \"quick\"\n"
       "seed_from = \"a\"\n",
       "group[1].seed_from: expected a group of this stage or an earlier one"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\nseed_from = \"b\"\n[[group]]\nname = \"b\"\npreset = \"quick\"\n",
       "group[0].seed_from: expected the name of an earlier group"},
      {"[[group]]\nname = \"a\"\npreset = \"quick\"\nseeds = [1]\n[[group]]\nname = \"b\"\npreset = \"quick\"\nseeds = [1, 2]\n"
       "seed_from = \"a\"\n",
       "group[1].seed_from: expected a group that runs seed 2"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\n[[group]]\nname = \"b\"\npreset = \"quick\"\nseed_from = \"a\"\n"
       "[group.set]\nbp.algorithm = \"cmaes\"\n",
       "group[1].seed_from: expected a group whose bp.algorithm takes a seed genome"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\npool = \"a b\"\n", "group[0].pool: expected a name"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\npool = 3\n", "group[0].pool: expected a string"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\npool = [\"a\", \"b c\"]\n", "group[0].pool: expected a name"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\npool = []\n", "group[0].pool: expected a name"},
      {"seeds = [1]\n[[group]]\nname = \"a\"\npreset = \"quick\"\npool = [1]\n", "group[0].pool: expected a name"},
  };
  int i = 0;
  for (const BadStudy& c : cases) {
    const fs::path file = dir / ("bad" + std::to_string(i) + ".toml");
    const fs::path out = dir / ("out" + std::to_string(i++));
    write_text(file, c.text);
    const auto r = run_quadevo("study " + file.string() + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << c.text;
    EXPECT_NE(r.err.find(file.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.must_say), std::string::npos) << c.text << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << "a bad study must not leave a directory";
  }
  const auto missing = run_quadevo("study --resume " + (dir / "nothing").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("study directory"), std::string::npos) << missing.err;
  fs::remove_all(dir);
}

// The slope rows of the findings table: walking (>= 0.2 m/s, in the run's own
// engine) and the slopes issue's bar (>= 5 cm/s without a fall in ODE, where a
// MuJoCo run counts by its best replayed in ODE).
TEST(StudySummary, SlopeFindingsCountWalkersAndODEClimbers) {
  auto row = [](const std::string& engine, double distance, bool fell, std::optional<double> ode_distance,
                std::optional<bool> ode_fell) {
    SummaryRow r;
    r.group = "slope14";
    r.status = "finished";
    r.generations_done = 3;
    r.terrain = "rough:height=0.03,spacing=0.15,seed=1+slope:14";
    r.engine = engine;
    r.distance = distance;
    r.fell = fell;
    r.ode_distance = ode_distance;
    r.ode_fell = ode_fell;
    return r;
  };
  const std::vector<SummaryRow> rows = {
      row("ode", 0.6, false, {}, {}),            // creeps up in ODE: climbs, does not walk
      row("mujoco", 3.0, false, 0.3, false),     // walks in MuJoCo, too slow in ODE
      row("mujoco", 0.4, false, 1.0, false),     // climbs when replayed in ODE
      row("ode", 2.5, true, {}, {}),             // fell
  };
  const summary::Table t = summary::claims_table(rows);
  auto find_row = [&](const std::string& claim) -> const std::vector<std::string>* {
    for (const auto& r : t)
      if (r[0] == claim) return &r;
    return nullptr;
  };
  const auto* walks = find_row("walks up the slope (Fig. 5)");
  const auto* climbs = find_row("climbs the slope in ODE (≥ 5 cm/s)");
  ASSERT_NE(walks, nullptr);
  ASSERT_NE(climbs, nullptr);
  EXPECT_NE((*walks)[2].find("in 1 of 4"), std::string::npos) << (*walks)[2];
  EXPECT_NE((*climbs)[2].find("in 2 of 4"), std::string::npos) << (*climbs)[2];
  EXPECT_EQ((*climbs)[3], "partly reproduced");
  // On a course the distance includes the flat ground before the slope.
  std::vector<SummaryRow> course = {rows[0]};
  course[0].terrain = "course:flat(2m),rough+slope:14(10m)";
  for (const auto& r : summary::claims_table(course)) EXPECT_EQ(r[0].find("slope"), std::string::npos) << r[0];
}

// The strict rule: reproduced in >= 4 of 5, partly in 2-3, not in 0-1; and
// the Fig. 9 row counts rough gaits whose legs are a quarter cycle apart.
TEST(StudySummary, StrictVerdictAndTheQuarterCyclePhaseRow) {
  auto rough = [](int joints, double p1_p2, double p1_p3, double p2_p4) {
    SummaryRow r;
    r.group = "rough";
    r.status = "finished";
    r.generations_done = 3;
    r.algorithm = "bacterial";
    r.terrain = "rough";
    r.joints = joints;
    r.phase_p1_p2 = p1_p2;
    r.phase_p1_p3 = p1_p3;
    r.phase_p2_p4 = p2_p4;
    return r;
  };
  auto verdict_of = [](const std::vector<SummaryRow>& rows, const std::string& claim) {
    for (const auto& r : summary::claims_table(rows))
      if (r[0] == claim) return r[2] + " | " + r[3];
    return std::string("no row");
  };
  const std::string joints = "rough: 3 joints per leg", quarter = "rough: legs a quarter cycle apart (Fig. 9)";
  std::vector<SummaryRow> rows = {rough(3, 0.25, 0.5, 0.5), rough(3, 0.74, 0.45, 0.55), rough(3, 0.5, 0.5, 0.5),
                                  rough(3, 0.25, 0.1, 0.5), rough(2, 0.0, 0.0, 0.0)};
  EXPECT_NE(verdict_of(rows, joints).find("3 in 4 of 5 | reproduced"), std::string::npos) << verdict_of(rows, joints);
  EXPECT_NE(verdict_of(rows, quarter).find("in 2 of 5 | partly reproduced"), std::string::npos) << verdict_of(rows, quarter);
  rows[0].joints = 2;
  EXPECT_NE(verdict_of(rows, joints).find("3 in 3 of 5 | partly reproduced"), std::string::npos) << verdict_of(rows, joints);
  rows[1].phase_p1_p2 = 0.5;
  EXPECT_NE(verdict_of(rows, quarter).find("in 1 of 5 | not reproduced"), std::string::npos) << verdict_of(rows, quarter);
  // Fig. 11: |return-map slope| < 1 counts as stable; no slope counts as not.
  const std::string stable = "stable tilt: the return map of the pitch maxima contracts, slope in (−1, 1) (Fig. 11)";
  rows[0].pitch_return_slope = 0.3;
  rows[1].pitch_return_slope = -0.9;
  rows[2].pitch_return_slope = 1.2;
  rows[3].pitch_return_slope = -1.0;
  EXPECT_NE(verdict_of(rows, stable).find("in 2 of 5 | partly reproduced"), std::string::npos) << verdict_of(rows, stable);
  std::vector<SummaryRow> back = parse_summary_csv(summary_csv(rows), "rows.csv");
  EXPECT_EQ(back[1].pitch_return_slope, -0.9);
  EXPECT_FALSE(back[4].pitch_return_slope);
}

// The groups table counts, of each group's walking bests, those that still
// walk in the other engine over at least 70 % of their own distance; the new
// columns go through summary.csv and back.
TEST(StudySummary, GroupsTableCountsWalkersThatKeepWalkingInTheOtherEngine) {
  auto row = [](const std::string& engine, double distance, bool fell, std::optional<double> other, std::optional<bool> other_fell) {
    SummaryRow r;
    r.group = "g";
    r.run = "g-s1";
    r.status = "finished";
    r.generations_done = 3;
    r.terrain = "flat";
    r.engine = engine;
    r.distance = distance;
    r.fell = fell;
    (engine == "mujoco" ? r.ode_distance : r.mujoco_distance) = other;
    (engine == "mujoco" ? r.ode_fell : r.mujoco_fell) = other_fell;
    return r;
  };
  std::vector<SummaryRow> rows = {
      row("ode", 5.0, false, 3.6, false),     // keeps 72 %: keeps walking
      row("ode", 5.0, false, 3.4, false),     // 68 %: does not
      row("mujoco", 3.0, false, 2.5, true),   // falls in ODE
      row("mujoco", 10.0, false, 9.0, false), // keeps walking in ODE
      row("ode", 1.5, false, 1.5, false),     // no walking gait in its own world: not counted
      row("ode", 4.0, false, {}, {}),         // not replayed: counts as not walking there
  };
  EXPECT_TRUE(keeps_walking_in_other_engine(rows[0]));
  EXPECT_FALSE(keeps_walking_in_other_engine(rows[1]));
  EXPECT_FALSE(keeps_walking_in_other_engine(rows[2]));
  EXPECT_TRUE(keeps_walking_in_other_engine(rows[3]));
  EXPECT_FALSE(keeps_walking_in_other_engine(rows[4]));
  const summary::Table t = summary::groups_table(rows);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].back(), "walking bests that walk in the other engine (≥ 70 % of the distance)");
  EXPECT_EQ(t[1].back(), "2 of 5");
  const summary::Table runs = summary::runs_table(rows);
  EXPECT_EQ(runs[1].back(), "MuJoCo: 3.60 m");
  EXPECT_EQ(runs[3].back(), "ODE: 2.50 m, fell");
  EXPECT_EQ(runs[6].back(), "–");

  rows[0].stride_hz = 2.5;
  rows[0].duty_factor = 0.6;
  rows[0].cost_of_transport = 1.25;
  rows[0].slip_share = 0.125;
  const std::vector<SummaryRow> back = parse_summary_csv(summary_csv(rows), "t.csv");
  ASSERT_EQ(back.size(), rows.size());
  EXPECT_EQ(back[0].stride_hz, 2.5);
  EXPECT_EQ(back[0].duty_factor, 0.6);
  EXPECT_EQ(back[0].cost_of_transport, 1.25);
  EXPECT_EQ(back[0].slip_share, 0.125);
  EXPECT_EQ(back[0].mujoco_distance, 3.6);
  EXPECT_EQ(back[0].mujoco_fell, false);
  EXPECT_FALSE(back[0].ode_distance);
  EXPECT_EQ(back[2].ode_fell, true);
  EXPECT_FALSE(back[2].mujoco_distance);
  EXPECT_FALSE(back[1].stride_hz) << "an empty cell: an adaptive-loop run's replay has no gait measures";
  EXPECT_FALSE(back[5].mujoco_fell);
}

}  // namespace
}  // namespace quadevo::test
