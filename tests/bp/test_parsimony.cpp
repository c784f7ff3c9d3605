// bp.parsimony = "lexicographic" (docs/model.md#parsimony), on synthetic
// evaluators: the order itself, what it does to a run, and that racing stays
// exact under it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bp/bacterial.hpp"
#include "genome/ops.hpp"

namespace quadevo {
namespace {

EpisodeResult with_fitness(double f) {
  EpisodeResult r;
  r.fitness = f;
  return r;
}

CandidateOrder lexicographic(double epsilon) {
  BpParams bp;
  bp.parsimony = "lexicographic";
  bp.parsimony_epsilon = epsilon;
  return CandidateOrder(bp);
}

TEST(Parsimony, SameBucketRanksByNeuronsOtherBucketsByFitness) {
  const CandidateOrder order = lexicographic(0.5);
  // 1.2 and 1.4 share the bucket [1.0, 1.5): the smaller network first.
  EXPECT_TRUE(order.before(with_fitness(1.4), 16, with_fitness(1.2), 24));
  EXPECT_FALSE(order.before(with_fitness(1.2), 24, with_fitness(1.4), 16));
  // Equal neurons: fitness decides.
  EXPECT_TRUE(order.before(with_fitness(1.2), 16, with_fitness(1.4), 16));
  // 1.4 and 1.6 are 0.2 apart but in two buckets: fitness decides.
  EXPECT_TRUE(order.before(with_fitness(1.4), 40, with_fitness(1.6), 8));
  // NaN last, whatever its size.
  EXPECT_TRUE(order.before(with_fitness(1e9), 40, with_fitness(NAN), 4));
  EXPECT_FALSE(order.before(with_fitness(NAN), 4, with_fitness(1e9), 40));
  // Equal in every respect: neither first (a strict order).
  EXPECT_FALSE(order.before(with_fitness(1.2), 16, with_fitness(1.2), 16));
  // Off, the size never matters.
  const CandidateOrder plain;
  EXPECT_FALSE(plain.before(with_fitness(1.4), 16, with_fitness(1.2), 24));
  // Epsilon 0: only an exact tie ranks by size.
  const CandidateOrder ties = lexicographic(0.0);
  EXPECT_TRUE(ties.before(with_fitness(1.2), 16, with_fitness(1.2), 24));
  EXPECT_FALSE(ties.before(with_fitness(1.2000001), 16, with_fitness(1.2), 24));
}

// The bound is the edge a clone must stay below: every fitness at or above
// it loses, and the fitness just below the exact edge wins.
TEST(Parsimony, RacingBoundIsTheBucketEdgeOnTheSafeSide) {
  const CandidateOrder order = lexicographic(0.5);
  const EpisodeResult incumbent = with_fitness(1.2);
  for (const int clone_neurons : {8, 16, 24}) {
    SCOPED_TRACE(clone_neurons);
    const double bound = order.racing_bound(incumbent, 16, clone_neurons);
    for (double f = bound; f < bound + 1.0; f += 0.0137)
      EXPECT_FALSE(order.before(with_fitness(f), clone_neurons, incumbent, 16)) << f;
    const double exact_edge = clone_neurons < 16 ? 1.5 : clone_neurons == 16 ? 1.2 : 1.0;
    EXPECT_GE(bound, exact_edge);
    EXPECT_TRUE(order.before(with_fitness(std::nextafter(exact_edge, 0.0)), clone_neurons, incumbent, 16));
  }
  EXPECT_EQ(CandidateOrder().racing_bound(incumbent, 16, 8), 1.2) << "off: the incumbent's fitness";
}

// Every genome with 2 joints scores within [0, 0.01): the neurons do not
// matter to the fitness, so only parsimony can prefer fewer.
class FlatInNeuronsEvaluator final : public BatchEvaluator {
 public:
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) out[k] = score(*genomes[k]);
    episodes_ += static_cast<std::int64_t>(genomes.size());
  }
  int workers() const override { return 1; }
  static EpisodeResult score(const Genome& g) {
    double wiggle = 0.0;  // a deterministic function of the weights, below 0.01
    for (const auto& j : g.joints)
      for (const auto& n : j.neurons)
        for (const auto& s : n.motor) wiggle += std::abs(std::sin(17.0 * s.weight));
    return with_fitness(std::abs(g.joint_count() - 2) + 0.01 * (wiggle - std::floor(wiggle)));
  }
};

RunConfig parsimony_config(const char* parsimony) {
  RunConfig c;
  c.seed = 5;
  c.bp.individuals = 8;
  c.bp.clones = 3;
  c.bp.infections = 4;
  c.bp.parsimony = parsimony;
  c.bp.parsimony_epsilon = 0.1;
  return c;
}

double mean_neurons(const std::vector<Bacterium>& pop) {
  double sum = 0.0;
  for (const auto& b : pop) sum += active_neurons(b.genome);
  return sum / static_cast<double>(pop.size());
}

std::vector<Bacterium> evolve(const RunConfig& c, BatchEvaluator& ev, int generations) {
  BacterialProgramming bp(c, ev);
  auto pop = bp.initial_population();
  const CandidateOrder order(c.bp);
  for (int g = 1; g <= generations; ++g) {
    const auto before = pop;
    bp.bacterial_mutation(pop, g);
    // Mutation never makes a bacterium rank later than it did, in the run's order.
    for (std::size_t i = 0; i < pop.size(); ++i) EXPECT_FALSE(order.before(before[i], pop[i])) << i << " gen " << g;
    bp.gene_transfer(pop, g);
  }
  return pop;
}

TEST(Parsimony, PressureShrinksNetworksThatScoreTheSame) {
  FlatInNeuronsEvaluator ev_none, ev_lex;
  const auto none = evolve(parsimony_config("none"), ev_none, 6);
  const auto lex = evolve(parsimony_config("lexicographic"), ev_lex, 6);
  const CandidateOrder order(parsimony_config("lexicographic").bp);
  const Bacterium& best_lex = lex[static_cast<std::size_t>(rank_population(lex, order).front())];
  const Bacterium& best_none = none[static_cast<std::size_t>(rank_population(none).front())];
  EXPECT_LT(mean_neurons(lex), mean_neurons(none));
  EXPECT_EQ(best_lex.genome.joint_count(), 2);
  EXPECT_EQ(active_neurons(best_lex.genome), 4 * 2 * RunConfig().limits.neurons_min) << "the smallest 2-joint network";
  EXPECT_LT(best_lex.result.fitness, 0.1) << "the pressure acts inside the best bucket only";
  // Deterministic: the same seed, the same population.
  FlatInNeuronsEvaluator ev_again;
  const auto again = evolve(parsimony_config("lexicographic"), ev_again, 6);
  for (std::size_t i = 0; i < lex.size(); ++i) EXPECT_EQ(lex[i].genome, again[i].genome);
}

// K = 3 synthetic trials scored by their worst; evaluate_bounded runs them in
// order and stops once the worst so far reaches the bound, as TrialsEpisode does.
class WorstOfTrialsEvaluator final : public BatchEvaluator {
 public:
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) out[k] = run(*genomes[k], INFINITY);
    episodes_ += static_cast<std::int64_t>(genomes.size());
  }
  void evaluate_bounded(const std::vector<const Genome*>& genomes, const std::vector<double>& bounds,
                        std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) out[k] = run(*genomes[k], bounds[k]);
    episodes_ += static_cast<std::int64_t>(genomes.size());
  }
  int workers() const override { return 1; }
  int trials_run = 0;
  int raced = 0;

 private:
  EpisodeResult run(const Genome& g, double bound) {
    // Any joint count scores alike, and the trials spread by up to 0.05, more
    // than a neuron's 0.002: a smaller clone's first trial often scores above
    // its original's worst.
    const double base = FlatInNeuronsEvaluator::score(g).fitness - std::abs(g.joint_count() - 2) +
                        0.002 * g.neurons_per_leg();
    double worst = -INFINITY;
    for (int t = 0; t < 3; ++t) {
      ++trials_run;
      worst = std::max(worst, base + 0.05 * std::abs(std::sin(700.0 * base + 2.0 * t)));
      if (t < 2 && worst >= bound) {
        ++raced;
        EpisodeResult r = with_fitness(worst);
        r.raced = true;
        return r;
      }
    }
    return with_fitness(worst);
  }
};

TEST(Parsimony, RacingSelectsTheSamePopulationUnderParsimony) {
  for (const double epsilon : {0.0, 0.02, 0.1}) {
    SCOPED_TRACE(epsilon);
    RunConfig on = parsimony_config("lexicographic");
    on.bp.parsimony_epsilon = epsilon;
    on.trials.count = 3;
    on.trials.aggregate = TrialAggregate::kWorst;
    on.trials.racing = true;
    RunConfig off = on;
    off.trials.racing = false;
    WorstOfTrialsEvaluator ev_on, ev_off;
    on.bp.individuals = off.bp.individuals = 30;
    on.bp.clones = off.bp.clones = 6;
    const auto with = evolve(on, ev_on, 3);
    const auto without = evolve(off, ev_off, 3);
    ASSERT_EQ(with.size(), without.size());
    for (std::size_t i = 0; i < with.size(); ++i) {
      EXPECT_EQ(with[i].genome, without[i].genome) << i;
      EXPECT_EQ(with[i].result.fitness, without[i].result.fitness) << i;
    }
    EXPECT_GT(ev_on.raced, 0) << "racing stopped some clones";
    EXPECT_EQ(ev_off.raced, 0);
    EXPECT_LT(ev_on.trials_run, ev_off.trials_run);
  }
}

}  // namespace
}  // namespace quadevo
