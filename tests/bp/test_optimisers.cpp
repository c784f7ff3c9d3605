// The optimisers of bp.algorithm through a synthetic evaluator: no physics.
#include <gtest/gtest.h>

#include <cmath>

#include "bp/optimiser.hpp"
#include "core/error.hpp"
#include "genome/ops.hpp"

namespace quadevo {
namespace {

// A quadratic in every weight: motor weights best at 1.5, sensory at -0.25,
// plus a term for the structure (2 joints of 2 neurons is best).
class QuadraticEvaluator final : public BatchEvaluator {
 public:
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) out[k] = score(*genomes[k]);
    episodes_ += static_cast<std::int64_t>(genomes.size());
    batches.push_back(genomes.size());
  }
  int workers() const override { return 1; }
  static EpisodeResult score(const Genome& g) {
    double f = std::abs(g.joint_count() - 2) + 0.5 * std::abs(g.neurons_per_leg() - 4);
    for (const auto& j : g.joints)
      for (const auto& n : j.neurons) {
        for (const auto& s : n.motor) f += (s.weight - 1.5) * (s.weight - 1.5);
        for (const auto& s : n.sensory) f += (s.weight + 0.25) * (s.weight + 0.25);
      }
    EpisodeResult r;
    r.fitness = f;
    r.samples = 1000;
    return r;
  }
  std::vector<std::size_t> batches;
};

RunConfig config_for(const std::string& algorithm) {
  RunConfig c;
  c.seed = 3;
  c.bp.algorithm = algorithm;
  c.bp.individuals = 12;
  c.bp.generations = 30;
  c.bp.clones = 3;
  c.bp.infections = 4;
  c.limits.joints_max = 2;
  c.limits.neurons_max = 2;
  return c;
}

struct Outcome {
  std::vector<double> best;  // per generation
  std::int64_t evaluations = 0;
  std::vector<Bacterium> population;
};

Outcome run(const RunConfig& c, int generations) {
  QuadraticEvaluator ev;
  auto opt = make_optimiser(c, ev, nullptr);
  Outcome o;
  o.population = opt->initial_population();
  auto best = [&] { return o.population[static_cast<std::size_t>(rank_population(o.population).front())].result.fitness; };
  o.best.push_back(best());
  for (int g = 1; g <= generations; ++g) {
    opt->next_generation(o.population, g);
    o.best.push_back(best());
  }
  o.evaluations = opt->evaluations();
  return o;
}

TEST(Optimisers, CmaesImprovesOnAQuadraticThroughTheEvaluatorInterface) {
  const Outcome o = run(config_for("cmaes"), 30);
  // 84 weights of the paper's structure; random points score about 84 * 1.
  EXPECT_LT(o.best.back(), 0.5 * o.best.front()) << o.best.front() << " -> " << o.best.back();
  for (std::size_t g = 1; g < o.best.size(); ++g) EXPECT_LE(o.best[g], o.best[g - 1]) << "the best so far got worse";
  EXPECT_EQ(o.evaluations, 12 * 31);
  for (const auto& b : o.population) EXPECT_FALSE(validate(b.genome, RunConfig{}.limits).has_value());
}

TEST(Optimisers, EveryAlgorithmIsDeterministicAndNeverLosesItsBest) {
  for (const char* a : {"bacterial", "cmaes", "ga", "random"}) {
    const Outcome x = run(config_for(a), 6), y = run(config_for(a), 6);
    EXPECT_EQ(x.best, y.best) << a;
    EXPECT_EQ(x.evaluations, y.evaluations) << a;
    for (std::size_t g = 1; g < x.best.size(); ++g) EXPECT_LE(x.best[g], x.best[g - 1]) << a;
    EXPECT_LT(x.best.back(), x.best.front()) << a << " found nothing better than generation 0";
  }
}

TEST(Optimisers, BacterialGaAndRandomStartFromTheSameGeneration0) {
  const Outcome bp = run(config_for("bacterial"), 0), ga = run(config_for("ga"), 0), rs = run(config_for("random"), 0);
  ASSERT_EQ(bp.population.size(), ga.population.size());
  for (std::size_t i = 0; i < bp.population.size(); ++i) {
    EXPECT_TRUE(bp.population[i].genome == ga.population[i].genome);
    EXPECT_TRUE(bp.population[i].genome == rs.population[i].genome);
  }
}

TEST(Optimisers, CmaesStateRoundTripsToTheSameContinuation) {
  const RunConfig c = config_for("cmaes");
  QuadraticEvaluator ev1, ev2;
  auto a = make_optimiser(c, ev1, nullptr);
  std::vector<Bacterium> pa = a->initial_population();
  for (int g = 1; g <= 3; ++g) a->next_generation(pa, g);
  const std::string state = a->save_state();
  ASSERT_FALSE(state.empty());
  // A fresh optimiser given the state and the population continues the same way.
  auto b = make_optimiser(c, ev2, nullptr);
  b->load_state(state, "test");
  std::vector<Bacterium> pb = pa;
  for (int g = 4; g <= 6; ++g) {
    a->next_generation(pa, g);
    b->next_generation(pb, g);
    for (std::size_t i = 0; i < pa.size(); ++i) {
      EXPECT_TRUE(pa[i].genome == pb[i].genome) << "generation " << g << " bacterium " << i;
      EXPECT_EQ(pa[i].result.fitness, pb[i].result.fitness);
    }
  }
  EXPECT_EQ(a->save_state(), b->save_state());
  EXPECT_THROW(b->load_state("not a state", "ckpt.json"), InputError);
}

TEST(Optimisers, GaKeepsItsEliteAndSelectsWithinThePopulation) {
  RunConfig c = config_for("ga");
  c.ga.elite = 3;
  QuadraticEvaluator ev;
  auto opt = make_optimiser(c, ev, nullptr);
  std::vector<Bacterium> pop = opt->initial_population();
  const std::vector<int> order = rank_population(pop);
  std::vector<Genome> elite;
  for (int k = 0; k < 3; ++k) elite.push_back(pop[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])].genome);
  opt->next_generation(pop, 1);
  ASSERT_EQ(pop.size(), 12u);
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(pop[static_cast<std::size_t>(k)].genome == elite[static_cast<std::size_t>(k)]);
  // Offspring are one batch; children equal to their parent are not simulated.
  ASSERT_EQ(ev.batches.size(), 2u);
  EXPECT_LE(ev.batches[1], 9u);
}

TEST(Optimisers, CmaesRefusesAPopulationPagmoCannotUse) {
  RunConfig c = config_for("cmaes");
  c.bp.individuals = 4;
  QuadraticEvaluator ev;
  try {
    make_optimiser(c, ev, nullptr);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bp.individuals"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quadevo
