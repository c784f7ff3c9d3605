#include "bp/optimiser.hpp"

#include <algorithm>

#include "bp/optimisers_impl.hpp"
#include "core/error.hpp"
#include "genome/ops.hpp"

namespace quadevo {

void Optimiser::load_state(const std::string& text, const std::string& source) {
  if (!text.empty()) throw_input_error(source, "optimiser_state", "none for this algorithm", "a state");
}

void Optimiser::evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) {
  if (stop_ && stop_->load()) throw Interrupted{};
  evaluator_.evaluate(genomes, out);
  evaluations_ += static_cast<std::int64_t>(genomes.size());
  if (on_batch_) on_batch_(evaluations_);
}

const std::vector<std::string>& optimiser_names() {
  static const std::vector<std::string> names = {"bacterial", "cmaes", "ga", "random"};
  return names;
}

std::vector<Bacterium> best_of(std::vector<Bacterium> pool, std::size_t size) {
  const std::vector<int> order = rank_population(pool);
  std::vector<Bacterium> out;
  for (std::size_t k = 0; k < std::min(size, order.size()); ++k) out.push_back(std::move(pool[static_cast<std::size_t>(order[k])]));
  return out;
}

namespace {

// Bacterial Programming as an Optimiser: the paper's algorithm, unchanged.
class BacterialOptimiser final : public Optimiser {
 public:
  BacterialOptimiser(const RunConfig& config, BatchEvaluator& evaluator, const std::atomic<bool>* stop)
      : Optimiser(evaluator, stop), bp_(config, evaluator, stop) {
    bp_.set_batch_callback([this](std::int64_t n) {
      evaluations_ = n;
      if (on_batch_) on_batch_(n);
    });
  }
  std::vector<Bacterium> initial_population() override { return bp_.initial_population(); }
  void next_generation(std::vector<Bacterium>& population, int generation) override {
    bp_.bacterial_mutation(population, generation);
    bp_.gene_transfer(population, generation);
  }

 private:
  BacterialProgramming bp_;
};

// Random genomes from the same limits, the floor every optimiser must beat.
// Generation 0 is BP's initial population (the same streams); each later
// generation draws bp.individuals more, and the best bp.individuals seen stay.
class RandomSearch final : public Optimiser {
 public:
  RandomSearch(const RunConfig& config, BatchEvaluator& evaluator, const std::atomic<bool>* stop)
      : Optimiser(evaluator, stop), config_(config) {}
  std::vector<Bacterium> initial_population() override { return draw(kInitPhase, 0); }
  void next_generation(std::vector<Bacterium>& population, int generation) override {
    std::vector<Bacterium> pool = population;
    for (auto& b : draw(kRandomPhase, generation)) pool.push_back(std::move(b));
    population = best_of(std::move(pool), population.size());
  }

 private:
  // Generation 0 is BP's (initial_genome: random, or the seed genome and its
  // mutants); later generations are random genomes of their own streams.
  std::vector<Bacterium> draw(std::uint64_t phase, int generation) {
    const auto n = static_cast<std::size_t>(config_.bp.individuals);
    const std::optional<Genome> seed = phase == kInitPhase ? load_seed_genome(config_) : std::nullopt;
    std::vector<Bacterium> out(n);
    std::vector<const Genome*> batch;
    for (std::size_t i = 0; i < n; ++i) {
      if (phase == kInitPhase) {
        out[i].genome = initial_genome(config_, seed, static_cast<int>(i));
      } else {
        Rng rng = Rng::stream(config_.seed, {phase, static_cast<std::uint64_t>(generation), i});
        out[i].genome = random_genome(rng, config_.limits);
      }
      batch.push_back(&out[i].genome);
    }
    std::vector<EpisodeResult> results;
    evaluate(batch, results);
    for (std::size_t i = 0; i < n; ++i) out[i].result = results[i];
    return out;
  }
  const RunConfig& config_;
};

// A generational GA on the variable structure (docs/optimisers.md#ga):
// tournament selection, subtree crossover (gene transfer's operator), one
// node mutation (bacterial mutation's operator), and the best ga.elite kept.
class GeneticAlgorithm final : public Optimiser {
 public:
  GeneticAlgorithm(const RunConfig& config, BatchEvaluator& evaluator, const std::atomic<bool>* stop)
      : Optimiser(evaluator, stop), config_(config) {}

  std::vector<Bacterium> initial_population() override {
    RandomSearch first(config_, evaluator_, stop_);
    first.set_batch_callback(on_batch_);
    std::vector<Bacterium> pop = first.initial_population();
    evaluations_ += first.evaluations();
    return pop;
  }

  void next_generation(std::vector<Bacterium>& population, int generation) override {
    const std::size_t n = population.size();
    const std::size_t elite = std::min<std::size_t>(static_cast<std::size_t>(config_.ga.elite), n);
    std::vector<Bacterium> children(n - elite);
    std::vector<int> parent(children.size());
    std::vector<const Genome*> batch;
    std::vector<std::size_t> slot;
    for (std::size_t k = 0; k < children.size(); ++k) {
      Rng rng = Rng::stream(config_.seed, {kGaPhase, static_cast<std::uint64_t>(generation), k});
      parent[k] = tournament(rng, population);
      const int other = tournament(rng, population);
      Genome child = population[static_cast<std::size_t>(parent[k])].genome;
      if (rng.chance(config_.ga.crossover)) crossover(rng, population[static_cast<std::size_t>(other)].genome, child);
      if (rng.chance(config_.ga.mutation)) {
        const std::vector<NodeRef> nodes = enumerate_nodes(child);
        mutate_node(rng, child, nodes[rng.below(nodes.size())], config_.limits);
      }
      children[k].genome = std::move(child);
    }
    // A child identical to its first parent scores the same: not simulated.
    for (std::size_t k = 0; k < children.size(); ++k) {
      const Bacterium& p = population[static_cast<std::size_t>(parent[k])];
      if (children[k].genome == p.genome) {
        children[k].result = p.result;
      } else {
        slot.push_back(k);
        batch.push_back(&children[k].genome);
      }
    }
    std::vector<EpisodeResult> results;
    if (!batch.empty()) evaluate(batch, results);
    for (std::size_t i = 0; i < slot.size(); ++i) children[slot[i]].result = results[i];
    std::vector<Bacterium> next = best_of(population, elite);
    for (auto& c : children) next.push_back(std::move(c));
    population = std::move(next);
  }

 private:
  int tournament(Rng& rng, const std::vector<Bacterium>& pop) const {
    int best = static_cast<int>(rng.below(pop.size()));
    for (int t = 1; t < config_.ga.tournament; ++t) {
      const int c = static_cast<int>(rng.below(pop.size()));
      const auto& rc = pop[static_cast<std::size_t>(c)].result;
      const auto& rb = pop[static_cast<std::size_t>(best)].result;
      if (better(rc, rb) || (!better(rb, rc) && c < best)) best = c;
    }
    return best;
  }

  // A random subtree of `donor` over a random subtree of the same kind in `child`.
  void crossover(Rng& rng, const Genome& donor, Genome& child) const {
    const std::vector<NodeRef> from_nodes = enumerate_nodes(donor);
    const NodeRef from = from_nodes[rng.below(from_nodes.size())];
    std::vector<NodeRef> to_nodes;
    for (const NodeRef& node : enumerate_nodes(child))
      if (node.is_joint() == from.is_joint()) to_nodes.push_back(node);
    if (to_nodes.empty()) return;
    transfer_subtree(donor, from, child, to_nodes[rng.below(to_nodes.size())], config_.limits);
  }

  const RunConfig& config_;
};

}  // namespace

std::unique_ptr<Optimiser> make_optimiser(const RunConfig& config, BatchEvaluator& evaluator,
                                          const std::atomic<bool>* stop) {
  const std::string& a = config.bp.algorithm;
  if (a == "bacterial") return std::make_unique<BacterialOptimiser>(config, evaluator, stop);
  if (a == "random") return std::make_unique<RandomSearch>(config, evaluator, stop);
  if (a == "ga") return std::make_unique<GeneticAlgorithm>(config, evaluator, stop);
  if (a == "cmaes") return make_cmaes(config, evaluator, stop);
  std::string names;
  for (const auto& n : optimiser_names()) names += (names.empty() ? "" : ", ") + n;
  throw_input_error("bp.algorithm", "", "one of " + names, "\"" + a + "\"");
}

// ---- the fixed structure of CMA-ES ------------------------------------------

Genome FixedStructure::paper_shape() {
  Genome g;
  g.joints.resize(2);  // evolved joints 0 and 1: hip-x and knee (docs/model.md)
  for (auto& j : g.joints) {
    j.neurons.resize(2);
    j.neurons[0].op = 1;
    j.neurons[1].op = -1;
  }
  return g;
}

FixedStructure::FixedStructure(const Genome& shape, const GenomeLimits& limits) : shape_(shape), limits_(limits) {
  // Every synapse the genome allows: each other neuron on each leg relation, each sensor.
  for (int j = 0; j < shape_.joint_count(); ++j)
    for (int k = 0; k < static_cast<int>(shape_.joints[static_cast<std::size_t>(j)].neurons.size()); ++k) {
      NeuronNode& n = shape_.joints[static_cast<std::size_t>(j)].neurons[static_cast<std::size_t>(k)];
      n.motor.clear();
      n.sensory.clear();
      for (int rel = 0; rel < 4; ++rel)
        for (int jj = 0; jj < shape_.joint_count(); ++jj)
          for (int kk = 0; kk < static_cast<int>(shape_.joints[static_cast<std::size_t>(jj)].neurons.size()); ++kk) {
            if (rel == 0 && jj == j && kk == k) continue;  // no self synapse
            n.motor.push_back({static_cast<LegRelation>(rel), jj, kk, 0.0});
          }
      for (int s = 0; s < kSensorSources; ++s) n.sensory.push_back({static_cast<SensorSource>(s), 0.0});
      dimension_ += static_cast<int>(n.motor.size() + n.sensory.size());
    }
}

Genome FixedStructure::decode(const std::vector<double>& x) const {
  Genome g = shape_;
  std::size_t i = 0;
  auto scale = [&](double lo, double hi) { return lo + std::clamp(x[i++], 0.0, 1.0) * (hi - lo); };
  for (auto& j : g.joints)
    for (auto& n : j.neurons) {
      for (auto& m : n.motor) m.weight = scale(limits_.weight_min, limits_.weight_max);
      for (auto& s : n.sensory) s.weight = scale(limits_.sensor_min, limits_.sensor_max);
    }
  return g;
}

}  // namespace quadevo
