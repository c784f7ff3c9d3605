// The phenotype key, the cache and its file, and the exactness they rest on:
// a genome changed only where the episode cannot see it scores the same.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "bp/phenotype_cache.hpp"
#include "core/error.hpp"
#include "eval/episode.hpp"
#include "genome/expand.hpp"
#include "genome/ops.hpp"
#include "genome/phenotype.hpp"

namespace quadevo {
namespace {

namespace fs = std::filesystem;

// Two joints: joint 0 has a (+) neuron and a silent (0) one, joint 1 a (-) neuron.
Genome sample_genome() {
  Genome g;
  g.joints.resize(2);
  NeuronNode plus{1, {}, {}}, silent{0, {}, {}}, minus{-1, {}, {}};
  plus.motor = {{LegRelation::kSame, 0, 1, 2.0}, {LegRelation::kLateral, 1, 0, 1.5}};
  plus.sensory = {{SensorSource::kPitch, 0.3}};
  silent.motor = {{LegRelation::kSame, 0, 0, 3.0}, {LegRelation::kDiagonal, 1, 0, 0.7}};
  silent.sensory = {{SensorSource::kOwnFoot, -0.4}};
  minus.motor = {{LegRelation::kFrontBack, 0, 0, 2.5}};
  g.joints[0].neurons = {plus, silent};
  g.joints[1].neurons = {minus};
  return g;
}

TEST(PhenotypeKey, IgnoresWhatThePaperCouplingCannotSee) {
  const Genome g = sample_genome();
  const PhenotypeKey k = phenotype_key(g, CouplingMode::kPaper);
  Genome dead = g;  // weights into the silent neuron, and the silent neuron's gain 0 as a source
  dead.joints[0].neurons[1].motor[0].weight = 0.1;
  dead.joints[0].neurons[1].sensory[0].weight = 0.9;
  dead.joints[0].neurons[1].motor.pop_back();
  dead.joints[0].neurons[0].motor[0].weight = 3.9;  // plus <- silent: gain w * 0
  EXPECT_EQ(phenotype_key(dead, CouplingMode::kPaper), k);
  Genome live = g;
  live.joints[0].neurons[0].motor[1].weight = 1.5000000000000002;  // plus <- minus, heard
  EXPECT_NE(phenotype_key(live, CouplingMode::kPaper), k);
  Genome sensed = g;
  sensed.joints[1].neurons[0].sensory.push_back({SensorSource::kRoll, 0.1});
  EXPECT_NE(phenotype_key(sensed, CouplingMode::kPaper), k);
  Genome fewer = g;  // the silent neuron's place still counts: it sets later neurons' initial states
  fewer.joints[0].neurons.pop_back();
  for (auto& s : fewer.joints[0].neurons[0].motor) s.neuron = 0;
  fewer.joints[0].neurons[0].motor = {{LegRelation::kLateral, 1, 0, 1.5}};
  EXPECT_NE(phenotype_key(fewer, CouplingMode::kPaper), k);
}

TEST(PhenotypeKey, UnderInhibitoryCouplingASilentNeuronThatFeedsAHeardOneIsHeard) {
  const Genome g = sample_genome();
  EXPECT_EQ(heard_neurons(g, CouplingMode::kPaper), (std::vector<bool>{true, false, true}));
  EXPECT_EQ(heard_neurons(g, CouplingMode::kInhibitory), (std::vector<bool>{true, true, true}));
  Genome dead = g;
  dead.joints[0].neurons[1].motor[0].weight = 0.1;
  EXPECT_NE(phenotype_key(dead, CouplingMode::kInhibitory), phenotype_key(g, CouplingMode::kInhibitory));
  EXPECT_NE(phenotype_key(g, CouplingMode::kInhibitory), phenotype_key(g, CouplingMode::kPaper));
}

// The claim the cache rests on, in the physics: change every weight the key
// leaves out, and the episode is the same bit for bit.
TEST(PhenotypeKey, GenomesOfOneKeyScoreTheSameInTheSimulator) {
  World world = default_world(TerrainSpec{});
  world.episode.seconds = 3.0;
  EpisodeRunner runner(world);
  GenomeLimits limits;
  limits.motor_density = 0.5;
  int compared = 0, long_episodes = 0;
  for (std::uint64_t seed = 0; (compared < 6 || long_episodes < 2) && seed < 2000; ++seed) {
    Rng rng(seed);
    Genome g = random_genome(rng, limits);
    const std::vector<bool> heard = heard_neurons(g, CouplingMode::kPaper);
    if (std::find(heard.begin(), heard.end(), false) == heard.end()) continue;
    Genome h = g;
    std::size_t index = 0;
    for (auto& joint : h.joints)
      for (auto& neuron : joint.neurons) {
        const bool dead = !heard[index++];
        for (auto& s : neuron.motor) {
          const int op = h.joints[static_cast<std::size_t>(s.joint)].neurons[static_cast<std::size_t>(s.neuron)].op;
          if (dead || op == 0) s.weight = rng.uniform(limits.weight_min, limits.weight_max);
        }
        if (dead)
          for (auto& s : neuron.sensory) s.weight = rng.uniform(limits.sensor_min, limits.sensor_max);
      }
    ASSERT_EQ(phenotype_key(g, CouplingMode::kPaper), phenotype_key(h, CouplingMode::kPaper));
    if (g == h) continue;
    const EpisodeResult a = runner.run(expand(g)), b = runner.run(expand(h));
    if (!a.network_bounded) continue;
    EXPECT_EQ(a.fitness, b.fitness) << seed;
    EXPECT_EQ(a.distance, b.distance) << seed;
    EXPECT_EQ(a.tilt, b.tilt) << seed;
    EXPECT_EQ(a.samples, b.samples) << seed;
    ++compared;
    long_episodes += a.samples >= 200;
  }
  EXPECT_GE(compared, 6);
  EXPECT_GE(long_episodes, 2) << "some compared gaits should stand or walk for 2 s";
}

// Counts what reaches the "physics"; the score is a function of the genome.
class CountingEvaluator final : public BatchEvaluator {
 public:
  void evaluate(const std::vector<const Genome*>& genomes, std::vector<EpisodeResult>& out) override {
    out.resize(genomes.size());
    for (std::size_t k = 0; k < genomes.size(); ++k) {
      out[k].fitness = static_cast<double>(genomes[k]->neurons_per_leg()) + 0.5 * genomes[k]->joint_count();
      out[k].network_bounded = !unbounded;
    }
    episodes_ += static_cast<std::int64_t>(genomes.size());
    batches.push_back(genomes.size());
  }
  int workers() const override { return 1; }
  bool unbounded = false;
  std::vector<std::size_t> batches;
};

TEST(CachingEvaluator, SimulatesEachPhenotypeOnceAcrossAndWithinBatches) {
  CountingEvaluator inner;
  PhenotypeCache cache;
  CachingEvaluator eval(inner, CouplingMode::kPaper, cache);
  const Genome g = sample_genome();
  Genome same = g;
  same.joints[0].neurons[1].motor[0].weight = 0.25;  // dead weight
  Genome other = g;
  other.joints[1].neurons[0].op = 1;
  std::vector<EpisodeResult> out;
  eval.evaluate({&g, &same, &other, &g}, out);
  EXPECT_EQ(inner.batches, (std::vector<std::size_t>{2}));
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].fitness, out[1].fitness);
  EXPECT_EQ(out[0].fitness, out[3].fitness);
  eval.evaluate({&same, &other}, out);
  EXPECT_EQ(inner.batches.size(), 1u) << "both are cached now";
  EXPECT_EQ(eval.requested(), 6);
  EXPECT_EQ(eval.episodes(), 2);
  EXPECT_EQ(cache.size(), 2u);
}

TEST(CachingEvaluator, AnUnboundedNetworkStandsOnlyForItself) {
  CountingEvaluator inner;
  inner.unbounded = true;
  PhenotypeCache cache;
  CachingEvaluator eval(inner, CouplingMode::kPaper, cache);
  const Genome g = sample_genome();
  Genome same = g;
  same.joints[0].neurons[1].motor[0].weight = 0.25;
  std::vector<EpisodeResult> out;
  eval.evaluate({&g, &same}, out);
  EXPECT_EQ(eval.episodes(), 2) << "the repeat is simulated on its own";
  EXPECT_EQ(cache.size(), 0u);
  eval.evaluate({&g}, out);
  EXPECT_EQ(eval.episodes(), 3);
}

TEST(CachingEvaluator, OffSimulatesEveryGenome) {
  CountingEvaluator inner;
  PhenotypeCache cache;
  CachingEvaluator eval(inner, CouplingMode::kPaper, cache, false);
  const Genome g = sample_genome();
  std::vector<EpisodeResult> out;
  eval.evaluate({&g, &g}, out);
  EXPECT_EQ(eval.episodes(), 2);
  EXPECT_EQ(cache.size(), 0u);
}

TEST(PhenotypeCacheFile, RoundTripsAndCutsBackToTheCheckpointsCount) {
  const fs::path dir = fs::temp_directory_path() / "quadevo_phenotype_file";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / "phenotypes.bin";
  PhenotypeCache cache;
  for (int i = 0; i < 5; ++i) {
    EpisodeResult r;
    r.fitness = 1.0 / (i + 3);
    r.tilt = i * 0.1;
    r.remaining = -i;
    r.distance = NAN;
    r.samples = 100 + i;
    r.sim_seconds = 1.0 + i;
    r.fell = i % 2;
    r.diverged = i == 4;
    cache.insert({static_cast<std::uint64_t>(i), 7}, r);
  }
  cache.append_to_file(path, 0, 42);
  EXPECT_EQ(fs::file_size(path), 32u + 5 * 64);
  const PhenotypeCache back = PhenotypeCache::load_file(path, 3, 42);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(fs::file_size(path), 32u + 3 * 64) << "records past the checkpoint's count are cut";
  for (std::size_t i = 0; i < 3; ++i) {
    const EpisodeResult& a = cache.entries()[i].result;
    const EpisodeResult* b = back.find(cache.entries()[i].key);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(a.fitness, b->fitness);
    EXPECT_EQ(a.tilt, b->tilt);
    EXPECT_EQ(a.remaining, b->remaining);
    EXPECT_TRUE(std::isnan(b->distance));
    EXPECT_EQ(a.samples, b->samples);
    EXPECT_EQ(a.sim_seconds, b->sim_seconds);
    EXPECT_EQ(a.fell, b->fell);
    EXPECT_EQ(a.diverged, b->diverged);
  }
  EXPECT_THROW(PhenotypeCache::load_file(path, 4, 42), InputError) << "fewer records than the checkpoint counts";
  EXPECT_THROW(PhenotypeCache::load_file(path, 3, 43), InputError) << "another world's cache";
  std::ofstream(dir / "junk.bin") << "not a cache at all, but long enough to have a header";
  EXPECT_THROW(PhenotypeCache::load_file(dir / "junk.bin", 0, 42), InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quadevo
