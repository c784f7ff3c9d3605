#pragma once
// A run directory (docs/formats.md): the one place that names its files.
// bp/run.cpp writes them; report, adapt (library), the study and its summary
// read them through this type, so a file can be renamed or added here once.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/run_config.hpp"

namespace quadevo {

class RunDirectory {
 public:
  explicit RunDirectory(std::filesystem::path dir) : dir_(std::move(dir)) {}

  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path config() const { return dir_ / "config.toml"; }          // the run's configuration
  std::filesystem::path generations() const { return dir_ / "generations.csv"; }  // one row per generation
  std::filesystem::path best() const { return dir_ / "best.json"; }              // the best genome so far
  std::filesystem::path checkpoint() const { return dir_ / "checkpoint.json"; }  // written last in a generation
  std::filesystem::path finished() const { return dir_ / "finished.json"; }      // written once, when the run ends
  std::filesystem::path phenotypes() const { return dir_ / "phenotypes.bin"; }   // the phenotype cache
  std::filesystem::path history() const { return dir_ / "history"; }             // the best of each generation
  // CMA-ES's structure file, copied in when the run starts (cmaes.structure of its config.toml names it).
  std::filesystem::path cmaes_structure() const { return dir_ / "cmaes_structure.json"; }
  std::filesystem::path bp_structure() const { return dir_ / "bp_structure.json"; }  // bp.structure's copy
  // bp.seed_genome's file, copied in when the run starts.
  std::filesystem::path seed_genome() const { return dir_ / "seed_genome.json"; }
  // adapt.library's controller library, copied in when the run starts.
  std::filesystem::path adapt_library() const { return dir_ / "adapt_library.json"; }
  std::filesystem::path history_file(int generation) const;                      // history/gen_NNNN.json

  // The history files on disk, by generation; other names in history/ are not history.
  std::map<int, std::filesystem::path> history_files() const;

  // config.toml is there: the directory holds a run of ours.
  bool holds_run() const;
  // Any of the run's files is there (a run killed early may lack config.toml's siblings, or more).
  bool holds_any_run_file() const;

 private:
  std::filesystem::path dir_;
};

// A config key that names an input file, copied into the run directory when
// the run starts (bp/run.cpp): the run then reads the copy, so that a later
// change of the file does not change how it resumes or replays.
struct EmbeddedFile {
  std::string* value;                                      // the key's path, in `c` of embedded_files
  std::filesystem::path (RunDirectory::*copy_of)() const;  // where the copy goes
  std::filesystem::path copy(const RunDirectory& dir) const { return (dir.*copy_of)(); }
};
// The input files `c` names: CMA-ES's structure file, the seed genome, the
// adaptive loop's controller library.
std::vector<EmbeddedFile> embedded_files(RunConfig& c);
// A run's config (as its config.toml reads) with every input file the copy in `dir`.
RunConfig with_run_inputs(RunConfig config, const std::filesystem::path& dir);

// One row of generations.csv.
struct GenerationRow {
  int generation = 0;
  std::int64_t evaluations = 0;  // requested
  std::int64_t simulated = -1;   // -1: a run from before the phenotype cache (all simulated)
  double best = 0.0, mean = 0.0, worst = 0.0;  // fitness
  int joints = 0;
  std::vector<int> neurons_per_joint;  // of the best bacterium
  int total_neurons = 0;
  double distance = 0.0, tilt = 0.0;   // m, deg: of the best
  double wall_seconds = 0.0;           // since the run started, summed over resumes
  std::optional<bool> best_fell;       // the best fell or diverged; empty: not recorded (an older run)
};

// generations.csv read leniently, by its header's column names: a row that
// does not read (a line cut by a kill) is counted and skipped.
struct GenerationsCsv {
  std::vector<GenerationRow> rows;
  int unreadable_rows = 0;
  std::string problem;  // why nothing could be read ("" when the header was read)
};
GenerationsCsv read_generations_csv(const std::filesystem::path& path);

}  // namespace quadevo
