// bp.structure (docs/optimisers.md#a-fixed-structure): BP keeps the
// structure's joints, neurons per joint and operators in every bacterium of
// every generation, and evolves the synapses; on a synthetic evaluator.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "bp/bacterial.hpp"
#include "bp/optimiser.hpp"
#include "common/input_error.hpp"
#include "core/error.hpp"
#include "genome/json.hpp"
#include "genome/ops.hpp"

namespace quadevo {
namespace {

// Lower for motor weights near 2, something for the synapses to improve, and
// much lower for more neurons: a joint mutation that changed the structure
// would win whenever it was allowed to.
class WeightsEvaluator final : public BatchEvaluator {
 public:
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) {
      double f = 10.0 - genomes[k]->neurons_per_leg() - genomes[k]->joint_count();
      for (const auto& j : genomes[k]->joints)
        for (const auto& n : j.neurons)
          for (const auto& s : n.motor) f += 0.01 * (s.weight - 2.0) * (s.weight - 2.0) - 0.02;
      out[k].fitness = f;
    }
    episodes_ += static_cast<std::int64_t>(genomes.size());
  }
  int workers() const override { return 1; }
};

// The structure of a genome: its neuron counts and operators, joint by joint.
std::vector<std::vector<int>> shape_of(const Genome& g) {
  std::vector<std::vector<int>> out;
  for (const auto& j : g.joints) {
    out.emplace_back();
    for (const auto& n : j.neurons) out.back().push_back(n.op);
  }
  return out;
}

RunConfig structure_config(const std::string& structure) {
  RunConfig c;
  c.seed = 3;
  c.bp.individuals = 8;
  c.bp.clones = 3;
  c.bp.infections = 6;
  c.bp.structure = structure;
  return c;
}

std::vector<Bacterium> evolve(const RunConfig& c, int generations) {
  WeightsEvaluator ev;
  BacterialProgramming bp(c, ev);
  auto pop = bp.initial_population();
  for (int g = 1; g <= generations; ++g) {
    bp.bacterial_mutation(pop, g);
    bp.gene_transfer(pop, g);
  }
  return pop;
}

TEST(FixedStructure, EveryBacteriumKeepsTheStructureAndTheSynapsesEvolve) {
  const std::string rough = std::string(QUADEVO_SOURCE_DIR) + "/configs/structures/paper-rough.json";
  for (const std::string& structure : {std::string("paper"), rough}) {
    SCOPED_TRACE(structure);
    const RunConfig c = structure_config(structure);
    const Genome shape = *load_bp_structure(c);
    WeightsEvaluator ev;
    BacterialProgramming bp(c, ev);
    auto pop = bp.initial_population();
    const double first_best = pop[static_cast<std::size_t>(rank_population(pop).front())].result.fitness;
    for (const auto& b : pop) {
      EXPECT_EQ(shape_of(b.genome), shape_of(shape));
      EXPECT_FALSE(validate(b.genome, c.limits).has_value());
    }
    EXPECT_NE(pop[0].genome, pop[1].genome) << "the synapses of generation 0 are drawn per bacterium";
    for (int g = 1; g <= 4; ++g) {
      bp.bacterial_mutation(pop, g);
      bp.gene_transfer(pop, g);
      for (const auto& b : pop) {
        EXPECT_EQ(shape_of(b.genome), shape_of(shape)) << "generation " << g;
        EXPECT_FALSE(validate(b.genome, c.limits).has_value());
      }
    }
    EXPECT_LT(pop[static_cast<std::size_t>(rank_population(pop).front())].result.fitness, first_best) << "the synapses improved";
    // Deterministic: the same seed, the same population.
    const auto again = evolve(c, 4);
    for (std::size_t i = 0; i < pop.size(); ++i) EXPECT_EQ(pop[i].genome, again[i].genome);
  }
  // "paper" is the flat structure of the shipped file.
  const Genome paper = *load_bp_structure(structure_config("paper"));
  const Genome file = load_genome_file(std::string(QUADEVO_SOURCE_DIR) + "/configs/structures/paper-flat.json", GenomeLimits{});
  EXPECT_EQ(shape_of(paper), shape_of(file));
  // Without the key BP evolves the structure too.
  const auto free = evolve(structure_config(""), 4);
  bool other = false;
  for (const auto& b : free) other = other || shape_of(b.genome) != shape_of(paper);
  EXPECT_TRUE(other);
}

TEST(FixedStructure, AStructureOutsideTheLimitsOrMissingIsRefused) {
  RunConfig c = structure_config(std::string(QUADEVO_SOURCE_DIR) + "/configs/structures/paper-rough.json");
  c.limits.joints_max = 2;
  std::string e = test::input_error_of([&] { load_bp_structure(c); });
  EXPECT_NE(e.find("bp.structure"), std::string::npos) << e;
  c = structure_config("/nonexistent/structure.json");
  e = test::input_error_of([&] { load_bp_structure(c); });
  EXPECT_NE(e.find("bp.structure: /nonexistent/structure.json"), std::string::npos) << e;
}

}  // namespace
}  // namespace quadevo
