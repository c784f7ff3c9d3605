#include "bp/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "bp/bacterial.hpp"
#include "rundir/checkpoint.hpp"
#include "bp/optimiser.hpp"
#include "bp/phenotype_cache.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"
#include "core/files.hpp"
#include "core/json_text.hpp"
#include "eval/trials.hpp"
#include "genome/json.hpp"
#include "rundir/run_directory.hpp"

namespace quadevo {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct RunState {
  int next_generation = 0;  // 0 = the initial population is still to be made
  std::vector<Bacterium> population;
  std::vector<std::string> rows;  // generations.csv rows so far
  std::int64_t total_evaluations = 0;  // requested
  std::int64_t total_simulated = 0;
  PhenotypeCache cache;
  std::size_t cache_saved = 0;  // records in phenotypes.bin
  double wall_seconds = 0.0;
  int best_generation = 0;  // generation that found the current best
  double best_fitness = INFINITY;
  int best_neurons = 0;     // active_neurons of that best (for bp.parsimony's order)
  std::string optimiser_state;  // Optimiser::save_state() at the checkpoint
  bool budget_reached = false;
  // With [trials]: the best's trials replayed for best.json's meta.trials,
  // kept for the genome they belong to (the best changes seldom).
  std::unique_ptr<TrialsEpisode> trials_replay;
  std::string trials_genome;  // genome_to_text of the genome `trials_meta` belongs to
  json trials_meta;
};

// Thrown before a batch that would take the run past bp.budget.
struct BudgetReached {};

// Counts the episodes requested (above the phenotype cache, as generations.csv
// does) and refuses a batch that would pass the budget: the run then ends
// at its last whole generation, which used no more than the budget.
class BudgetEvaluator final : public BatchEvaluator {
 public:
  BudgetEvaluator(BatchEvaluator& inner, std::int64_t budget, std::int64_t requested)
      : inner_(inner), budget_(budget), requested_(requested) {}
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    admit(genomes.size());
    inner_.evaluate(genomes, out);
    episodes_ = inner_.episodes();
  }
  void evaluate_bounded(const std::vector<const Genome*>& genomes, const std::vector<double>& bounds,
                        std::vector<EpisodeResult>& out) override {
    admit(genomes.size());
    inner_.evaluate_bounded(genomes, bounds, out);
    episodes_ = inner_.episodes();
  }
  int workers() const override { return inner_.workers(); }
  double idle_worker_seconds() const override { return inner_.idle_worker_seconds(); }
  // The generation began at the checkpoint's count again (a resumed run).
  void restart_at(std::int64_t requested) { requested_ = requested; }

 private:
  void admit(std::size_t batch) {
    const auto n = static_cast<std::int64_t>(batch);
    if (budget_ > 0 && requested_ + n > budget_) throw BudgetReached{};
    requested_ += n;
  }

  BatchEvaluator& inner_;
  std::int64_t budget_;
  std::int64_t requested_;
};

std::string csv_row(const GenerationReport& r) {
  std::ostringstream s;
  s << r.generation << ',' << r.evaluations << ',' << format_double(r.best_fitness) << ','
    << format_double(r.mean_fitness) << ',' << format_double(r.worst_fitness) << ',' << r.best_joints << ','
    << r.best_neurons_per_joint << ',' << r.best_total_neurons << ',' << format_double(r.best_distance) << ','
    << format_double(r.best_tilt) << ',' << r.evaluations << ',' << r.simulated << ',' << (r.best_fell ? 1 : 0) << ',';
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.3f", r.wall_seconds);
  s << wall;
  return s.str();
}

// The best_* columns describe the candidate that ranks first under the run's
// order (with bp.parsimony, not always the lowest fitness): best.json's genome.
GenerationReport summarize(const std::vector<Bacterium>& pop, const CandidateOrder& ranking, int generation,
                           int generations) {
  GenerationReport r;
  r.generation = generation;
  r.generations = generations;
  const std::vector<int> order = rank_population(pop, ranking);
  const Bacterium& best = pop[static_cast<std::size_t>(order.front())];
  r.best_fitness = best.result.fitness;
  r.worst_fitness = pop[static_cast<std::size_t>(order.back())].result.fitness;
  double sum = 0.0;
  for (const auto& b : pop) sum += b.result.fitness;
  r.mean_fitness = sum / static_cast<double>(pop.size());
  r.best_joints = best.genome.joint_count();
  r.best_neurons_per_joint = best.genome.neurons_per_joint_text();
  r.best_total_neurons = 4 * best.genome.neurons_per_leg();
  r.best_distance = best.result.distance;
  r.best_tilt = best.result.tilt;
  r.best_fell = best.result.fell || best.result.diverged;
  return r;
}

json genome_meta(const RunConfig& config, const Bacterium& b, int generation) {
  return json{{"result", result_to_json(b.result)},
              {"generation", generation},
              {"seed", config.seed},
              {"terrain", config.terrain}};
}

// Each trial's result of `genome`, as best.json's meta.trials lists them:
// the world's spec and its result, in the listed order.
json trials_meta(const TrialsEpisode& episode, const std::vector<EpisodeResult>& results) {
  json trials = json::array();
  for (std::size_t i = 0; i < results.size(); ++i)
    trials.push_back({{"world", to_string(episode.set().specs[i])}, {"result", result_to_json(results[i])}});
  return trials;
}

// What the phenotype cache's file is bound to: the run's config.toml as it
// lies in the run directory, with its worker count read as 0 (a resume may
// use other workers). Taken from the file, not from a re-serialized config,
// so that a later version that adds config keys still resumes older runs.
std::uint64_t world_fingerprint(const fs::path& dir) {
  std::string text = read_file(RunDirectory(dir).config());
  const std::string key = "\nworkers = ";
  const auto at = text.find(key);
  if (at != std::string::npos) {
    const auto from = at + key.size();
    const auto to = text.find_first_not_of("0123456789", from);
    text = text.substr(0, from) + "0" + text.substr(to);
  }
  std::uint64_t h = 0x6a09e667f3bcc908ULL;
  for (unsigned char ch : text) h = mix64(h ^ ch);
  return h;
}

// best.json: the best of the population as it stands, with the generation that found it.
void write_best(const fs::path& dir, const RunConfig& config, RunState& st) {
  const Bacterium& best =
      st.population[static_cast<std::size_t>(rank_population(st.population, CandidateOrder(config.bp)).front())];
  json meta = genome_meta(config, best, st.best_generation);
  if (config.trials.active()) {
    const std::string text = genome_to_text(best.genome);
    if (text != st.trials_genome) {
      if (!st.trials_replay)
        st.trials_replay = std::make_unique<TrialsEpisode>(
            make_trial_set(config.world, config.trials, config.seed, RunDirectory(dir).config().string()));
      st.trials_meta = trials_meta(*st.trials_replay, st.trials_replay->run_each(best.genome));
      st.trials_genome = text;
    }
    meta["aggregate"] = to_string(config.trials.aggregate);
    meta["trials"] = st.trials_meta;
  }
  write_file_atomic(RunDirectory(dir).best(), genome_to_text(best.genome, meta));
}

void save_generation(const fs::path& dir, const RunConfig& config, RunState& st, int generation) {
  const std::vector<int> order = rank_population(st.population, CandidateOrder(config.bp));
  const Bacterium& best = st.population[static_cast<std::size_t>(order.front())];

  fs::create_directories(RunDirectory(dir).history());
  write_file_atomic(RunDirectory(dir).history_file(generation), genome_to_text(best.genome, genome_meta(config, best, generation)));
  write_best(dir, config, st);

  std::string csv = generations_csv_header() + "\n";
  for (const auto& row : st.rows) csv += row + "\n";
  write_file_atomic(RunDirectory(dir).generations(), csv);

  // The cache's new records, flushed before the checkpoint that counts them.
  st.cache.append_to_file(RunDirectory(dir).phenotypes(), st.cache_saved, world_fingerprint(dir));
  st.cache_saved = st.cache.size();

  // Last: the checkpoint says this generation is complete.
  Checkpoint c;
  c.generation = generation;
  c.total_evaluations = st.total_evaluations;
  c.total_simulated = st.total_simulated;
  c.phenotype_cache_records = st.cache_saved;
  c.wall_seconds = st.wall_seconds;
  c.best_generation = st.best_generation;
  c.rows = st.rows;
  c.population = st.population;
  c.optimiser_state = st.optimiser_state;
  c.budget_reached = st.budget_reached;
  write_file_atomic(RunDirectory(dir).checkpoint(), checkpoint_to_text(c));
}

// A checkpoint from before best_fell was added holds rows without it: the
// cell stays empty ("not known"), in front of wall_seconds, which stays last.
std::vector<std::string> with_current_columns(std::vector<std::string> rows) {
  const std::string header = generations_csv_header();
  const auto columns = std::count(header.begin(), header.end(), ',') + 1;
  for (std::string& row : rows) {
    const auto fields = std::count(row.begin(), row.end(), ',') + 1;
    if (fields + 1 == columns) {
      const std::size_t wall = row.rfind(',');
      row = row.substr(0, wall) + "," + row.substr(wall);
    }
  }
  return rows;
}

// finished.json: written once, when the run ends, so that a finished run
// needs no checkpoint to be known as finished (a committed study keeps none).
void write_finished(const fs::path& dir, const RunState& st, int last_generation) {
  FinishedRecord f;
  f.generation = last_generation;
  f.budget_reached = st.budget_reached;
  f.total_evaluations = st.total_evaluations;
  f.total_simulated = st.total_simulated;
  f.wall_seconds = st.wall_seconds;
  f.best_generation = st.best_generation;
  write_file_atomic(RunDirectory(dir).finished(), finished_to_text(f));
}

// `resuming`: this process continues the run, so the cache file is cut back
// to the checkpoint; otherwise (a reader such as bench) it is left as it is.
RunState load_checkpoint(const fs::path& dir, const RunConfig& config, bool resuming = true) {
  RunState st;
  const fs::path path = RunDirectory(dir).checkpoint();
  if (!fs::exists(path)) {  // killed before generation 0 was saved: start over
    if (resuming) fs::remove(RunDirectory(dir).phenotypes());
    return st;
  }
  // Every field is checked before anything in the directory changes.
  Checkpoint c = checkpoint_from_text(read_file(path), path.string(), config);
  st.next_generation = c.generation + 1;
  st.total_evaluations = c.total_evaluations;
  st.total_simulated = c.total_simulated;
  st.cache_saved = c.phenotype_cache_records;
  st.wall_seconds = c.wall_seconds;
  st.best_generation = c.best_generation;
  st.rows = with_current_columns(std::move(c.rows));
  st.population = std::move(c.population);
  st.optimiser_state = std::move(c.optimiser_state);
  st.budget_reached = c.budget_reached;
  const Bacterium& best =
      st.population[static_cast<std::size_t>(rank_population(st.population, CandidateOrder(config.bp)).front())];
  st.best_fitness = best.result.fitness;
  st.best_neurons = active_neurons(best.genome);
  if (st.cache_saved > 0 && !fs::exists(RunDirectory(dir).phenotypes())) {
    // A run committed without its cache (docs/study.md#what-a-committed-run-keeps):
    // the cache is exact, so it starts empty and the scores are the same;
    // only the simulated counts of the generations to come are higher.
    if (resuming)
      std::fprintf(stderr, "%s: missing; the phenotype cache starts empty (the same scores, more episodes simulated)\n",
                   RunDirectory(dir).phenotypes().c_str());
    st.cache_saved = 0;
    return st;
  }
  st.cache = PhenotypeCache::load_file(RunDirectory(dir).phenotypes(), st.cache_saved, world_fingerprint(dir), resuming);
  return st;
}

// The episode kind of `config` (its input files resolved), refused where
// the options cannot run it.
GenomeEpisodeFactory run_episode_factory(const RunConfig& config, const RunOptions& options, const std::string& where) {
  if (config.trials.active()) return trials_episode_factory(make_trial_set(config.world, config.trials, config.seed, where));
  if (config.adapt.library.empty()) return {};
  if (!options.make_episode)
    throw_input_error(where, "adapt.library", "\"\" here: this command runs plain episodes only", "\"" + config.adapt.library + "\"");
  if (options.make_evaluator)
    throw_input_error(where, "adapt.library",
                      "\"\" with another evaluator than local worker processes (adaptive-loop episodes run on this machine only)",
                      "\"" + config.adapt.library + "\"");
  return options.make_episode(config);
}

RunOutcome execute(const RunConfig& config, const RunOptions& options, RunState st, GenomeEpisodeFactory episode = {}) {
  // A run's input files are the copies in its directory (start_run).
  const RunConfig resolved = with_run_inputs(config, options.dir);
  if (!episode) episode = run_episode_factory(resolved, options, RunDirectory(options.dir).config().string());
  auto workers = options.make_evaluator ? options.make_evaluator(config)
                                        : make_process_evaluator(config.world, config.workers, std::move(episode));
  // With the cache off every genome is simulated (the cache stays empty).
  // An adaptive-loop episode is not a function of the phenotype alone: a
  // switch carries the oscillator state over by raw joint and neuron index
  // (adapt/controller.hpp), so silent neurons matter there, and the cache is off.
  const bool cache_on = config.bp.phenotype_cache && config.adapt.library.empty();
  PhenotypeCache unused;
  CachingEvaluator evaluator(*workers, config.world.cpg.coupling, cache_on ? st.cache : unused, cache_on);
  BudgetEvaluator budgeted(evaluator, config.bp.budget, st.total_evaluations);
  std::unique_ptr<Optimiser> opt = make_optimiser(resolved, budgeted, options.stop);
  if (st.next_generation > 0) opt->load_state(st.optimiser_state, (RunDirectory(options.dir).checkpoint()).string());
  const CandidateOrder ranking(config.bp);
  const auto t0 = std::chrono::steady_clock::now();
  const double wall_before = st.wall_seconds;
  std::int64_t simulated_before = 0;  // evaluator.episodes() when the generation began
  auto finish_generation = [&](int generation, std::int64_t evaluations) {
    const std::int64_t simulated = evaluator.episodes() - simulated_before;
    simulated_before = evaluator.episodes();
    st.total_evaluations += evaluations;
    st.total_simulated += simulated;
    st.wall_seconds = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    GenerationReport r = summarize(st.population, ranking, generation, config.bp.generations);
    EpisodeResult best_so_far;
    best_so_far.fitness = st.best_fitness;
    EpisodeResult best_now;
    best_now.fitness = r.best_fitness;
    if (ranking.before(best_now, r.best_total_neurons, best_so_far, st.best_neurons) || generation == 0) {
      st.best_fitness = r.best_fitness;
      st.best_neurons = r.best_total_neurons;
      st.best_generation = generation;
    }
    r.budget = config.bp.budget;
    r.evaluations = evaluations;
    r.total_evaluations = st.total_evaluations;
    r.simulated = simulated;
    r.total_simulated = st.total_simulated;
    r.wall_seconds = st.wall_seconds;
    st.rows.push_back(csv_row(r));
    save_generation(options.dir, config, st, generation);
    if (options.on_generation) options.on_generation(r);
  };
  int current_generation = st.next_generation;
  std::int64_t generation_start = 0;
  if (options.on_batch) {
    opt->set_batch_callback([&](std::int64_t evaluations) {
      const double wall = wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      options.on_batch(current_generation, evaluations - generation_start,
                       st.total_evaluations + evaluations - generation_start, wall);
    });
  }
  try {
    if (st.next_generation == 0) {
      st.population = opt->initial_population();
      st.optimiser_state = opt->save_state();
      finish_generation(0, opt->evaluations());
      st.next_generation = 1;
    }
    for (int g = st.next_generation; g <= config.bp.generations; ++g) {
      const std::int64_t before = opt->evaluations();
      current_generation = g;
      generation_start = before;
      opt->next_generation(st.population, g);
      st.optimiser_state = opt->save_state();
      finish_generation(g, opt->evaluations() - before);
    }
  } catch (const Interrupted&) {
    return RunOutcome::kInterrupted;
  } catch (const BudgetReached&) {
    // The generation in progress would pass bp.budget: the last whole one ends the run.
    const fs::path path = RunDirectory(options.dir).checkpoint();
    Checkpoint c = checkpoint_from_text(read_file(path), path.string(), config);
    c.budget_reached = true;
    write_file_atomic(path, checkpoint_to_text(c));
    st.budget_reached = true;
  }
  write_finished(options.dir, st, static_cast<int>(st.rows.size()) - 1);
  return RunOutcome::kFinished;
}

// A kill during write_file_atomic leaves its temporary "<name>.tmp.<pid>"
// behind (the real file is intact); a resumed run clears them.
void remove_stale_temporaries(const fs::path& dir) {
  for (const fs::path& d : {dir, RunDirectory(dir).history()}) {  // phenotypes.bin is cut back by its loader
    if (!fs::is_directory(d)) continue;
    for (const auto& e : fs::directory_iterator(d)) {
      const std::string name = e.path().filename().string();
      const auto at = name.rfind(".tmp.");
      if (at != std::string::npos && at + 5 < name.size() &&
          name.find_first_not_of("0123456789", at + 5) == std::string::npos)
        fs::remove(e.path());
    }
  }
}

}  // namespace

double fraction_done(const GenerationReport& r) {
  double done = r.generations > 0 ? static_cast<double>(r.generation) / r.generations : 1.0;
  if (r.budget > 0) done = std::max(done, static_cast<double>(r.total_evaluations) / static_cast<double>(r.budget));
  return std::min(done, 1.0);
}

std::string progress_text(const GenerationReport& r) {
  if (r.budget > 0)
    return "episodes " + std::to_string(r.total_evaluations) + "/" + std::to_string(r.budget) + " (gen " +
           std::to_string(r.generation) + ")";
  return "gen " + std::to_string(r.generation) + "/" + std::to_string(r.generations);
}

std::string generations_csv_header() {
  return "generation,evaluations,best_fitness,mean_fitness,worst_fitness,best_joints,best_neurons_per_joint,"
         "best_total_neurons,best_distance,best_tilt,requested,simulated,best_fell,wall_seconds";
}

bool is_run_directory(const fs::path& dir) {
  const fs::path cfg = RunDirectory(dir).config();
  if (!fs::is_regular_file(cfg)) return false;
  return read_file(cfg).rfind("# quadevo run configuration", 0) == 0;
}

RunOutcome start_run(const RunConfig& config, const RunOptions& options) {
  const fs::path& dir = options.dir;
  if (fs::exists(dir)) {
    if (!fs::is_directory(dir)) throw_input_error(dir.string(), "", "a directory for the run", "a file");
    if (!fs::is_empty(dir)) {
      if (is_run_directory(dir))
        throw InputError(dir.string() + ": holds a run already; continue it with `quadevo evolve --resume " +
                         dir.string() + "` or choose a new --out directory");
      throw InputError(dir.string() + ": expected an empty or new directory for the run, got a non-empty directory that holds no quadevo run");
    }
  }
  // The input files (CMA-ES's structure, the seed genome) are read and
  // checked before anything is written, then copied into the run: a later
  // change of a file must not change how this run resumes, and the directory
  // must resume from anywhere.
  RunConfig saved = config;
  load_seed_genome(config);
  if (config.bp.algorithm == "cmaes") load_cmaes_structure(config.cmaes.structure, config.limits);
  load_bp_structure(config);
  GenomeEpisodeFactory episode = run_episode_factory(config, options, "config");
  std::vector<std::pair<fs::path, std::string>> copies;
  for (const EmbeddedFile& f : embedded_files(saved)) {
    copies.emplace_back(f.copy(RunDirectory(dir)), read_file(*f.value));
    *f.value = copies.back().first.filename().string();
  }
  fs::create_directories(dir);
  for (const auto& [path, text] : copies) write_file_atomic(path, text);
  // The run's config embeds its robot: a later change of the robot file or
  // of the built-in robot must not change how this run replays or resumes.
  saved.embedded_robot = config.world.robot;
  write_file_atomic(RunDirectory(dir).config(), config_to_toml(saved));
  return execute(saved, options, RunState{}, std::move(episode));
}

CheckpointSnapshot read_checkpoint(const fs::path& dir) {
  if (!is_run_directory(dir))
    throw InputError(dir.string() + ": expected a run directory made by `quadevo evolve` (with its config.toml), got none");
  CheckpointSnapshot snap;
  snap.config = load_config_file((RunDirectory(dir).config()).string());
  if (!fs::exists(RunDirectory(dir).checkpoint()))
    throw_input_error((RunDirectory(dir).checkpoint()).string(), "", "a checkpoint (the run has no finished generation yet)", "none");
  RunState st = load_checkpoint(dir, snap.config, false);
  snap.generation = st.next_generation - 1;
  snap.population = std::move(st.population);
  snap.cache = std::move(st.cache);
  return snap;
}

PhenotypeCache read_phenotypes(const fs::path& dir) {
  if (!is_run_directory(dir))
    throw InputError(dir.string() + ": expected a run directory made by `quadevo evolve` (with its config.toml), got none");
  const fs::path path = RunDirectory(dir).phenotypes();
  if (!fs::is_regular_file(path))
    throw_input_error(path.string(), "", "the run's phenotype cache (a committed run keeps none; `quadevo resume` rebuilds it)",
                      "no file");
  std::size_t count = PhenotypeCache::records_in_file(path);
  if (fs::exists(RunDirectory(dir).checkpoint())) {
    const RunConfig config = load_config_file(RunDirectory(dir).config().string());
    count = checkpoint_from_text(read_file(RunDirectory(dir).checkpoint()), RunDirectory(dir).checkpoint().string(), config)
                .phenotype_cache_records;
  }
  return PhenotypeCache::load_file(path, count, world_fingerprint(dir), false);
}

FinishedRecord read_finished(const fs::path& dir) {
  const fs::path path = RunDirectory(dir).finished();
  return finished_from_text(read_file(path), path.string());
}

bool run_is_finished(const fs::path& dir) {
  if (!is_run_directory(dir)) return false;
  if (fs::is_regular_file(RunDirectory(dir).finished())) {
    read_finished(dir);  // a damaged file is refused, not taken as "unfinished"
    return true;
  }
  if (!fs::is_regular_file(RunDirectory(dir).checkpoint())) return false;
  const RunConfig config = load_config_file((RunDirectory(dir).config()).string());
  const Checkpoint c = checkpoint_from_text(read_file(RunDirectory(dir).checkpoint()), (RunDirectory(dir).checkpoint()).string(), config);
  return c.generation >= config.bp.generations || c.budget_reached;
}

RunOutcome resume_run(const RunOptions& options, int workers) {
  const fs::path& dir = options.dir;
  if (!is_run_directory(dir))
    throw InputError(dir.string() + ": expected a run directory made by `quadevo evolve` (with its config.toml), got none");
  RunConfig config = load_config_file((RunDirectory(dir).config()).string());
  if (workers > 0) config.workers = workers;
  // A finished run (finished.json) needs no checkpoint: a committed one has none.
  if (fs::is_regular_file(RunDirectory(dir).finished()) && !fs::is_regular_file(RunDirectory(dir).checkpoint())) {
    read_finished(dir);
    return RunOutcome::kFinished;
  }
  RunState st = load_checkpoint(dir, config);  // a bad checkpoint is refused before anything changes
  remove_stale_temporaries(dir);
  // A deleted best.json is the checkpoint's best: the same bytes as before.
  if (st.next_generation > 0 && !fs::exists(RunDirectory(dir).best())) {
    write_best(dir, config, st);
    std::fprintf(stderr, "%s: was missing; written again from checkpoint.json\n", (RunDirectory(dir).best()).c_str());
  }
  if (st.next_generation > config.bp.generations || st.budget_reached) {
    // A run that finished before finished.json existed gets it now.
    if (!fs::is_regular_file(RunDirectory(dir).finished())) write_finished(dir, st, st.next_generation - 1);
    return RunOutcome::kFinished;
  }
  return execute(config, options, std::move(st));
}

}  // namespace quadevo
