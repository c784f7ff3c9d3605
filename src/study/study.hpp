#pragma once
// A study: a grid of ordinary runs, groups (a preset or config plus overrides
// of its keys) x seeds, run one after another into DIR/runs/GROUP-sSEED/ by
// the same code as `quadevo evolve` (docs/study.md). A study killed at any
// moment continues with resume_study(): finished runs are kept as they are,
// an unfinished one continues from its checkpoint, and every run being
// deterministic, the final files equal an uninterrupted study's.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "config/run_config.hpp"
#include "bp/run.hpp"

namespace quadevo {

struct StudyGroup {
  std::string name;                // [A-Za-z0-9_.-]+, unique in the study
  std::string description;
  std::string preset;              // a preset name, or
  std::string config_file;         // a config file (resolved against the study file's folder)
  std::vector<std::uint64_t> seeds;
  // A curriculum step: each run starts from the best.json of this group's
  // run with the same seed (bp.seed_genome), an earlier group of the study.
  std::string seed_from;
  // Cells run stage by stage (0 first), and within a stage seed by seed.
  int stage = 0;
  // Groups with the same pool are also counted together in the summary's
  // Transfer table (one protocol across terrains); "" = no pool. Several
  // pools are joined by ';' (summary::pools_of splits them).
  std::string pool;
  std::vector<RunConfig> cells;    // one validated config per seed, built when the study is read
};

struct Study {
  std::string name, description;
  int workers = 0;                 // 0 = one per core; --workers overrides
  // `battery = true`: study summarize also replays every best in the transfer
  // cases (docs/study.md#transfer); five more episodes per run.
  bool battery = false;
  std::vector<StudyGroup> groups;
};

// Parse a study file. `base_dir`: where a group's `config` path is relative
// to. Every cell's configuration is built and validated here, so a bad key
// fails before any run starts: InputError "<file>: <key>: expected ..., got ...".
Study parse_study(const std::string& toml_text, const std::string& source_name,
                  const std::filesystem::path& base_dir);
Study load_study_file(const std::filesystem::path& path);

struct StudyCell {
  int group = 0;        // index into Study::groups
  int seed_index = 0;
  std::string name;     // GROUP-sSEED
  std::filesystem::path dir;
};

// Every cell of the study in the order they run: stage by stage (a group's
// `stage`, default 0), and within a stage seed by seed, every group for the
// first seed before any group's second, so an unfinished stage has evenly
// many runs per group.
std::vector<StudyCell> study_cells(const Study& study, const std::filesystem::path& dir);

struct StudyProgress {
  int runs = 0, runs_done = 0;   // in the study; done = finished before this moment
  std::string current;           // the cell running now
  GenerationReport generation;   // its last finished generation
  double seconds_left = -1.0;    // estimate for the whole study; < 0: unknown yet
};

// The seconds one unfinished run is expected to take: the median wall time of
// the finished runs of its own group, else of every finished run, else
// `fallback` (the current run's projection). A median, since one run slowed by
// other work on the machine must not inflate every later estimate; and per
// group, since a slope run and a flat run differ in cost.
double expected_run_seconds(const std::vector<double>& group_walls, const std::vector<double>& all_walls, double fallback);

// Where a study stands, from its directory alone (`quadevo study status`):
// each cell's state and progress, and the time left, estimated as a running
// study does (expected_run_seconds for each run not started; the unfinished
// runs' own projections from their last generation).
struct StudyCellStatus {
  std::string name, group;
  std::uint64_t seed = 0;
  int stage = 0;
  std::string state;          // "finished", "unfinished" (resumes from its checkpoint) or "not started"
  int generation = -1;        // its last whole generation (generations.csv); -1: none yet
  std::string progress;       // "gen 12/20", or with a budget "episodes 4208/5000 (gen 3)"; "" before generation 0
  double done = 0.0;          // fraction_done of that generation, in [0, 1]; 1 when finished
  double wall_seconds = 0.0;  // wall time used so far, summed over resumes
};
struct StudyStatus {
  std::string name;
  std::vector<StudyCellStatus> cells;  // in the order they run
  int finished = 0;
  double seconds_left = -1.0;          // < 0: unknown (no run has finished or written a generation yet)
};
StudyStatus study_status(const std::filesystem::path& dir);
// As `quadevo study status --json` prints it (docs/study.md#the-study-directory).
nlohmann::json study_status_json(const StudyStatus& status, const std::string& dir);

struct StudyOptions {
  std::filesystem::path dir;
  int workers = 0;                           // > 0 overrides the study's and every run's count
  const std::atomic<bool>* stop = nullptr;   // raised by SIGINT
  std::function<void(const StudyProgress&)> on_progress;
  std::function<std::unique_ptr<BatchEvaluator>(const RunConfig&)> make_evaluator;  // RunOptions::make_evaluator of every run
};

// Start a study in options.dir (new or empty): writes DIR/study.toml (the
// study file's text) and DIR/study.json (where its config paths resolve), then
// runs every cell. Returns kInterrupted when the stop flag was raised.
RunOutcome start_study(const std::filesystem::path& study_file, const StudyOptions& options);
// Continue the study in options.dir.
RunOutcome resume_study(const StudyOptions& options);

// The study kept in a study directory (DIR/study.toml and DIR/study.json).
Study load_study_directory(const std::filesystem::path& dir);
bool is_study_directory(const std::filesystem::path& dir);

}  // namespace quadevo
