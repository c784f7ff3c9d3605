// The bad-input corpus (tests/data/bad/, issue 16): every broken file goes
// through the CLI command that reads its kind (tests/data/bad/README.md) and
// must give status 2, a message naming the file and the field, and no output:
// no file created, no run directory begun, an existing run left byte for byte.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

#include "cli/cli_util.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(QUADEVO_SOURCE_DIR) / "tests" / "data" / "bad";

struct Case {
  std::string kind, file, field;
};

std::vector<Case> cases_of(const std::string& kind) {
  std::vector<Case> out;
  std::istringstream in(slurp(kCorpus / "manifest.tsv"));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    const std::string file = line.substr(0, tab);
    if (file.substr(0, file.find('/')) == kind) out.push_back({kind, file, line.substr(tab + 1)});
  }
  return out;
}

// Every file under dir with its bytes: "left byte for byte" is equality of two of these.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

const std::string kGoodGenome = (kCorpus / "fixtures" / "good_genome.json").string();

// The command that reads a file of this kind, writing only under `out`.
std::string command_for(const std::string& kind, const std::string& file, const fs::path& out) {
  const std::string trace = " --seconds 0.2 --trace " + (out / "trace.csv").string();
  if (kind == "config") return "evolve --config " + quoted(file) + " --out " + (out / "run").string();
  if (kind == "robot") return "simulate " + kGoodGenome + " --robot " + quoted(file) + trace;
  if (kind == "genome") return "simulate " + quoted(file) + trace;
  if (kind == "library") return "adapt " + quoted(file) + " --terrain flat" + trace;
  if (kind == "study") return "study " + quoted(file) + " --out " + (out / "study").string();
  if (kind == "terrain") return "simulate " + kGoodGenome + " --terrain " + quoted(slurp(file)) + trace;
  if (kind == "checkpoint") return "evolve --resume " + (out / "run").string();
  ADD_FAILURE() << "no command for kind " << kind;
  return "";
}

class BadCorpus : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = scratch_dir("bad_corpus_base");
    const auto r = run_quadevo("evolve --config " + (kCorpus / "fixtures" / "tiny_run.toml").string() + " --out " +
                               (base_ / "run").string());
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() { fs::remove_all(base_); }

  // Runs every case of `kind`; returns how many there were.
  static std::size_t run_kind(const std::string& kind) {
    const std::vector<Case> cases = cases_of(kind);
    for (const Case& c : cases) {
      SCOPED_TRACE(c.file);
      const fs::path out = scratch_dir("bad_corpus_case");
      const std::string file = (kCorpus / c.file).string();
      std::map<std::string, std::string> before;
      if (kind == "checkpoint") {
        fs::copy(base_ / "run", out / "run", fs::copy_options::recursive);
        fs::copy_file(file, out / "run" / "checkpoint.json", fs::copy_options::overwrite_existing);
        before = snapshot(out / "run");
      }
      const auto r = run_quadevo(command_for(kind, file, out));
      EXPECT_EQ(r.status, 2) << r.err;
      EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
      const std::string named = kind == "terrain" ? "--terrain" : kind == "checkpoint" ? "checkpoint.json" : file;
      EXPECT_NE(r.err.find(named + ":"), std::string::npos) << "names the file: " << r.err;
      EXPECT_NE(r.err.find(c.field), std::string::npos) << "names the field " << c.field << ": " << r.err;
      EXPECT_NE(r.err.find("expected"), std::string::npos) << r.err;
      if (kind == "checkpoint") {
        EXPECT_TRUE(snapshot(out / "run") == before) << "the run directory is left as it was";
      } else {
        EXPECT_TRUE(fs::is_empty(out)) << "no output: " << fs::directory_iterator(out)->path();
      }
      fs::remove_all(out);
    }
    return cases.size();
  }

  static fs::path base_;
};

fs::path BadCorpus::base_;

TEST_F(BadCorpus, ConfigFiles) { EXPECT_GE(run_kind("config"), 25u); }
TEST_F(BadCorpus, RobotFiles) { EXPECT_GE(run_kind("robot"), 15u); }
TEST_F(BadCorpus, GenomeFiles) { EXPECT_GE(run_kind("genome"), 25u); }
TEST_F(BadCorpus, LibraryFiles) { EXPECT_GE(run_kind("library"), 15u); }
TEST_F(BadCorpus, StudyFiles) { EXPECT_GE(run_kind("study"), 12u); }
TEST_F(BadCorpus, Checkpoints) { EXPECT_GE(run_kind("checkpoint"), 20u); }
TEST_F(BadCorpus, TerrainSpecs) { EXPECT_GE(run_kind("terrain"), 10u); }

// The controls: the same commands accept the good fixtures, so each case
// above fails for its own defect and not for a broken command line.
TEST_F(BadCorpus, TheSameCommandsAcceptGoodFiles) {
  const fs::path out = scratch_dir("bad_corpus_control");
  const std::string robot = std::string(QUADEVO_SOURCE_DIR) + "/robots/paper-quadruped.toml";
  const std::string library = (kCorpus / "fixtures" / "good_library.json").string();
  for (const auto& [kind, file] : std::vector<std::pair<std::string, std::string>>{
           {"genome", kGoodGenome}, {"robot", robot}, {"library", library}}) {
    const auto r = run_quadevo(command_for(kind, file, out));
    EXPECT_EQ(r.status, 0) << kind << ": " << r.err;
    EXPECT_TRUE(fs::exists(out / "trace.csv")) << kind;
    fs::remove(out / "trace.csv");
  }
  write_text(out / "spec.txt", "rough+slope:5");
  EXPECT_EQ(run_quadevo(command_for("terrain", (out / "spec.txt").string(), out)).status, 0);
  // A checkpoint without a checksum (the format before it, still read) resumes.
  fs::copy(base_ / "run", out / "run", fs::copy_options::recursive);
  fs::copy_file(kCorpus / "fixtures" / "valid_checkpoint.json", out / "run" / "checkpoint.json",
                fs::copy_options::overwrite_existing);
  const auto r = run_quadevo(command_for("checkpoint", "", out));
  EXPECT_EQ(r.status, 0) << r.err;
  fs::remove_all(out);
}

}  // namespace
}  // namespace quadevo::test
