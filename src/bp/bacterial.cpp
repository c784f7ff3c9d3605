#include "bp/bacterial.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "genome/json.hpp"
#include "genome/ops.hpp"
#include "bp/optimiser.hpp"

namespace quadevo {

namespace {

// Phases of the random streams: Rng::stream(seed, {phase, generation, individual}).
enum Phase : std::uint64_t { kInit = 1, kMutation = 2, kTransfer = 3 };

bool node_exists(const Genome& g, NodeRef n) {
  if (n.joint < 0 || n.joint >= g.joint_count()) return false;
  return n.is_joint() || n.neuron < static_cast<int>(g.joints[static_cast<std::size_t>(n.joint)].neurons.size());
}

template <class T>
void shuffle(Rng& rng, std::vector<T>& v) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
}

}  // namespace

bool better(const EpisodeResult& a, const EpisodeResult& b) {
  const double fa = std::isnan(a.fitness) ? INFINITY : a.fitness;
  const double fb = std::isnan(b.fitness) ? INFINITY : b.fitness;
  return fa < fb;
}

int active_neurons(const Genome& g) { return 4 * g.neurons_per_leg(); }

CandidateOrder::CandidateOrder(const BpParams& bp)
    : parsimony_(bp.parsimony == "lexicographic"), epsilon_(bp.parsimony_epsilon) {}

double CandidateOrder::bucket(double fitness) const {
  if (std::isnan(fitness)) return INFINITY;
  if (epsilon_ <= 0.0 || std::isinf(fitness)) return fitness;
  return std::floor(fitness / epsilon_);
}

bool CandidateOrder::before(const EpisodeResult& a, int neurons_a, const EpisodeResult& b, int neurons_b) const {
  if (!parsimony_) return better(a, b);
  const double ba = bucket(a.fitness), bb = bucket(b.fitness);
  if (ba != bb) return ba < bb;
  if (neurons_a != neurons_b) return neurons_a < neurons_b;
  return better(a, b);
}

bool CandidateOrder::before(const Bacterium& a, const Bacterium& b) const {
  return before(a.result, active_neurons(a.genome), b.result, active_neurons(b.genome));
}

double CandidateOrder::racing_bound(const EpisodeResult& incumbent, int incumbent_neurons, int clone_neurons) const {
  const double f = incumbent.fitness;
  if (!parsimony_ || clone_neurons == incumbent_neurons || std::isnan(f) || std::isinf(f)) return f;
  // With epsilon 0 the bucket is the fitness: fewer neurons also win a tie.
  if (epsilon_ <= 0.0) return clone_neurons < incumbent_neurons ? std::nextafter(f, INFINITY) : f;
  // Fewer neurons win anywhere below the bucket's upper edge, more neurons only
  // below its lower edge. The margin covers the rounding of f / epsilon, so a
  // clone stopped at the bound could not have ranked first.
  const double edge = (bucket(f) + (clone_neurons < incumbent_neurons ? 1.0 : 0.0)) * epsilon_;
  return edge + 1e-9 * std::max(std::abs(edge), epsilon_);
}

std::vector<int> rank_population(const std::vector<Bacterium>& pop, const CandidateOrder& order) {
  std::vector<int> ranks(pop.size());
  std::iota(ranks.begin(), ranks.end(), 0);
  std::stable_sort(ranks.begin(), ranks.end(), [&](int a, int b) {
    return order.before(pop[static_cast<std::size_t>(a)], pop[static_cast<std::size_t>(b)]);
  });
  return ranks;
}

BacterialProgramming::BacterialProgramming(const RunConfig& config, BatchEvaluator& evaluator,
                                           const std::atomic<bool>* stop)
    : config_(config),
      order_(config.bp),
      structure_(load_bp_structure(config)),
      perturb_(config.bp.mutation == "perturb"),
      evaluator_(evaluator),
      stop_(stop) {}

void BacterialProgramming::mutate(Rng& rng, Genome& g, NodeRef node) const {
  // bp.mutation: a neuron node is drawn anew (the paper) or perturbed; a joint
  // node keeps the paper's structural mutation either way.
  auto mutate_neuron = [&](NodeRef n) {
    if (perturb_) perturb_neuron(rng, g, n, config_.bp.mutation_sigma, config_.limits);
    else mutate_node(rng, g, n, config_.limits);
  };
  if (!node.is_joint()) {
    mutate_neuron(node);
    return;
  }
  if (!structure_) {
    mutate_node(rng, g, node, config_.limits);
    return;
  }
  const int neurons = static_cast<int>(g.joints[static_cast<std::size_t>(node.joint)].neurons.size());
  for (int k = 0; k < neurons; ++k) mutate_neuron(NodeRef{node.joint, k});
}

void BacterialProgramming::check_stop() const {
  if (stop_ && stop_->load()) throw Interrupted{};
}

void BacterialProgramming::evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out,
                                    const std::vector<double>* bounds) {
  check_stop();
  if (bounds) evaluator_.evaluate_bounded(genomes, *bounds, out);
  else evaluator_.evaluate(genomes, out);
  evaluations_ += static_cast<std::int64_t>(genomes.size());
  if (on_batch_) on_batch_(evaluations_);
}

std::optional<Genome> load_seed_genome(const RunConfig& config) {
  if (config.bp.seed_genome.empty()) return std::nullopt;
  try {
    return load_genome_file(config.bp.seed_genome, config.limits);
  } catch (const InputError& e) {
    throw InputError(std::string("bp.seed_genome: ") + e.what());
  }
}

std::optional<Genome> load_bp_structure(const RunConfig& config) {
  if (config.bp.structure.empty()) return std::nullopt;
  Genome shape = config.bp.structure == "paper" ? FixedStructure::paper_shape() : Genome{};
  if (config.bp.structure != "paper") {
    try {
      shape = load_genome_file(config.bp.structure, config.limits);
    } catch (const InputError& e) {
      throw InputError(std::string("bp.structure: ") + e.what());
    }
  }
  if (const auto problem = validate(shape, config.limits))
    throw InputError("bp.structure: \"" + config.bp.structure + "\": expected a structure within the run's genome limits, got " +
                     *problem);
  return shape;
}

Genome initial_genome(const RunConfig& config, const std::optional<Genome>& seed, int i) {
  Rng rng = Rng::stream(config.seed, {kInit, 0, static_cast<std::uint64_t>(i)});
  if (!seed) return random_genome(rng, config.limits);
  Genome g = *seed;
  if (i > 0) {
    const std::vector<NodeRef> nodes = enumerate_nodes(g);
    mutate_node(rng, g, nodes[rng.below(nodes.size())], config.limits);
  }
  return g;
}

std::vector<Bacterium> BacterialProgramming::initial_population() {
  const int n = config_.bp.individuals;
  const std::optional<Genome> seed = load_seed_genome(config_);
  std::vector<Bacterium> pop(static_cast<std::size_t>(n));
  std::vector<const Genome*> batch;
  for (int i = 0; i < n; ++i) {
    if (structure_) {  // the structure, every neuron with synapses drawn by the genome's rules
      Rng rng = Rng::stream(config_.seed, {kInit, 0, static_cast<std::uint64_t>(i)});
      Genome& g = pop[static_cast<std::size_t>(i)].genome = *structure_;
      for (int j = 0; j < g.joint_count(); ++j)
        for (int k = 0; k < static_cast<int>(g.joints[static_cast<std::size_t>(j)].neurons.size()); ++k)
          mutate_node(rng, g, NodeRef{j, k}, config_.limits);
    } else {
      pop[static_cast<std::size_t>(i)].genome = initial_genome(config_, seed, i);
    }
    batch.push_back(&pop[static_cast<std::size_t>(i)].genome);
  }
  std::vector<EpisodeResult> results;
  evaluate(batch, results);
  for (int i = 0; i < n; ++i) pop[static_cast<std::size_t>(i)].result = results[static_cast<std::size_t>(i)];
  return pop;
}

void BacterialProgramming::bacterial_mutation(std::vector<Bacterium>& pop, int generation) {
  const std::size_t n = pop.size();
  const auto clones = static_cast<std::size_t>(config_.bp.clones);
  struct Progress {
    Rng rng;
    std::vector<NodeRef> order;  // the nodes to visit, shuffled once per bacterium
    std::size_t next = 0;
    std::vector<Genome> clones;
    std::vector<int> slot;       // batch index of each clone, -1 = same as the original
  };
  std::vector<Progress> state;
  state.reserve(n);
  for (std::size_t b = 0; b < n; ++b) {
    Progress p{Rng::stream(config_.seed, {kMutation, static_cast<std::uint64_t>(generation), b}), {}, 0, {}, {}};
    p.order = enumerate_nodes(pop[b].genome);
    shuffle(p.rng, p.order);
    state.push_back(std::move(p));
  }
  std::vector<const Genome*> batch;
  std::vector<double> bounds;  // each clone's original's score: what it must beat to be selected
  std::vector<EpisodeResult> results;
  std::vector<std::size_t> dispatch_order(n);
  // Exact racing (eval/trials.hpp): under the worst of several trials a clone
  // whose trial already scores no better than its original cannot be
  // selected (ties keep the original), so its other trials need not run.
  const bool racing = config_.trials.active() && config_.trials.racing && config_.trials.aggregate == TrialAggregate::kWorst;
  for (;;) {
    std::iota(dispatch_order.begin(), dispatch_order.end(), std::size_t{0});
    if (longest_first_)
      std::stable_sort(dispatch_order.begin(), dispatch_order.end(),
                       [&](std::size_t a, std::size_t b) { return pop[a].result.samples > pop[b].result.samples; });
    batch.clear();
    bounds.clear();
    for (std::size_t b = 0; b < n; ++b) {
      Progress& p = state[b];
      p.clones.clear();
      p.slot.clear();
      // A node that an earlier step removed (a joint mutation can delete a
      // joint) is skipped: its subtree no longer exists.
      while (p.next < p.order.size() && !node_exists(pop[b].genome, p.order[p.next])) ++p.next;
      if (p.next == p.order.size()) continue;
      const NodeRef node = p.order[p.next++];
      p.clones.assign(clones, pop[b].genome);
      for (auto& clone : p.clones) mutate(p.rng, clone, node);
    }
    // Longest expected episodes first (a clone of a walking parent before a
    // clone of a fallen one), so no worker idles at the batch's end while one
    // long episode runs. Only the order of the batch changes, never a result.
    for (const std::size_t b : dispatch_order) {
      Progress& p = state[b];
      for (const auto& clone : p.clones) {
        // A clone identical to the original scores the same: don't re-simulate.
        if (clone == pop[b].genome) {
          p.slot.push_back(-1);
        } else {
          p.slot.push_back(static_cast<int>(batch.size()));
          batch.push_back(&clone);
          bounds.push_back(order_.racing_bound(pop[b].result, active_neurons(pop[b].genome), active_neurons(clone)));
        }
      }
    }
    bool any = false;
    for (const auto& p : state) any = any || !p.clones.empty();
    if (!any) break;
    evaluate(batch, results, racing ? &bounds : nullptr);
    // The best of the original and its clones survives; ties keep the original.
    for (std::size_t b = 0; b < n; ++b) {
      Progress& p = state[b];
      int winner = -1;
      const EpisodeResult* best = &pop[b].result;
      int best_neurons = active_neurons(pop[b].genome);
      for (std::size_t c = 0; c < p.clones.size(); ++c) {
        if (p.slot[c] < 0) continue;
        const EpisodeResult& r = results[static_cast<std::size_t>(p.slot[c])];
        const int neurons = active_neurons(p.clones[c]);
        if (order_.before(r, neurons, *best, best_neurons)) {
          best = &r;
          best_neurons = neurons;
          winner = static_cast<int>(c);
        }
      }
      if (winner >= 0) {
        pop[b].result = *best;
        pop[b].genome = std::move(p.clones[static_cast<std::size_t>(winner)]);
      }
    }
  }
}

std::vector<Infection> BacterialProgramming::gene_transfer(std::vector<Bacterium>& pop, int generation) {
  std::vector<Infection> log;
  const int n = static_cast<int>(pop.size());
  if (n < 2) return log;
  Rng rng = Rng::stream(config_.seed, {kTransfer, static_cast<std::uint64_t>(generation), 0});
  const int superior = n / 2;
  std::vector<EpisodeResult> results;
  for (int t = 0; t < config_.bp.infections; ++t) {
    const std::vector<int> order = rank_population(pop, order_);
    Infection inf;
    inf.source_rank = static_cast<int>(rng.below(static_cast<std::uint64_t>(superior)));
    inf.destination_rank = superior + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - superior)));
    inf.source = order[static_cast<std::size_t>(inf.source_rank)];
    inf.destination = order[static_cast<std::size_t>(inf.destination_rank)];
    const Bacterium& src = pop[static_cast<std::size_t>(inf.source)];
    Bacterium& dst = pop[static_cast<std::size_t>(inf.destination)];

    const std::vector<NodeRef> from_nodes = enumerate_nodes(src.genome);
    const NodeRef from = from_nodes[rng.below(from_nodes.size())];
    std::vector<NodeRef> to_nodes;
    // With bp.structure the subtree goes to the same place (joint, neuron):
    // onto another joint it would bring another neuron count, onto another
    // neuron another operator.
    for (const NodeRef& node : enumerate_nodes(dst.genome))
      if (structure_ ? node == from : node.is_joint() == from.is_joint()) to_nodes.push_back(node);
    const NodeRef to = to_nodes[rng.below(to_nodes.size())];

    Genome infected = dst.genome;
    transfer_subtree(src.genome, from, infected, to, config_.limits);
    if (!(infected == dst.genome)) {
      evaluate({&infected}, results);
      dst.genome = std::move(infected);
      dst.result = results[0];
    }
    log.push_back(inf);
  }
  return log;
}

}  // namespace quadevo
