// The tests of docs/ and of the results committed under docs/results/: what
// a committed run keeps (docs/study.md#what-a-committed-run-keeps), that every
// committed summary and inlined table regenerates byte for byte from the
// committed files, and the size limits of the pages. No other test reads
// under docs/; the other tests read their fixtures from tests/data/golden/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bp/run.hpp"
#include "cli/cli_util.hpp"
#include "study/study.hpp"
#include "study/summary.hpp"

namespace quadevo::test {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot(QUADEVO_SOURCE_DIR);

// `git ls-files` of `dir` (relative to the repository), or nothing outside a git checkout.
std::vector<std::string> tracked_files(const std::string& dir) {
  const CommandResult r = run_shell("git -C " + kRoot.string() + " ls-files -- " + dir);
  std::vector<std::string> out;
  if (r.status != 0) return out;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

bool has_part(const std::string& path, const std::string& part) {
  for (const auto& p : fs::path(path))
    if (p == part) return true;
  return false;
}

// The study directories: every folder under docs/results/ with a summary.csv.
std::vector<std::string> committed_studies() {
  std::vector<std::string> out;
  const fs::path results = kRoot / "docs" / "results";
  if (!fs::is_directory(results)) return out;
  for (const auto& e : fs::recursive_directory_iterator(results))
    if (e.path().filename() == "summary.csv") out.push_back(fs::relative(e.path().parent_path(), kRoot).string());
  std::sort(out.begin(), out.end());
  return out;
}

// ---- What a committed run keeps -----------------------------------------------

TEST(CommittedResults, NoHistoryAndACheckpointOnlyWhileTheRunIsUnfinished) {
  const std::vector<std::string> files = tracked_files("docs/results");
  if (files.empty()) GTEST_SKIP() << "not a git checkout";
  std::set<std::string> runs_with_checkpoint;
  for (const std::string& f : files) {
    EXPECT_FALSE(has_part(f, "history")) << f << ": history/ is not committed (docs/study.md)";
    const fs::path p(f);
    EXPECT_NE(p.extension(), ".jsonl") << f << ": raw records are committed gzipped (.jsonl.gz)";
    if (p.filename() == "checkpoint.json") runs_with_checkpoint.insert(p.parent_path().string());
  }
  EXPECT_LE(files.size(), 3000u) << "docs/results/ holds what regenerates every table, not run data";
  std::uintmax_t bytes = 0;
  for (const std::string& f : files)
    if (fs::is_regular_file(kRoot / f)) bytes += fs::file_size(kRoot / f);
  EXPECT_LE(bytes, 30u * 1000 * 1000) << "docs/results/ is at most 30 MB as committed";
  // The phenotype cache is rebuilt by a resume; only a golden fixture keeps one.
  for (const std::string& f : tracked_files("."))
    if (fs::path(f).filename() == "phenotypes.bin")
      EXPECT_EQ(f.rfind("tests/data/golden/", 0), 0u) << f << ": phenotypes.bin is not committed (docs/study.md)";
  for (const std::string& run : runs_with_checkpoint) {
    SCOPED_TRACE(run);
    EXPECT_FALSE(fs::exists(kRoot / run / "finished.json")) << "a finished run keeps finished.json, not its checkpoint";
    EXPECT_FALSE(run_is_finished(kRoot / run));
  }
  // Every committed run is known as finished or can be resumed.
  for (const std::string& f : files) {
    const fs::path p(f);
    if (p.filename() != "config.toml" || !fs::exists(kRoot / p.parent_path() / "generations.csv")) continue;
    if (!is_run_directory(kRoot / p.parent_path())) continue;
    const std::string run = p.parent_path().string();
    SCOPED_TRACE(run);
    EXPECT_TRUE(runs_with_checkpoint.count(run) || fs::exists(kRoot / run / "finished.json"))
        << "neither finished.json nor a checkpoint";
  }
}

TEST(CommittedResults, GoldenFixturesStaySmall) {
  std::uintmax_t bytes = 0;
  for (const auto& e : fs::recursive_directory_iterator(kRoot / "tests" / "data" / "golden"))
    if (e.is_regular_file()) bytes += e.file_size();
  EXPECT_LE(bytes, 25u * 1000 * 1000) << "tests/data/golden/ is at most 25 MB";
  EXPECT_TRUE(fs::is_regular_file(kRoot / "tests" / "data" / "golden" / "README.md")) << "it names each fixture's source";
}

// The committed checkpoints (unfinished runs only) may have no checksum:
// they must still load, or `quadevo study --resume` on them would stop working.
TEST(CommittedResults, EveryCommittedCheckpointStillLoads) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(QUADEVO_SOURCE_DIR) / "docs" / "results")) {
    if (e.path().filename() != "checkpoint.json") continue;
    // A tune search's checkpoint (docs/formats.md#tune-directory) is not a run's; its resume has its own test.
    if (fs::exists(e.path().parent_path() / "tune.json")) continue;
    SCOPED_TRACE(e.path().string());
    const CheckpointSnapshot snap = read_checkpoint(e.path().parent_path());
    EXPECT_GE(snap.generation, 0);
    EXPECT_EQ(static_cast<int>(snap.population.size()), snap.config.bp.individuals);
    ++n;
  }
  EXPECT_GE(n, 1) << "the unfinished table2 rough run keeps its checkpoint";
}


// ---- Summaries regenerate -------------------------------------------------------

class CommittedStudy : public ::testing::TestWithParam<std::string> {};

// A copy of the study, without what is not committed (history/, the
// phenotype caches, checkpoints), summarized again: the three files come out
// byte for byte as committed, so every number in them has its files behind it.
TEST_P(CommittedStudy, SummaryRegeneratesByteForByte) {
  const fs::path study = kRoot / GetParam();
  const fs::path copy = scratch_dir("summary_" + study.filename().string()) / study.filename();
  fs::create_directories(copy);
  for (const auto& e : fs::recursive_directory_iterator(study)) {
    const fs::path rel = fs::relative(e.path(), study);
    if (has_part(rel.string(), "history") || rel.filename() == "phenotypes.bin" || rel.filename() == "checkpoint.json") {
      if (rel.filename() != "checkpoint.json" || fs::exists(e.path().parent_path() / "finished.json")) continue;
    }
    if (e.is_directory()) fs::create_directories(copy / rel);
    else if (e.is_regular_file()) fs::copy_file(e.path(), copy / rel);
  }
  // The copy's groups resolve their files where the study's do.
  if (fs::exists(study / "study.json")) {
    nlohmann::json j = nlohmann::json::parse(slurp(study / "study.json"));
    j["base_dir"] = (study / j.value("base_dir", ".")).lexically_normal().string();
    write_text(copy / "study.json", j.dump(1));
  }
  const CommandResult r = run_quadevo("study summarize " + copy.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"summary.csv", "summary.md", "index.html"}) {
    if (!fs::exists(study / name)) continue;
    EXPECT_EQ(slurp(copy / name), slurp(study / name)) << name << " does not regenerate: run `quadevo study summarize "
                                                       << GetParam() << "`";
  }
  fs::remove_all(copy.parent_path());
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Docs, CommittedStudy, ::testing::ValuesIn(committed_studies()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CommittedStudy);

// docs/results/: every committed study summary's markdown is what its
// summary.csv regenerates; no number in those tables is typed by hand.
TEST(CommittedSummaries, MarkdownIsRegeneratedFromItsCsv) {
  int checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(QUADEVO_SOURCE_DIR) / "docs" / "results")) {
    if (e.path().filename() != "summary.csv") continue;
    const fs::path dir = e.path().parent_path();
    SCOPED_TRACE(dir.string());
    const Study study = load_study_directory(dir);
    const std::string title = "Study " + (study.name.empty() ? dir.filename().string() : study.name);
    EXPECT_EQ(summary_markdown(parse_summary_csv(slurp(e.path()), e.path().string()), title), slurp(dir / "summary.md"));
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "no committed study summary yet";
}

// ---- Pages ------------------------------------------------------------------------

// docs/deploy.md's robustness tables (the paper-flat gait, the gap-evolved
// one, the DC-servo one) are the command's output, run again here: each file's table is what
// the program writes today.
TEST(CommittedResults, RobustnessTablesRegenerate) {
  for (const std::string dir : {"docs/results/paper-flat-reduced", "docs/results/reality-gap", "docs/results/dc-servo/flat-alone",
                                "docs/results/dc-servo/flat-trials", "docs/results/dc-servo/rough-trials"}) {
    SCOPED_TRACE(dir);
    const std::string file = slurp(kRoot / dir / "robustness.md");
    const std::string command = "robustness " + (kRoot / dir / "best.json").string() + " --config " +
                                (kRoot / dir / "config.toml").string() + " --seeds 5 --markdown";
    EXPECT_NE(file.find("`quadevo robustness " + dir + "/best.json --config " + dir + "/config.toml --seeds 5 --markdown`"),
              std::string::npos)
        << "robustness.md names the command that wrote it";
    const CommandResult r = run_quadevo(command);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto table = file.find("\n|");
    ASSERT_NE(table, std::string::npos);
    EXPECT_EQ(file.substr(table + 1), r.out) << "replace the table of " << dir << "/robustness.md with the output of `quadevo " << command << "`";
  }
}

//   <!-- generated: PATH -->  and  <!-- end generated -->
// (PATH relative to the repository): the text between must be that file's
// table, its lines from the first one that starts with '|' to the last, as
// the program wrote them. So no such table is typed.
TEST(Docs, InlineGeneratedTablesEqualTheirFiles) {
  int checked = 0;
  const fs::path root(QUADEVO_SOURCE_DIR);
  for (const auto& e : fs::recursive_directory_iterator(root / "docs")) {
    if (e.path().extension() != ".md") continue;
    const std::string page = slurp(e.path());
    const std::string open = "<!-- generated: ", close = "<!-- end generated -->";
    for (auto at = page.find(open); at != std::string::npos; at = page.find(open, at + 1)) {
      const auto path_end = page.find(" -->", at);
      ASSERT_NE(path_end, std::string::npos) << e.path();
      const std::string path = page.substr(at + open.size(), path_end - at - open.size());
      const auto end = page.find(close, path_end);
      ASSERT_NE(end, std::string::npos) << e.path() << ": " << path << " has no end marker";
      SCOPED_TRACE(e.path().string() + " shows " + path);
      std::string shown = page.substr(path_end + 4, end - path_end - 4);
      shown = shown.substr(shown.find('|'), shown.rfind('|') - shown.find('|') + 1);
      // PATH#HEADING: the part of PATH under that heading, up to the next one.
      const auto hash = path.find('#');
      std::string file = slurp(root / path.substr(0, hash));
      if (hash != std::string::npos) {
        const std::string heading = path.substr(hash + 1);
        std::size_t h = std::string::npos;  // the end of the heading's line
        for (std::size_t line = 0; line < file.size();) {
          const auto eol = file.find('\n', line);
          const std::string text = file.substr(line, eol == std::string::npos ? std::string::npos : eol - line);
          const auto words = text.find_first_not_of('#');
          if (words > 0 && words != std::string::npos && text.substr(words) == " " + heading) {
            h = eol;
            break;
          }
          line = eol == std::string::npos ? file.size() : eol + 1;
        }
        ASSERT_NE(h, std::string::npos) << "no heading " << heading << " in " << path;
        file = file.substr(h);
        if (const auto next = file.find("\n#"); next != std::string::npos) file = file.substr(0, next + 1);
      }
      ASSERT_NE(file.find('|'), std::string::npos) << "no table in " << path;
      const std::string table = file.substr(file.find("\n|") + 1, file.rfind('|') - file.find("\n|"));
      EXPECT_EQ(shown, table);
      ++checked;
    }
  }
  EXPECT_GE(checked, 2) << "docs/robot.md shows the climbing probe's table, docs/reliability.md the fuzz runs'";
}


std::size_t line_count(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

// README.md is a quick start and docs/results.md an index (docs/study.md).
TEST(Docs, ReadmeAndResultsIndexStayShort) {
  const std::string readme = slurp(kRoot / "README.md");
  EXPECT_LE(line_count(readme), 150u);
  bool in_code = false;
  std::istringstream in(readme);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("```", 0) == 0) in_code = !in_code;
    if (!in_code) EXPECT_LE(line.size(), 200u) << line;
  }
  EXPECT_LE(line_count(slurp(kRoot / "docs" / "results.md")), 250u);
  for (const auto& e : fs::directory_iterator(kRoot / "docs" / "results"))
    if (e.is_directory()) EXPECT_TRUE(fs::exists(e.path() / "README.md")) << e.path() << " has no README.md";
}

}  // namespace
}  // namespace quadevo::test
