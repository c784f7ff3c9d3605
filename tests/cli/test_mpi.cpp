// --evaluator mpi (docs/distributed.md): the same bytes as one local worker
// for any rank count, a lost rank stops the run and resume finishes it, bad
// launches are clear errors. Every rank runs on this machine, oversubscribed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_util.hpp"
#include "common/ci.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;

const char* const kTinyConfig = kTinyRunConfig;

// Under the sanitizer suite, ranks run without LeakSanitizer: Open MPI leaves
// allocations of the components MPI_Finalize unloads, which no suppression
// can name (scripts/lsan.supp). Address checks and UBSan stay on.
const char* const kNoLeakCheck = "ASAN_OPTIONS=\"${ASAN_OPTIONS:-}:detect_leaks=0\"";

#ifdef QUADEVO_MPIEXEC
// `mpirun -np N quadevo ARGS` with `env` (NAME=value ...) passed to every rank.
// Tests run as root in CI, which Open MPI refuses unless told.
CommandResult run_mpi(int ranks, const std::string& args, const std::string& env = "", const std::string& mca = "") {
  std::string exports;
  for (std::size_t at = 0; at < env.size();) {
    const auto end = std::min(env.find(' ', at), env.size());
    exports += " -x " + env.substr(at, env.find('=', at) - at);
    at = end + 1;
  }
  return run_shell("env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + std::string(kNoLeakCheck) + " " + env +
                   " " + QUADEVO_MPIEXEC + " --oversubscribe " + mca + " -np " + std::to_string(ranks) + exports + " " +
                   QUADEVO_BINARY + " " + args);
}
#define REQUIRE_MPI()
#else
#define REQUIRE_MPI() QUADEVO_SKIP_UNLESS_CI("quadevo was built without MPI (libopenmpi-dev)")
CommandResult run_mpi(int, const std::string&, const std::string& = "", const std::string& = "") { return {}; }
#endif

// A run directory's files with what may differ between two runs of the same
// result taken out: wall times (generations.csv's last column, the
// checkpoint's wall_seconds) and config.toml's worker count.
std::map<std::string, std::string> run_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = fs::relative(e.path(), dir).string();
    std::string text = slurp(e.path());
    if (name == "generations.csv") {
      text = without_wall_seconds(text);
    } else if (name == "checkpoint.json") {
      auto j = nlohmann::json::parse(text);
      j.erase("wall_seconds");
      j.erase("checksum");  // over the wall times too
      for (auto& row : j["rows"]) row = without_wall_seconds(row.get<std::string>());
      text = j.dump(1);
    } else if (name == "finished.json") {
      auto j = nlohmann::json::parse(text);
      j.erase("wall_seconds");
      text = j.dump(1);
    } else if (name == "config.toml") {
      const auto at = text.find("\nworkers = ");
      if (at != std::string::npos) text.erase(at, text.find('\n', at + 1) - at);
    }
    files[name] = text;
  }
  return files;
}

void expect_same_run(const fs::path& a, const fs::path& b) {
  const auto fa = run_files(a), fb = run_files(b);
  ASSERT_FALSE(fa.empty());
  std::vector<std::string> na, nb;
  for (const auto& [n, t] : fa) na.push_back(n);
  for (const auto& [n, t] : fb) nb.push_back(n);
  ASSERT_EQ(na, nb) << a << " and " << b << " hold other files";
  for (const auto& [name, text] : fa) EXPECT_TRUE(text == fb.at(name)) << name << " differs: " << a << " vs " << b;
}

TEST(Mpi, QuickPresetOnThreeRanksIsTheBytesOfOneLocalWorker) {
  REQUIRE_MPI();
  const fs::path dir = scratch_dir("mpi_quick");
  const auto local = run_quadevo("evolve --preset quick --workers 1 --out " + (dir / "local").string());
  ASSERT_EQ(local.status, 0) << local.err;
  const auto mpi = run_mpi(3, "evolve --preset quick --evaluator mpi --out " + (dir / "mpi").string());
  ASSERT_EQ(mpi.status, 0) << mpi.err;
  expect_same_run(dir / "local", dir / "mpi");
  fs::remove_all(dir);
}

TEST(Mpi, TwoThreeAndFourRanksGiveTheSameRunAsOneWorker) {
  REQUIRE_MPI();
  const fs::path dir = scratch_dir("mpi_ranks");
  write_text(dir / "tiny.toml", kTinyConfig);
  const std::string cfg = (dir / "tiny.toml").string();
  const auto local = run_quadevo("evolve --config " + cfg + " --workers 1 --out " + (dir / "w1").string());
  ASSERT_EQ(local.status, 0) << local.err;
  for (int ranks : {2, 3, 4}) {
    const fs::path out = dir / ("np" + std::to_string(ranks));
    const auto r = run_mpi(ranks, "evolve --config " + cfg + " --evaluator mpi --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.err;
    expect_same_run(dir / "w1", out);
  }
  // Over TCP instead of shared memory: the path between machines.
  const auto tcp = run_mpi(3, "evolve --config " + cfg + " --evaluator mpi --out " + (dir / "tcp").string(), "",
                           "--mca btl tcp,self");
  ASSERT_EQ(tcp.status, 0) << tcp.err;
  expect_same_run(dir / "w1", dir / "tcp");
  fs::remove_all(dir);
}

// A run with [trials] (one trial in MuJoCo): the ranks build the run's
// trial worlds from the config they are sent, so the run is one worker's.
TEST(Mpi, TrialsOnThreeRanksGiveTheSameRunAsOneWorker) {
  REQUIRE_MPI();
  const fs::path dir = scratch_dir("mpi_trials");
  write_text(dir / "trials.toml", std::string(kTinyConfig) + "aggregate = \"worst\"\n[trials]\n"
                                  "worlds = [\"engine=mujoco\"]\ncount = 1\nfriction_min = 0.5\nfriction_max = 0.9\n");
  const std::string cfg = (dir / "trials.toml").string();
  const auto local = run_quadevo("evolve --config " + cfg + " --workers 1 --out " + (dir / "w1").string());
  ASSERT_EQ(local.status, 0) << local.err;
  const auto r = run_mpi(3, "evolve --config " + cfg + " --evaluator mpi --out " + (dir / "np3").string());
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_run(dir / "w1", dir / "np3");
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "np3/best.json"))["meta"]["trials"].size(), 2u);
  fs::remove_all(dir);
}

// Two network stacks, as on two machines: tests/cli/mpi_netns.sh puts the
// worker ranks in their own network namespace, reached over a veth pair.
TEST(Mpi, RanksInAnotherNetworkNamespaceGiveTheSameRun) {
  REQUIRE_MPI();
  if (::geteuid() != 0 || std::system("command -v ip >/dev/null 2>&1") != 0) {
    QUADEVO_SKIP_UNLESS_CI("network namespaces need root and iproute2");
    return;
  }
  const fs::path dir = scratch_dir("mpi_netns");
  write_text(dir / "tiny.toml", kTinyConfig);
  const std::string cfg = (dir / "tiny.toml").string();
  const auto local = run_quadevo("evolve --config " + cfg + " --workers 1 --out " + (dir / "w1").string());
  ASSERT_EQ(local.status, 0) << local.err;
#ifdef QUADEVO_MPIEXEC
  const std::string cmd = std::string(kNoLeakCheck) + " sh " + QUADEVO_SOURCE_DIR + "/tests/cli/mpi_netns.sh " + QUADEVO_MPIEXEC + " " +
                          QUADEVO_BINARY + " evolve --config " + cfg + " --evaluator mpi --out " + (dir / "ns").string() +
                          " >" + (dir / "log").string() + " 2>&1";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw) && WEXITSTATUS(raw) == 0) << slurp(dir / "log");
#endif
  expect_same_run(dir / "w1", dir / "ns");
  fs::remove_all(dir);
}

TEST(Mpi, LostRankStopsTheRunAndResumeLocallyOrUnderMpiFinishesIt) {
  REQUIRE_MPI();
  const fs::path dir = scratch_dir("mpi_lost_rank");
  write_text(dir / "tiny.toml", kTinyConfig);
  const std::string cfg = (dir / "tiny.toml").string();
  const auto whole = run_quadevo("evolve --config " + cfg + " --workers 1 --out " + (dir / "whole").string());
  ASSERT_EQ(whole.status, 0) << whole.err;
  for (const bool resume_under_mpi : {false, true}) {
    const fs::path run = dir / (resume_under_mpi ? "killed_mpi" : "killed_local");
    // Rank 2 dies with SIGKILL when its 4th episode arrives: generation 0 gave
    // it 2, so it dies inside generation 1's first batch.
    const auto killed = run_mpi(3, "evolve --config " + cfg + " --evaluator mpi --out " + run.string(),
                                "QUADEVO_TEST_MPI_KILL=2:3");
    EXPECT_NE(killed.status, 0);  // a hang is left to ctest's TIMEOUT
    // The master's note comes through mpirun's output forwarding, which mpirun
    // may close before the note arrives (1 run in 3 on a loaded machine, here):
    // then mpirun's own notice of the lost rank is what the user reads.
    const bool noted = killed.err.find("the MPI job was ended") != std::string::npos ||
                       killed.err.find("mpirun noticed that process rank 2") != std::string::npos;
    EXPECT_TRUE(noted) << killed.err;
    EXPECT_NE(killed.err.find("signal 9"), std::string::npos) << killed.err;
    // The loss was noticed in generation 1: generation 0 was saved, generation 1 was not.
    const auto ckpt = nlohmann::json::parse(slurp(run / "checkpoint.json"));
    EXPECT_EQ(ckpt["generation"], 0);
    EXPECT_FALSE(fs::exists(run / "history" / "gen_0001.json"));
    const auto resumed = resume_under_mpi ? run_mpi(2, "evolve --resume " + run.string() + " --evaluator mpi")
                                          : run_quadevo("evolve --resume " + run.string() + " --workers 2");
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    expect_same_run(dir / "whole", run);
  }
  fs::remove_all(dir);
}

TEST(Mpi, BadLaunchesAreClearErrorsAndWriteNothing) {
  REQUIRE_MPI();
  const fs::path dir = scratch_dir("mpi_bad");
  write_text(dir / "tiny.toml", kTinyConfig);
  const std::string cfg = (dir / "tiny.toml").string();
  const std::string out = (dir / "run").string();
  const auto direct = run_quadevo("evolve --config " + cfg + " --evaluator mpi --out " + out);
  EXPECT_EQ(direct.status, 2);
  EXPECT_NE(direct.err.find("--evaluator mpi: expected a process started by mpirun or srun"), std::string::npos)
      << direct.err;
  const auto single = run_mpi(1, "evolve --config " + cfg + " --evaluator mpi --out " + out);
  EXPECT_EQ(single.status, 2);
  EXPECT_NE(single.err.find("at least 2 MPI ranks"), std::string::npos) << single.err;
  // 4 bacteria x 2 clones: the largest batch has 8 episodes, so 9 worker ranks are too many.
  const auto many = run_mpi(10, "evolve --config " + cfg + " --evaluator mpi --out " + out);
  EXPECT_EQ(many.status, 2);
  EXPECT_NE(many.err.find("worker ranks: expected at most bp.individuals x bp.clones = 8"), std::string::npos)
      << many.err;
  const auto workers = run_mpi(2, "evolve --config " + cfg + " --evaluator mpi --workers 2 --out " + out);
  EXPECT_EQ(workers.status, 2);
  EXPECT_NE(workers.err.find("no --workers with --evaluator mpi"), std::string::npos) << workers.err;
  // An adaptive-loop episode runs on local worker processes only.
  write_text(dir / "loop.toml", std::string(kTinyConfig) + "\n[adapt]\nlibrary = \"" QUADEVO_SOURCE_DIR
                                    "/tests/data/library/library.json\"\nentry = \"slope:5\"\n");
  const auto loop = run_mpi(3, "evolve --config " + (dir / "loop.toml").string() + " --evaluator mpi --out " + out);
  EXPECT_EQ(loop.status, 2);
  EXPECT_NE(loop.err.find("adapt.library: expected \"\" with another evaluator than local worker processes"),
            std::string::npos)
      << loop.err;
  EXPECT_FALSE(fs::exists(out)) << "a refused launch wrote a run directory";
  const auto unknown = run_quadevo("evolve --config " + cfg + " --evaluator cluster --out " + out);
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("local"), std::string::npos) << unknown.err;
  fs::remove_all(dir);
}

TEST(Mpi, StudyUnderMpiIsTheStudyOfLocalWorkers) {
  REQUIRE_MPI();
  const fs::path dir = scratch_dir("mpi_study");
  write_text(dir / "tiny.toml", kTinyConfig);
  write_text(dir / "s.toml", "name = \"tiny\"\nseeds = [1, 2]\n[[group]]\nname = \"flat\"\nconfig = \"tiny.toml\"\n");
  const auto local = run_quadevo("study " + (dir / "s.toml").string() + " --out " + (dir / "local").string() + " --workers 1");
  ASSERT_EQ(local.status, 0) << local.err;
  const auto mpi = run_mpi(3, "study " + (dir / "s.toml").string() + " --out " + (dir / "mpi").string() + " --evaluator mpi");
  ASSERT_EQ(mpi.status, 0) << mpi.err;
  for (const char* cell : {"flat-s1", "flat-s2"}) expect_same_run(dir / "local/runs" / cell, dir / "mpi/runs" / cell);
  fs::remove_all(dir);
}

TEST(Mpi, BenchMeasuresTheWorkerRanks) {
  REQUIRE_MPI();
  const auto r = run_mpi(3, "bench --evaluator mpi --json --seconds 0.2 --individuals 4 --preset quick");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["evaluator"], "mpi");
  EXPECT_EQ(j["workers"], 2);
  EXPECT_GT(j["evals_per_s_n"].get<double>(), 0.0);
  EXPECT_GT(j["parallel_efficiency"].get<double>(), 0.0);
  EXPECT_GT(j["generation_evaluations"].get<long>(), 0);
}

}  // namespace
}  // namespace quadevo::test
