#pragma once
// Bacterial Programming (paper Section III; Botzheim et al.): bacterial
// mutation with clones, then gene transfer. Every random stream is derived
// from (seed, phase, generation, individual), so the result does not depend on
// how the evaluator spreads the batches.
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "config/run_config.hpp"
#include "bp/evaluator.hpp"
#include "eval/episode.hpp"
#include "genome/genome.hpp"
#include "rundir/population.hpp"

namespace quadevo {

// One gene transfer, for logs and tests.
struct Infection {
  int source = 0;       // population index
  int destination = 0;  // population index
  int source_rank = 0;  // 0 = best, after sorting
  int destination_rank = 0;
};

// Thrown when the stop flag was raised between two batches.
struct Interrupted {};

// Lower fitness is better; NaN ranks last; ties keep the lower index first.
bool better(const EpisodeResult& a, const EpisodeResult& b);

// The neurons that parsimony counts: the motor neurons of the mirrored
// network, 4 x the neurons of one leg (the paper's "16 neurons").
int active_neurons(const Genome& g);

// How BP orders two candidates (bp.parsimony; docs/model.md#parsimony). By
// fitness alone (better() above), or lexicographically: by fitness bucket
// floor(f / epsilon) first, then active neurons (fewer first), then fitness.
// Buckets, not "differs by less than epsilon", because that relation is not
// transitive and a sort needs a strict weak order.
class CandidateOrder {
 public:
  CandidateOrder() = default;  // fitness alone
  explicit CandidateOrder(const BpParams& bp);

  bool parsimony() const { return parsimony_; }
  // Whether a ranks strictly before b.
  bool before(const EpisodeResult& a, int neurons_a, const EpisodeResult& b, int neurons_b) const;
  bool before(const Bacterium& a, const Bacterium& b) const;
  // The racing bound of a clone with `clone_neurons` neurons against the
  // candidate it must beat: a clone whose (worst-of-trials) fitness is at
  // least this cannot rank before `incumbent`. Never below the exact edge, so
  // racing stays exact.
  double racing_bound(const EpisodeResult& incumbent, int incumbent_neurons, int clone_neurons) const;

 private:
  double bucket(double fitness) const;
  bool parsimony_ = false;
  double epsilon_ = 0.0;
};

// Population indices, best first under `order`; ties keep the lower index first.
std::vector<int> rank_population(const std::vector<Bacterium>& pop, const CandidateOrder& order = CandidateOrder());

// The genome of bp.seed_genome, checked against the run's limits; none when
// the key is empty. Throws InputError "bp.seed_genome: <file>: ...".
std::optional<Genome> load_seed_genome(const RunConfig& config);

// The structure of bp.structure, checked against the run's limits; none when
// the key is empty. Throws InputError "bp.structure: <file>: ...".
std::optional<Genome> load_bp_structure(const RunConfig& config);

// Bacterium i of generation 0, from the stream (seed, generation 0's phase, 0, i):
// a random genome, or with a seed genome the seed itself (i = 0) and the seed
// with one node, drawn at random, mutated (i > 0).
Genome initial_genome(const RunConfig& config, const std::optional<Genome>& seed, int i);

class BacterialProgramming {
 public:
  BacterialProgramming(const RunConfig& config, BatchEvaluator& evaluator,
                       const std::atomic<bool>* stop = nullptr);

  // Generation 0: N_ind bacteria (initial_genome), evaluated.
  std::vector<Bacterium> initial_population();

  // Bacterial mutation of every bacterium (they advance in lockstep, one node
  // per step, so each step is one large batch). Never makes a bacterium worse.
  void bacterial_mutation(std::vector<Bacterium>& pop, int generation);

  // N_inf gene transfers from the superior half into the inferior half.
  std::vector<Infection> gene_transfer(std::vector<Bacterium>& pop, int generation);

  // Episodes simulated so far (identical genomes are not re-simulated).
  std::int64_t evaluations() const { return evaluations_; }

  // Dispatch the clones of the parents with the longest episodes first (the
  // default); off keeps population order. Either way the same results.
  void set_longest_first(bool on) { longest_first_ = on; }

  // Called after every batch with the episodes simulated so far, for progress displays.
  void set_batch_callback(std::function<void(std::int64_t)> callback) { on_batch_ = std::move(callback); }

 private:
  // With `bounds`: genome k is selected only if it beats bounds[k] (racing).
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out,
                const std::vector<double>* bounds = nullptr);
  void check_stop() const;
  // mutate_node, but with bp.structure a joint node keeps its neuron count and
  // operators: each of its neurons gets new synapses instead; with
  // bp.mutation = "perturb" a neuron is perturbed (perturb_neuron), not drawn anew.
  void mutate(Rng& rng, Genome& g, NodeRef node) const;

  const RunConfig& config_;
  CandidateOrder order_;
  std::optional<Genome> structure_;  // bp.structure
  bool perturb_;                     // bp.mutation = "perturb"
  BatchEvaluator& evaluator_;
  const std::atomic<bool>* stop_;
  std::int64_t evaluations_ = 0;
  bool longest_first_ = true;
  std::function<void(std::int64_t)> on_batch_;
};

}  // namespace quadevo
