#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <unistd.h>

#include "bp/bacterial.hpp"
#include "genome/json.hpp"
#include "genome/ops.hpp"

namespace quadevo {
namespace {

// A stand-in for the physics: a smooth, deterministic score of the genome, so
// the algorithm's properties can be checked fast and exactly.
class SyntheticEvaluator final : public BatchEvaluator {
 public:
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) out[k] = score(*genomes[k]);
    episodes_ += static_cast<std::int64_t>(genomes.size());
  }
  int workers() const override { return 1; }

  static EpisodeResult score(const Genome& g) {
    // Best: 2 joints of 2 neurons with motor weights near 2.
    double f = std::abs(g.joint_count() - 2) + 0.1 * std::abs(g.neurons_per_leg() - 4);
    for (const auto& j : g.joints)
      for (const auto& n : j.neurons)
        for (const auto& s : n.motor) f += 0.01 * (s.weight - 2.0) * (s.weight - 2.0);
    EpisodeResult r;
    r.fitness = f;
    r.distance = -f;
    return r;
  }
};

RunConfig small_config() {
  RunConfig c;
  c.seed = 11;
  c.bp.individuals = 8;
  c.bp.generations = 3;
  c.bp.clones = 3;
  c.bp.infections = 6;
  return c;
}

TEST(Bacterial, InitialPopulationIsValidAndSeeded) {
  const RunConfig c = small_config();
  SyntheticEvaluator ev;
  BacterialProgramming bp(c, ev);
  const auto pop = bp.initial_population();
  ASSERT_EQ(pop.size(), 8u);
  for (const auto& b : pop) {
    EXPECT_FALSE(validate(b.genome, c.limits).has_value());
    EXPECT_EQ(b.result.fitness, SyntheticEvaluator::score(b.genome).fitness);
  }
  SyntheticEvaluator ev2;
  BacterialProgramming again(c, ev2);
  const auto pop2 = again.initial_population();
  for (std::size_t i = 0; i < pop.size(); ++i) EXPECT_EQ(pop[i].genome, pop2[i].genome);
  EXPECT_NE(pop[0].genome, pop[1].genome);
}

TEST(Bacterial, MutationNeverWorsensABacterium) {
  const RunConfig c = small_config();
  SyntheticEvaluator ev;
  BacterialProgramming bp(c, ev);
  auto pop = bp.initial_population();
  bool improved = false;
  for (int g = 1; g <= 4; ++g) {
    const auto before = pop;
    bp.bacterial_mutation(pop, g);
    for (std::size_t i = 0; i < pop.size(); ++i) {
      EXPECT_LE(pop[i].result.fitness, before[i].result.fitness) << "bacterium " << i << " generation " << g;
      EXPECT_EQ(pop[i].result.fitness, SyntheticEvaluator::score(pop[i].genome).fitness);
      EXPECT_FALSE(validate(pop[i].genome, c.limits).has_value());
      improved = improved || pop[i].result.fitness < before[i].result.fitness;
    }
  }
  EXPECT_TRUE(improved) << "mutation found nothing better in 4 generations";
  EXPECT_GT(bp.evaluations(), 8);
}

// A walking start near its optimum: the score is the weights' distance to a
// target genome, and any other set of synapses scores 100. Redrawing a neuron
// nearly always changes its synapses; perturbing it keeps them.
class NearTargetEvaluator final : public BatchEvaluator {
 public:
  explicit NearTargetEvaluator(Genome target) : target_(std::move(target)) {}
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) out[k].fitness = score(*genomes[k]);
    episodes_ += static_cast<std::int64_t>(genomes.size());
  }
  int workers() const override { return 1; }
  double score(const Genome& g) const {
    if (g.neurons_per_joint_text() != target_.neurons_per_joint_text()) return 100.0;
    double d = 0.0;
    for (std::size_t j = 0; j < g.joints.size(); ++j)
      for (std::size_t k = 0; k < g.joints[j].neurons.size(); ++k) {
        const NeuronNode& a = g.joints[j].neurons[k];
        const NeuronNode& t = target_.joints[j].neurons[k];
        if (a.op != t.op || a.motor.size() != t.motor.size() || a.sensory.size() != t.sensory.size()) return 100.0;
        for (std::size_t m = 0; m < a.motor.size(); ++m) {
          if (a.motor[m].leg != t.motor[m].leg || a.motor[m].joint != t.motor[m].joint ||
              a.motor[m].neuron != t.motor[m].neuron)
            return 100.0;
          d += std::abs(a.motor[m].weight - t.motor[m].weight);
        }
        for (std::size_t m = 0; m < a.sensory.size(); ++m) {
          if (a.sensory[m].source != t.sensory[m].source) return 100.0;
          d += std::abs(a.sensory[m].weight - t.sensory[m].weight);
        }
      }
    return d;
  }

 private:
  Genome target_;
};

TEST(Bacterial, PerturbMutationRefinesAStartThatRedrawCannot) {
  RunConfig c = small_config();
  c.bp.infections = 0;  // mutation alone
  Rng rng(3);
  const Genome target = random_genome(rng, c.limits, 2, 2);
  Genome start = target;
  for (auto& j : start.joints)
    for (auto& n : j.neurons)
      for (auto& m : n.motor) m.weight += m.weight <= c.limits.weight_max - 0.4 ? 0.4 : -0.4;
  // Per process: the Release and sanitizer builds' tests may run at once.
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("quadevo_perturb_seed_" + std::to_string(::getpid()) + ".json");
  std::ofstream(file) << genome_to_text(start);
  c.bp.seed_genome = file.string();
  const double start_score = NearTargetEvaluator(target).score(start);
  ASSERT_GT(start_score, 1.0);
  ASSERT_LT(start_score, 100.0);
  auto best_after = [&](const char* mutation) {
    RunConfig run = c;
    run.bp.mutation = mutation;
    run.bp.mutation_sigma = 0.02;
    NearTargetEvaluator ev(target);
    BacterialProgramming bp(run, ev);
    auto pop = bp.initial_population();
    for (int g = 1; g <= 6; ++g) bp.bacterial_mutation(pop, g);
    return pop[static_cast<std::size_t>(rank_population(pop).front())];
  };
  const Bacterium redraw = best_after("redraw");
  const Bacterium perturb = best_after("perturb");
  EXPECT_LT(perturb.result.fitness, 0.5 * start_score);
  EXPECT_LT(perturb.result.fitness, redraw.result.fitness);
  EXPECT_EQ(perturb.genome.neurons_per_joint_text(), target.neurons_per_joint_text());
  EXPECT_EQ(perturb.genome, best_after("perturb").genome) << "deterministic";
  std::filesystem::remove(file);
}

TEST(Bacterial, GeneTransferGoesFromSuperiorToInferiorHalf) {
  const RunConfig c = small_config();
  SyntheticEvaluator ev;
  BacterialProgramming bp(c, ev);
  auto pop = bp.initial_population();
  const auto log = bp.gene_transfer(pop, 1);
  ASSERT_EQ(log.size(), 6u);
  for (const auto& inf : log) {
    EXPECT_LT(inf.source_rank, 4);
    EXPECT_GE(inf.destination_rank, 4);
    EXPECT_NE(inf.source, inf.destination);
  }
  for (const auto& b : pop) {
    EXPECT_FALSE(validate(b.genome, c.limits).has_value());
    EXPECT_EQ(b.result.fitness, SyntheticEvaluator::score(b.genome).fitness) << "destination not re-evaluated";
  }
}

TEST(Bacterial, BestNeverLostAcrossGenerations) {
  const RunConfig c = small_config();
  SyntheticEvaluator ev;
  BacterialProgramming bp(c, ev);
  auto pop = bp.initial_population();
  double best = pop[static_cast<std::size_t>(rank_population(pop).front())].result.fitness;
  for (int g = 1; g <= 5; ++g) {
    bp.bacterial_mutation(pop, g);
    bp.gene_transfer(pop, g);
    const double now = pop[static_cast<std::size_t>(rank_population(pop).front())].result.fitness;
    EXPECT_LE(now, best);
    best = now;
  }
}

TEST(Bacterial, StopFlagInterruptsBetweenBatches) {
  const RunConfig c = small_config();
  SyntheticEvaluator ev;
  std::atomic<bool> stop{true};
  BacterialProgramming bp(c, ev, &stop);
  EXPECT_THROW(bp.initial_population(), Interrupted);
}

TEST(Bacterial, RankingPutsNaNLastAndKeepsTiesStable) {
  std::vector<Bacterium> pop(4);
  pop[0].result.fitness = 2.0;
  pop[1].result.fitness = NAN;
  pop[2].result.fitness = 1.0;
  pop[3].result.fitness = 2.0;
  EXPECT_EQ(rank_population(pop), (std::vector<int>{2, 0, 3, 1}));
}

}  // namespace
}  // namespace quadevo

namespace quadevo {
namespace {

// Scores like SyntheticEvaluator, with an episode length that grows with the
// neuron count, and records the order genomes arrive in.
class LengthEvaluator final : public BatchEvaluator {
 public:
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) {
      out[k] = SyntheticEvaluator::score(*genomes[k]);
      out[k].samples = 100 * genomes[k]->neurons_per_leg();
      arrived.push_back(out[k].samples);
    }
    episodes_ += static_cast<std::int64_t>(genomes.size());
    batches.push_back(genomes.size());
  }
  int workers() const override { return 1; }
  std::vector<int> arrived;
  std::vector<std::size_t> batches;
};

TEST(Bacterial, LongestFirstChangesTheOrderOfABatchNotItsResults) {
  const RunConfig c = small_config();
  LengthEvaluator a, b;
  BacterialProgramming first(c, a), plain(c, b);
  plain.set_longest_first(false);
  auto pa = first.initial_population(), pb = plain.initial_population();
  std::vector<int> parent_samples;
  for (const auto& bac : pa) parent_samples.push_back(bac.result.samples);
  ASSERT_NE(*std::min_element(parent_samples.begin(), parent_samples.end()),
            *std::max_element(parent_samples.begin(), parent_samples.end()))
      << "the test needs parents of different episode lengths";
  const std::size_t initial = a.arrived.size();
  for (int g = 1; g <= 3; ++g) {
    first.bacterial_mutation(pa, g);
    plain.bacterial_mutation(pb, g);
    first.gene_transfer(pa, g);
    plain.gene_transfer(pb, g);
  }
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].genome, pb[i].genome) << i;
    EXPECT_EQ(pa[i].result.fitness, pb[i].result.fitness) << i;
  }
  EXPECT_EQ(a.arrived.size(), b.arrived.size());
  EXPECT_NE(a.arrived, b.arrived) << "the order should differ";
  // The first mutation batch starts with clones of the parent with the longest episode.
  const int longest = *std::max_element(parent_samples.begin(), parent_samples.end());
  const int front = a.arrived[initial];
  EXPECT_GE(front, longest - 100) << "a clone of the longest parent (one neuron more or less) comes first";
}

}  // namespace
}  // namespace quadevo
