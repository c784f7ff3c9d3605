#pragma once
// The optimisers behind the run loop (bp/run.cpp), chosen by bp.algorithm:
// Bacterial Programming (the paper's), CMA-ES on a fixed structure (pagmo2),
// a genetic algorithm on the variable structure, and random search
// (docs/optimisers.md). All of them use the same world, fitness and
// evaluator, and draw every random number from a stream keyed by (seed,
// phase, generation, individual), so a run is the same bytes for any number
// of workers and after a kill and resume.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bp/bacterial.hpp"
#include "bp/evaluator.hpp"
#include "config/run_config.hpp"

namespace quadevo {

// A generation is what an optimiser does between two checkpoints. The
// population is what the checkpoint keeps and generations.csv summarises:
// bp.individuals genomes with their results, of which the best is the run's
// best so far (BP and the GA are elitist; CMA-ES and random search keep the
// best they have seen).
class Optimiser {
 public:
  virtual ~Optimiser() = default;
  // Generation 0, evaluated.
  virtual std::vector<Bacterium> initial_population() = 0;
  // Generation `generation` >= 1, from the population the previous one left.
  virtual void next_generation(std::vector<Bacterium>& population, int generation) = 0;
  // What the optimiser keeps beyond the population (CMA-ES: its mean,
  // covariance, step size, random engine and samples), as text for the
  // checkpoint; "" when there is none.
  virtual std::string save_state() const { return {}; }
  // Restores save_state()'s text. Throws InputError naming `source` when it is not ours.
  virtual void load_state(const std::string& text, const std::string& source);

  // Episodes requested so far.
  std::int64_t evaluations() const { return evaluations_; }
  // Called after every batch with evaluations().
  void set_batch_callback(std::function<void(std::int64_t)> callback) { on_batch_ = std::move(callback); }

 protected:
  Optimiser(BatchEvaluator& evaluator, const std::atomic<bool>* stop) : evaluator_(evaluator), stop_(stop) {}
  // One batch: throws Interrupted first when the stop flag is up.
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out);

  BatchEvaluator& evaluator_;
  const std::atomic<bool>* stop_;
  std::int64_t evaluations_ = 0;
  std::function<void(std::int64_t)> on_batch_;
};

// The names bp.algorithm accepts, the default first.
const std::vector<std::string>& optimiser_names();

// The optimiser of config.bp.algorithm. Throws InputError for settings the
// algorithm cannot use (CMA-ES needs bp.individuals >= 5; its structure file
// must hold a valid genome).
std::unique_ptr<Optimiser> make_optimiser(const RunConfig& config, BatchEvaluator& evaluator,
                                          const std::atomic<bool>* stop);

// The template genome of cmaes.structure: FixedStructure::paper_shape() for
// "paper", else the genome file at `path` (any structure: 1-4 joints, 1-8
// neurons a joint). Throws InputError "cmaes.structure: <file>: ...".
Genome load_cmaes_structure(const std::string& structure, const GenomeLimits& limits);

// Keeps the best `size` of `pool` (stable: ties keep the earlier), best first.
std::vector<Bacterium> best_of(std::vector<Bacterium> pool, std::size_t size);

// The fixed structure CMA-ES searches (docs/optimisers.md#cma-es): the joints,
// neurons and joint operators of a template genome, with every synapse the
// genome allows present; a point in [0, 1]^dimension sets every weight,
// scaled into the weight ranges.
class FixedStructure {
 public:
  FixedStructure(const Genome& shape, const GenomeLimits& limits);
  // The paper's flat structure: hip-x and knee, a + and a - neuron each.
  static Genome paper_shape();
  int dimension() const { return dimension_; }
  Genome decode(const std::vector<double>& x) const;

 private:
  Genome shape_;
  GenomeLimits limits_;
  int dimension_ = 0;
};

}  // namespace quadevo
