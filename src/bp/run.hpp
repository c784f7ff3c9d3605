#pragma once
// A run directory (docs/formats.md): config.toml, generations.csv, best.json,
// history/gen_NNNN.json, phenotypes.bin and checkpoint.json. Every file is written aside and
// renamed; the checkpoint is written last in a generation, so a kill at any
// moment resumes from the last whole generation and, the run being
// deterministic, ends with the same files.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "bp/bacterial.hpp"
#include "bp/evaluator.hpp"
#include "bp/phenotype_cache.hpp"
#include "config/run_config.hpp"
#include "rundir/checkpoint.hpp"

namespace quadevo {

struct GenerationReport {
  int generation = 0;      // 0 = the initial population
  int generations = 0;     // N_gen
  std::int64_t budget = 0; // bp.budget: episodes requested at most (0 = none)
  std::int64_t evaluations = 0;        // episodes requested in this generation
  std::int64_t total_evaluations = 0;  // episodes requested so far
  std::int64_t simulated = 0;          // of them simulated (the rest came from the phenotype cache)
  std::int64_t total_simulated = 0;
  double best_fitness = 0.0, mean_fitness = 0.0, worst_fitness = 0.0;
  int best_joints = 0;
  std::string best_neurons_per_joint;
  int best_total_neurons = 0;
  double best_distance = 0.0, best_tilt = 0.0;
  bool best_fell = false;     // the best fell or diverged (not a walking gait, whatever its distance)
  double wall_seconds = 0.0;  // since the run started, summed over resumes
};

// How far the run is, in [0, 1]: generations against N_gen, or episodes
// against bp.budget, whichever is further.
double fraction_done(const GenerationReport& r);
// "gen 12/50", or with a budget "episodes 4208/5000 (gen 3)".
std::string progress_text(const GenerationReport& r);

struct RunOptions {
  std::filesystem::path dir;
  const std::atomic<bool>* stop = nullptr;  // raised by SIGINT
  std::function<void(const GenerationReport&)> on_generation;
  // After every batch inside a generation: (generation, episodes in it so far,
  // episodes in the run so far, wall seconds of the run so far).
  std::function<void(int, std::int64_t, std::int64_t, double)> on_batch;
  // Makes the run's evaluator from its configuration; empty: worker processes
  // on this machine (make_process_evaluator with config.workers). The MPI
  // evaluator (distributed/mpi_session.hpp) comes in here.
  std::function<std::unique_ptr<BatchEvaluator>(const RunConfig&)> make_evaluator;
  // What one genome's episode is, for a config with adapt.library (its input
  // files resolved): adapt/entry_episode.hpp's episode_factory. A run with
  // adapt.library is refused without it, and with make_evaluator.
  std::function<GenomeEpisodeFactory(const RunConfig&)> make_episode;
};

enum class RunOutcome { kFinished, kInterrupted };

// Start a new run in options.dir (created if missing). Refuses (InputError) a
// non-empty directory, whether or not it holds a run.
RunOutcome start_run(const RunConfig& config, const RunOptions& options);

// Continue the run in options.dir from its checkpoint (or from the start if it
// was killed before the first one). `workers` > 0 overrides the saved count.
RunOutcome resume_run(const RunOptions& options, int workers);

// True if the run in dir has nothing left to do: its checkpoint is of
// generation bp.generations, or the next generation would pass bp.budget.
// Throws InputError for a damaged checkpoint.
bool run_is_finished(const std::filesystem::path& dir);

// The run's finished.json (rundir/checkpoint.hpp); throws InputError naming the file and the field.
FinishedRecord read_finished(const std::filesystem::path& dir);

// True if dir holds a run of ours (its config.toml).
bool is_run_directory(const std::filesystem::path& dir);

std::string generations_csv_header();

// The run in `dir` as its last checkpoint left it, for measuring the next
// generation (quadevo bench --from): its configuration, the generation the
// checkpoint completed, its population and its phenotype cache.
struct CheckpointSnapshot {
  RunConfig config;
  int generation = -1;
  std::vector<Bacterium> population;
  PhenotypeCache cache;
};
// Throws InputError when `dir` holds no run or no checkpoint yet.
CheckpointSnapshot read_checkpoint(const std::filesystem::path& dir);

// Every episode the run in `dir` simulated, from its phenotypes.bin, in the
// order they were simulated, without changing the file: the records its
// checkpoint counts, or every whole record when it has no checkpoint. Throws
// InputError when `dir` holds no run, no cache (a committed run keeps none;
// a resume rebuilds it), or the cache of another world.
PhenotypeCache read_phenotypes(const std::filesystem::path& dir);

}  // namespace quadevo
