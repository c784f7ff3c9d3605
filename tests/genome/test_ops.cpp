// Tree operators: enumeration, random generation, mutation, transfer, repair
// and validation (src/genome/ops.cpp, rules in docs/model.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "genome/json.hpp"
#include "genome/ops.hpp"
#include "genome_test_util.hpp"

namespace quadevo {
namespace {

using test::add_mutual_inhibition;
using test::genome_with_ops;

// Limit settings that stress different corners of the search space.
std::vector<GenomeLimits> limit_settings() {
  std::vector<GenomeLimits> all;
  all.push_back(GenomeLimits{});  // Table II
  all.push_back(file_limits());   // up to 4 joints
  GenomeLimits single;            // 1 joint of 1 neuron
  single.joints_max = 1;
  single.neurons_max = 1;
  all.push_back(single);
  GenomeLimits fixed4;  // exactly 4 joints of 4 neurons, dense
  fixed4.joints_min = fixed4.joints_max = 4;
  fixed4.neurons_min = fixed4.neurons_max = 4;
  fixed4.motor_density = 1.0;
  fixed4.sensor_density = 1.0;
  all.push_back(fixed4);
  GenomeLimits sparse;  // no optional synapses, narrow weights
  sparse.joints_min = 2;
  sparse.joints_max = 3;
  sparse.neurons_min = 2;
  sparse.neurons_max = 2;
  sparse.motor_density = 0.0;
  sparse.sensor_density = 0.0;
  sparse.weight_min = 1.5;
  sparse.weight_max = 2.5;
  sparse.sensor_min = 0.1;
  sparse.sensor_max = 0.2;
  all.push_back(sparse);
  GenomeLimits wide = file_limits();  // joints_max above the 4 physical joints is capped
  wide.joints_max = 9;
  all.push_back(wide);
  return all;
}

int max_joints(const GenomeLimits& limits) { return std::min(limits.joints_max, 4); }

bool joint_moves(const JointNode& j) {
  return std::any_of(j.neurons.begin(), j.neurons.end(), [](const NeuronNode& n) { return n.op != 0; });
}

bool has_source(const NeuronNode& n, LegRelation leg, int joint, int neuron) {
  return std::any_of(n.motor.begin(), n.motor.end(), [&](const MotorSynapse& s) {
    return s.leg == leg && s.joint == joint && s.neuron == neuron;
  });
}

// Checks the invariants random_genome promises on top of validity.
void expect_random_invariants(const Genome& g, const GenomeLimits& limits) {
  ASSERT_EQ(validate(g, limits), std::nullopt);
  for (int j = 0; j < g.joint_count(); ++j) {
    const auto& joint = g.joints[static_cast<std::size_t>(j)];
    EXPECT_TRUE(joint_moves(joint)) << "joint " << j << " has only 0 operators";
    for (int k = 0; k < static_cast<int>(joint.neurons.size()); ++k)
      for (int kk = 0; kk < static_cast<int>(joint.neurons.size()); ++kk)
        if (kk != k)
          EXPECT_TRUE(has_source(joint.neurons[static_cast<std::size_t>(k)], LegRelation::kSame, j, kk))
              << "missing mutual inhibition " << j << "." << kk << " -> " << j << "." << k;
  }
}

TEST(EnumerateNodes, TreeOrder) {
  const Genome g = genome_with_ops({{1, -1}, {1}, {0, 1, -1}});
  const std::vector<NodeRef> expected = {{0, -1}, {0, 0}, {0, 1}, {1, -1}, {1, 0}, {2, -1}, {2, 0}, {2, 1}, {2, 2}};
  EXPECT_EQ(enumerate_nodes(g), expected);
  EXPECT_TRUE(enumerate_nodes(Genome{}).empty());
}

TEST(RandomGenome, ValidOverManySeedsAndLimits) {
  for (const auto& limits : limit_settings()) {
    for (std::uint64_t seed = 0; seed < 400; ++seed) {
      Rng rng = Rng::stream(seed, {1});
      const Genome g = random_genome(rng, limits);
      expect_random_invariants(g, limits);
      EXPECT_GE(g.joint_count(), limits.joints_min);
      EXPECT_LE(g.joint_count(), max_joints(limits));
      if (HasFailure()) return;
    }
  }
}

TEST(RandomGenome, FixedCountsAreHonoured) {
  const GenomeLimits limits = file_limits();
  for (int joints = 1; joints <= 4; ++joints)
    for (int neurons = 1; neurons <= 4; ++neurons)
      for (std::uint64_t seed = 0; seed < 20; ++seed) {
        Rng rng(seed);
        const Genome g = random_genome(rng, limits, joints, neurons);
        expect_random_invariants(g, limits);
        ASSERT_EQ(g.joint_count(), joints);
        for (const auto& j : g.joints) ASSERT_EQ(static_cast<int>(j.neurons.size()), neurons);
      }
}

TEST(RandomGenome, FixedCountsOutsideLimitsThrow) {
  Rng rng(1);
  const GenomeLimits limits;  // joints 1..3
  EXPECT_THROW(random_genome(rng, limits, 4), std::invalid_argument);
  EXPECT_THROW(random_genome(rng, limits, 0), std::invalid_argument);
  EXPECT_THROW(random_genome(rng, limits, 2, 5), std::invalid_argument);
  GenomeLimits bad;
  bad.neurons_min = 3;
  bad.neurons_max = 2;
  EXPECT_THROW(random_genome(rng, bad), std::invalid_argument);
}

TEST(RandomGenome, CountsCoverTheirRangeUniformly) {
  const GenomeLimits limits = file_limits();
  std::map<int, int> joints, neurons;
  const int trials = 4000;
  for (int t = 0; t < trials; ++t) {
    Rng rng = Rng::stream(7, {static_cast<std::uint64_t>(t)});
    const Genome g = random_genome(rng, limits);
    ++joints[g.joint_count()];
    ++neurons[static_cast<int>(g.joints[0].neurons.size())];
  }
  for (int c = 1; c <= 4; ++c) {
    EXPECT_NEAR(joints[c], trials / 4, trials / 20) << "joint count " << c;
    EXPECT_NEAR(neurons[c], trials / 4, trials / 20) << "neuron count " << c;
  }
}

TEST(RandomGenome, OperatorsAreUniformOverPlusMinusZeroButNeverAllZero) {
  const GenomeLimits limits = file_limits();
  std::map<int, int> ops;
  int single_neuron_joints = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    Rng rng(seed);
    const Genome g = random_genome(rng, limits, 4, 4);
    for (const auto& j : g.joints)
      for (const auto& n : j.neurons) ++ops[n.op];
    Rng rng1(seed);
    const Genome one = random_genome(rng1, limits, 4, 1);
    for (const auto& j : one.joints) {
      ++single_neuron_joints;
      EXPECT_NE(j.neurons[0].op, 0);
    }
  }
  EXPECT_GT(single_neuron_joints, 0);
  const int total = ops[1] + ops[-1] + ops[0];
  // With 4 neurons the all-zero redraw barely shifts the thirds (1/81 of joints).
  EXPECT_NEAR(ops[1] / double(total), 1.0 / 3, 0.02);
  EXPECT_NEAR(ops[-1] / double(total), 1.0 / 3, 0.02);
  EXPECT_NEAR(ops[0] / double(total), 1.0 / 3, 0.02);
}

TEST(RandomGenome, ZeroDensityGivesOnlyMutualInhibition) {
  GenomeLimits limits = file_limits();
  limits.motor_density = 0.0;
  limits.sensor_density = 0.0;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    Rng rng(seed);
    const Genome g = random_genome(rng, limits);
    expect_random_invariants(g, limits);
    for (int j = 0; j < g.joint_count(); ++j)
      for (const auto& n : g.joints[static_cast<std::size_t>(j)].neurons) {
        EXPECT_EQ(n.motor.size() + 1, g.joints[static_cast<std::size_t>(j)].neurons.size());
        for (const auto& s : n.motor) {
          EXPECT_EQ(s.leg, LegRelation::kSame);
          EXPECT_EQ(s.joint, j);
        }
        EXPECT_TRUE(n.sensory.empty());
      }
  }
}

TEST(RandomGenome, FullDensityGivesEverySourceButSelf) {
  GenomeLimits limits = file_limits();
  limits.motor_density = 1.0;
  limits.sensor_density = 1.0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng rng(seed);
    const Genome g = random_genome(rng, limits);
    ASSERT_EQ(validate(g, limits), std::nullopt);
    const auto per_leg = static_cast<std::size_t>(g.neurons_per_leg());
    for (const auto& j : g.joints)
      for (const auto& n : j.neurons) {
        EXPECT_EQ(n.motor.size(), 4 * per_leg - 1);
        EXPECT_EQ(n.sensory.size(), 6u);
      }
  }
}

TEST(RandomGenome, DensityAndWeightDistribution) {
  GenomeLimits limits = file_limits();
  limits.motor_density = 0.3;
  limits.sensor_density = 0.6;
  long optional_possible = 0, optional_present = 0, sensor_present = 0, sensor_possible = 0;
  double weight_sum = 0.0, sensor_sum = 0.0;
  long weights = 0, sensors = 0;
  for (std::uint64_t seed = 0; seed < 600; ++seed) {
    Rng rng(seed);
    const Genome g = random_genome(rng, limits);
    const int per_leg = g.neurons_per_leg();
    for (int j = 0; j < g.joint_count(); ++j) {
      const auto& joint = g.joints[static_cast<std::size_t>(j)];
      const int own = static_cast<int>(joint.neurons.size());
      for (const auto& n : joint.neurons) {
        optional_possible += 4 * per_leg - 1 - (own - 1);
        for (const auto& s : n.motor) {
          if (!(s.leg == LegRelation::kSame && s.joint == j)) ++optional_present;
          weight_sum += s.weight;
          ++weights;
        }
        sensor_possible += 6;
        sensor_present += static_cast<long>(n.sensory.size());
        for (const auto& s : n.sensory) sensor_sum += s.weight;
        sensors += static_cast<long>(n.sensory.size());
      }
    }
  }
  EXPECT_NEAR(optional_present / double(optional_possible), 0.3, 0.02);
  EXPECT_NEAR(sensor_present / double(sensor_possible), 0.6, 0.02);
  EXPECT_NEAR(weight_sum / double(weights), 2.0, 0.05);  // uniform in [0, 4]
  EXPECT_NEAR(sensor_sum / double(sensors), 0.0, 0.03);  // uniform in [-1, 1]
}

TEST(RandomGenome, DeterministicForASeed) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng a = Rng::stream(seed, {3, 4});
    Rng b = Rng::stream(seed, {3, 4});
    EXPECT_TRUE(test::bit_identical(random_genome(a, file_limits()), random_genome(b, file_limits())));
  }
  int differing = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng a(seed), b(seed + 1000);
    differing += random_genome(a, file_limits()) == random_genome(b, file_limits()) ? 0 : 1;
  }
  EXPECT_EQ(differing, 50);
}

TEST(RandomGenome, GoldenGenomeForSeed42) {
  // Pins the consumption order of random numbers: any change to the generator
  // changes every evolution run, so it must be deliberate (update this value).
  Rng rng(42);
  const Genome g = random_genome(rng, GenomeLimits{});
  EXPECT_EQ(g.neurons_per_joint_text(), "4;2");
  EXPECT_EQ(test::motor_synapses(g), 24);
  EXPECT_EQ(g.joints[0].neurons[0].op, -1);
  EXPECT_EQ(g.joints[0].neurons[0].motor[0].weight, 0x1.dc63312ab30e7p+1);
}

TEST(MutateNode, KeepsValidityOverThousandsOfTrials) {
  for (const auto& limits : limit_settings()) {
    for (std::uint64_t trial = 0; trial < 1500; ++trial) {
      Rng rng = Rng::stream(trial, {11});
      Genome g = random_genome(rng, limits);
      const auto nodes = enumerate_nodes(g);
      const NodeRef node = nodes[rng.below(nodes.size())];
      mutate_node(rng, g, node, limits);
      ASSERT_EQ(validate(g, limits), std::nullopt) << "trial " << trial;
      for (const auto& j : g.joints) ASSERT_TRUE(joint_moves(j)) << "trial " << trial;
    }
  }
}

TEST(MutateNode, LongRandomWalkStaysValidAndVisitsAllJointCounts) {
  for (const auto& limits : limit_settings()) {
    Rng rng(99);
    Genome g = random_genome(rng, limits);
    std::map<int, int> seen;
    for (int step = 0; step < 3000; ++step) {
      const auto nodes = enumerate_nodes(g);
      mutate_node(rng, g, nodes[rng.below(nodes.size())], limits);
      ASSERT_EQ(validate(g, limits), std::nullopt) << "step " << step;
      ++seen[g.joint_count()];
    }
    for (int c = limits.joints_min; c <= max_joints(limits); ++c) EXPECT_GT(seen[c], 0) << "joint count " << c;
  }
}

TEST(MutateNode, JointVariantsAreOneThirdEach) {
  // From 2 joints under 1..3: removal gives 1 joint, append 3 joints, plain
  // regeneration 2 joints.
  const GenomeLimits limits;
  std::map<int, int> counts;
  const int trials = 3000;
  for (int t = 0; t < trials; ++t) {
    Rng rng = Rng::stream(5, {static_cast<std::uint64_t>(t)});
    Genome g = random_genome(rng, limits, 2);
    mutate_node(rng, g, {0, -1}, limits);
    ++counts[g.joint_count()];
  }
  for (int c = 1; c <= 3; ++c) EXPECT_NEAR(counts[c], trials / 3, trials / 20) << c;
}

TEST(MutateNode, JointAtTheLimitsIsRegeneratedInstead) {
  GenomeLimits limits;
  limits.joints_min = limits.joints_max = 2;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    Genome g = random_genome(rng, limits);
    mutate_node(rng, g, {1, -1}, limits);
    ASSERT_EQ(g.joint_count(), 2);
    ASSERT_EQ(validate(g, limits), std::nullopt);
  }
}

TEST(MutateNode, RemovingAJointRenumbersLaterSources) {
  const GenomeLimits limits = file_limits();
  // Joint 0 neuron 0 listens to joint 1 neuron 0 and joint 2 neuron 1.
  Genome base = genome_with_ops({{1, -1}, {1}, {1, -1}});
  add_mutual_inhibition(base, 2.0);
  base.joints[0].neurons[0].motor.push_back({LegRelation::kLateral, 1, 0, 1.25});
  base.joints[0].neurons[0].motor.push_back({LegRelation::kDiagonal, 2, 1, 0.5});
  ASSERT_EQ(validate(base, limits), std::nullopt);
  bool removed = false;
  for (std::uint64_t seed = 0; seed < 100 && !removed; ++seed) {
    Genome g = base;
    Rng rng(seed);
    mutate_node(rng, g, {1, -1}, limits);
    if (g.joint_count() != 2) continue;
    removed = true;
    ASSERT_EQ(validate(g, limits), std::nullopt);
    const auto& motor = g.joints[0].neurons[0].motor;
    // The synapse from the removed joint is gone; the one from joint 2 now names joint 1.
    ASSERT_EQ(motor.size(), 2u);
    EXPECT_EQ(motor[0], (MotorSynapse{LegRelation::kSame, 0, 1, 2.0}));
    EXPECT_EQ(motor[1], (MotorSynapse{LegRelation::kDiagonal, 1, 1, 0.5}));
    EXPECT_EQ(g.joints[1].neurons[1].op, -1);
    EXPECT_EQ(g.joints[1].neurons[1].motor[0], (MotorSynapse{LegRelation::kSame, 1, 0, 2.0}));
  }
  EXPECT_TRUE(removed);
}

TEST(MutateNode, RegeneratingAJointDropsSourcesThatVanished) {
  const GenomeLimits limits = file_limits();
  Genome base = genome_with_ops({{1, -1, 1, -1}, {1, -1, 1, -1}});
  add_mutual_inhibition(base, 1.0);
  base.joints[0].neurons[0].motor.push_back({LegRelation::kSame, 1, 3, 3.0});  // from joint 1's last neuron
  int shrunk = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Genome g = base;
    Rng rng(seed);
    mutate_node(rng, g, {1, -1}, limits);
    ASSERT_EQ(validate(g, limits), std::nullopt);
    if (g.joint_count() >= 2 && g.joints[1].neurons.size() < 4) {
      ++shrunk;
      EXPECT_FALSE(has_source(g.joints[0].neurons[0], LegRelation::kSame, 1, 3));
    }
  }
  EXPECT_GT(shrunk, 0);
}

TEST(MutateNode, NeuronMutationKeepsStructureOperatorAndOtherNeurons) {
  const GenomeLimits limits = file_limits();
  int changed = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Rng rng(seed);
    const Genome before = random_genome(rng, limits);
    const auto nodes = enumerate_nodes(before);
    NodeRef node = nodes[rng.below(nodes.size())];
    if (node.is_joint()) node.neuron = 0;
    Genome after = before;
    mutate_node(rng, after, node, limits);
    expect_random_invariants(after, limits);
    ASSERT_EQ(after.neurons_per_joint_text(), before.neurons_per_joint_text());
    for (int j = 0; j < before.joint_count(); ++j)
      for (int k = 0; k < static_cast<int>(before.joints[static_cast<std::size_t>(j)].neurons.size()); ++k) {
        const auto& b = before.joints[static_cast<std::size_t>(j)].neurons[static_cast<std::size_t>(k)];
        const auto& a = after.joints[static_cast<std::size_t>(j)].neurons[static_cast<std::size_t>(k)];
        EXPECT_EQ(a.op, b.op);
        if (j != node.joint || k != node.neuron) EXPECT_EQ(a, b);
        else changed += a == b ? 0 : 1;
      }
  }
  EXPECT_GT(changed, 250);
}

TEST(MutateNode, Deterministic) {
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    Rng r0(seed);
    const Genome base = random_genome(r0, file_limits());
    Genome a = base, b = base;
    Rng ra = Rng::stream(seed, {2}), rb = Rng::stream(seed, {2});
    mutate_node(ra, a, {0, -1}, file_limits());
    mutate_node(rb, b, {0, -1}, file_limits());
    EXPECT_TRUE(test::bit_identical(a, b));
  }
}

TEST(MutateNode, RejectsMissingNodes) {
  Rng rng(1);
  Genome g = random_genome(rng, GenomeLimits{}, 2, 2);
  EXPECT_THROW(mutate_node(rng, g, {2, -1}, GenomeLimits{}), std::invalid_argument);
  EXPECT_THROW(mutate_node(rng, g, {0, 2}, GenomeLimits{}), std::invalid_argument);
}

// bp.mutation = "perturb": the same synapses, each weight a Gaussian step away
// (sigma * its range), clamped; every other neuron as it was.
TEST(PerturbNeuron, KeepsTheSynapsesAndStepsEachWeightBySigma) {
  const GenomeLimits limits = file_limits();
  const double sigma = 0.05;
  double motor_sq = 0.0, sensor_sq = 0.0;
  int motor_steps = 0, sensor_steps = 0, clamped = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    Rng rng(seed);
    const Genome before = random_genome(rng, limits);
    const auto nodes = enumerate_nodes(before);
    NodeRef node = nodes[rng.below(nodes.size())];
    if (node.is_joint()) node.neuron = 0;
    Genome after = before;
    perturb_neuron(rng, after, node, sigma, limits);
    EXPECT_EQ(validate(after, limits), std::nullopt);
    for (int j = 0; j < before.joint_count(); ++j)
      for (int k = 0; k < static_cast<int>(before.joints[static_cast<std::size_t>(j)].neurons.size()); ++k) {
        const auto& b = before.joints[static_cast<std::size_t>(j)].neurons[static_cast<std::size_t>(k)];
        const auto& a = after.joints[static_cast<std::size_t>(j)].neurons[static_cast<std::size_t>(k)];
        if (j != node.joint || k != node.neuron) {
          EXPECT_EQ(a, b);
          continue;
        }
        EXPECT_EQ(a.op, b.op);
        ASSERT_EQ(a.motor.size(), b.motor.size());
        ASSERT_EQ(a.sensory.size(), b.sensory.size());
        for (std::size_t m = 0; m < a.motor.size(); ++m) {
          EXPECT_EQ(a.motor[m].leg, b.motor[m].leg);
          EXPECT_EQ(a.motor[m].joint, b.motor[m].joint);
          EXPECT_EQ(a.motor[m].neuron, b.motor[m].neuron);
          EXPECT_GE(a.motor[m].weight, limits.weight_min);
          EXPECT_LE(a.motor[m].weight, limits.weight_max);
          const bool at_edge = a.motor[m].weight == limits.weight_min || a.motor[m].weight == limits.weight_max;
          clamped += at_edge;
          if (at_edge) continue;
          const double step = (a.motor[m].weight - b.motor[m].weight) / (limits.weight_max - limits.weight_min);
          motor_sq += step * step;
          ++motor_steps;
        }
        for (std::size_t m = 0; m < a.sensory.size(); ++m) {
          EXPECT_EQ(a.sensory[m].source, b.sensory[m].source);
          if (a.sensory[m].weight == limits.sensor_min || a.sensory[m].weight == limits.sensor_max) continue;
          const double step = (a.sensory[m].weight - b.sensory[m].weight) / (limits.sensor_max - limits.sensor_min);
          sensor_sq += step * step;
          ++sensor_steps;
        }
      }
  }
  ASSERT_GT(motor_steps, 200);
  ASSERT_GT(sensor_steps, 100);
  // The steps' spread is sigma (within sampling error), not a fresh draw's (about 0.29 of the range).
  EXPECT_NEAR(std::sqrt(motor_sq / motor_steps), sigma, 0.2 * sigma);
  EXPECT_NEAR(std::sqrt(sensor_sq / sensor_steps), sigma, 0.2 * sigma);
  EXPECT_LT(clamped, motor_steps / 10);
  Rng base(7), a(8), b(8);
  Genome ga = random_genome(base, limits, 2, 2), gb = ga;
  perturb_neuron(a, ga, {1, 1}, sigma, limits);
  perturb_neuron(b, gb, {1, 1}, sigma, limits);
  EXPECT_TRUE(test::bit_identical(ga, gb)) << "deterministic for a stream";
}

TEST(PerturbNeuron, RejectsJointNodesMissingNeuronsAndBadSigma) {
  Rng rng(1);
  Genome g = random_genome(rng, GenomeLimits{}, 2, 2);
  EXPECT_THROW(perturb_neuron(rng, g, {0, -1}, 0.1, GenomeLimits{}), std::invalid_argument);
  EXPECT_THROW(perturb_neuron(rng, g, {0, 2}, 0.1, GenomeLimits{}), std::invalid_argument);
  EXPECT_THROW(perturb_neuron(rng, g, {2, 0}, 0.1, GenomeLimits{}), std::invalid_argument);
  EXPECT_THROW(perturb_neuron(rng, g, {0, 0}, 0.0, GenomeLimits{}), std::invalid_argument);
}

TEST(TransferSubtree, KeepsValidityOverThousandsOfTrials) {
  for (const auto& limits : limit_settings()) {
    for (std::uint64_t trial = 0; trial < 1500; ++trial) {
      Rng rng = Rng::stream(trial, {21});
      const Genome src = random_genome(rng, limits);
      Genome dst = random_genome(rng, limits);
      const auto src_nodes = enumerate_nodes(src);
      const NodeRef from = src_nodes[rng.below(src_nodes.size())];
      // Any destination address, also ones that do not exist (clamped).
      NodeRef to{rng.range(-1, 5), from.is_joint() ? -1 : rng.range(0, 5)};
      transfer_subtree(src, from, dst, to, limits);
      ASSERT_EQ(validate(dst, limits), std::nullopt) << "trial " << trial;
    }
  }
}

TEST(TransferSubtree, JointOverJointCopiesTheNeurons) {
  const GenomeLimits limits = file_limits();
  Rng rng(3);
  const Genome src = random_genome(rng, limits, 3, 2);
  Genome dst = random_genome(rng, limits, 3, 3);
  transfer_subtree(src, {1, -1}, dst, {1, -1}, limits);
  ASSERT_EQ(validate(dst, limits), std::nullopt);
  // Same position and same neighbours' sizes: the copy is exact.
  EXPECT_EQ(dst.joints[1], src.joints[1]);
  EXPECT_EQ(dst.neurons_per_joint_text(), "3;2;3");
}

TEST(TransferSubtree, JointRelabelsItsOwnJointAndClampsTheDestination) {
  const GenomeLimits limits = file_limits();
  Genome src = genome_with_ops({{1, -1}, {1}});
  add_mutual_inhibition(src, 2.0);
  src.joints[0].neurons[0].motor.push_back({LegRelation::kLateral, 1, 0, 1.0});  // from src joint 1
  Genome dst = genome_with_ops({{1}, {-1}, {1, 0}});
  // `to` = joint 7 does not exist: the last joint (2) is replaced.
  transfer_subtree(src, {0, -1}, dst, {7, -1}, limits);
  ASSERT_EQ(validate(dst, limits), std::nullopt);
  ASSERT_EQ(dst.neurons_per_joint_text(), "1;1;2");
  const auto& n0 = dst.joints[2].neurons[0];
  EXPECT_EQ(n0.op, 1);
  // The mutual inhibition follows the joint to its new index 2; the source
  // at src joint 1 stays joint 1 (the relabeling only swaps 0 and 2).
  ASSERT_EQ(n0.motor.size(), 2u);
  EXPECT_EQ(n0.motor[0], (MotorSynapse{LegRelation::kSame, 2, 1, 2.0}));
  EXPECT_EQ(n0.motor[1], (MotorSynapse{LegRelation::kLateral, 1, 0, 1.0}));
  EXPECT_EQ(dst.joints[2].neurons[1].motor[0], (MotorSynapse{LegRelation::kSame, 2, 0, 2.0}));
}

TEST(TransferSubtree, NeuronOverNeuronKeepsTheOperatorAndSwapsSiblings) {
  const GenomeLimits limits = file_limits();
  Genome src = genome_with_ops({{1, -1}});
  add_mutual_inhibition(src, 2.5);
  src.joints[0].neurons[1].sensory.push_back({SensorSource::kRoll, -0.5});
  src.joints[0].neurons[1].motor.push_back({LegRelation::kLateral, 0, 1, 0.75});  // its own lateral mirror
  Genome dst = genome_with_ops({{0, 1}});
  transfer_subtree(src, {0, 1}, dst, {0, 0}, limits);
  ASSERT_EQ(validate(dst, limits), std::nullopt);
  const auto& n = dst.joints[0].neurons[0];
  EXPECT_EQ(n.op, 0);  // operator of the destination stays
  ASSERT_EQ(n.motor.size(), 2u);
  // Listened to sibling 0 at position 1; now at position 0 it listens to sibling 1.
  EXPECT_EQ(n.motor[0], (MotorSynapse{LegRelation::kSame, 0, 1, 2.5}));
  EXPECT_EQ(n.motor[1], (MotorSynapse{LegRelation::kLateral, 0, 0, 0.75}));
  EXPECT_EQ(n.sensory, src.joints[0].neurons[1].sensory);
  EXPECT_TRUE(dst.joints[0].neurons[1].motor.empty());  // untouched
}

TEST(TransferSubtree, NeuronDestinationIsClampedAndDanglingSourcesDropped) {
  const GenomeLimits limits = file_limits();
  Genome src = genome_with_ops({{1, -1, 1, -1}, {1}});
  add_mutual_inhibition(src, 1.0);
  Genome dst = genome_with_ops({{1, -1}});
  transfer_subtree(src, {0, 0}, dst, {5, 9}, limits);  // clamped to (0, 1)
  ASSERT_EQ(validate(dst, limits), std::nullopt);
  const auto& n = dst.joints[0].neurons[1];
  // src neuron 0 heard 1, 2, 3; moved to 1 it hears 0 (swapped), 2 and 3 do not exist.
  ASSERT_EQ(n.motor.size(), 1u);
  EXPECT_EQ(n.motor[0], (MotorSynapse{LegRelation::kSame, 0, 0, 1.0}));
}

TEST(TransferSubtree, RejectsMismatchedKindsAndMissingSources) {
  const Genome src = genome_with_ops({{1}});
  Genome dst = genome_with_ops({{1}});
  EXPECT_THROW(transfer_subtree(src, {0, -1}, dst, {0, 0}, file_limits()), std::invalid_argument);
  EXPECT_THROW(transfer_subtree(src, {1, -1}, dst, {0, -1}, file_limits()), std::invalid_argument);
  EXPECT_THROW(transfer_subtree(src, {0, 3}, dst, {0, 0}, file_limits()), std::invalid_argument);
}

TEST(Repair, DropsDanglingSelfDuplicateAndNonFiniteAndClamps) {
  const GenomeLimits limits = file_limits();
  Genome g = genome_with_ops({{1, -1}});
  auto& motor = g.joints[0].neurons[0].motor;
  motor = {{LegRelation::kSame, 0, 1, 9.0},                                     // clamped to 4
           {LegRelation::kSame, 0, 0, 1.0},                                     // self
           {LegRelation::kSame, 0, 1, 1.0},                                     // duplicate
           {LegRelation::kLateral, 1, 0, 1.0},                                  // dangling joint
           {LegRelation::kLateral, 0, 2, 1.0},                                  // dangling neuron
           {LegRelation::kLateral, 0, 0, std::numeric_limits<double>::quiet_NaN()},  // not finite
           {LegRelation::kDiagonal, 0, 0, -1.0}};                               // clamped to 0
  g.joints[0].neurons[0].sensory = {{SensorSource::kPitch, 3.0}, {SensorSource::kPitch, 0.1}, {SensorSource::kRoll, -2.0}};
  repair(g, limits);
  ASSERT_EQ(validate(g, limits), std::nullopt);
  const std::vector<MotorSynapse> expected_motor = {{LegRelation::kSame, 0, 1, 4.0}, {LegRelation::kDiagonal, 0, 0, 0.0}};
  EXPECT_EQ(motor, expected_motor);
  const std::vector<SensorSynapse> expected_sensory = {{SensorSource::kPitch, 1.0}, {SensorSource::kRoll, -1.0}};
  EXPECT_EQ(g.joints[0].neurons[0].sensory, expected_sensory);
}

TEST(Repair, CutsCountsAboveTheMaxima) {
  GenomeLimits limits;  // 1..3 joints
  Genome g = genome_with_ops({{1}, {1}, {1}, {1, -1, 1, -1}});
  g.joints[0].neurons[0].motor.push_back({LegRelation::kSame, 3, 0, 1.0});
  limits.neurons_max = 2;
  g.joints[1].neurons = {NeuronNode{1, {}, {}}, NeuronNode{-1, {}, {}}, NeuronNode{1, {}, {}}};
  repair(g, limits);
  EXPECT_EQ(g.neurons_per_joint_text(), "1;2;1");
  EXPECT_TRUE(g.joints[0].neurons[0].motor.empty());
  EXPECT_EQ(validate(g, limits), std::nullopt);
}

// validate(): one case per rule, each naming its path.
struct ValidateCase {
  const char* name;
  void (*edit)(Genome&);
  const char* message;
};

Genome validate_base() {
  Genome g = genome_with_ops({{1, -1}, {1, -1}});
  add_mutual_inhibition(g, 2.0);
  g.joints[1].neurons[0].motor.push_back({LegRelation::kLateral, 0, 0, 1.0});
  g.joints[1].neurons[0].sensory.push_back({SensorSource::kOwnFoot, 0.5});
  return g;
}

TEST(Validate, AcceptsTheBase) { EXPECT_EQ(validate(validate_base(), file_limits()), std::nullopt); }

TEST(Validate, NamesThePathOfEachDefect) {
  const std::vector<ValidateCase> cases = {
      {"no joints", [](Genome& g) { g.joints.clear(); }, "joints: expected 1..4 joints, got 0"},
      {"five joints", [](Genome& g) { g.joints.resize(5, g.joints[0]); }, "joints: expected 1..4 joints, got 5"},
      {"no neurons", [](Genome& g) { g.joints[1].neurons.clear(); }, "joints[1].neurons: expected 1..4 neurons, got 0"},
      {"five neurons", [](Genome& g) { g.joints[0].neurons.resize(5); },
       "joints[0].neurons: expected 1..4 neurons, got 5"},
      {"op", [](Genome& g) { g.joints[1].neurons[1].op = 2; }, "joints[1].neurons[1].op: expected +1, -1 or 0, got 2"},
      {"leg", [](Genome& g) { g.joints[1].neurons[0].motor[1].leg = static_cast<LegRelation>(4); },
       "joints[1].neurons[0].motor[1].leg: expected a leg relation 0..3, got 4"},
      {"dangling joint", [](Genome& g) { g.joints[1].neurons[0].motor[1].joint = 2; },
       "joints[1].neurons[0].motor[1].joint: expected 0..1, got 2"},
      {"negative joint", [](Genome& g) { g.joints[1].neurons[0].motor[1].joint = -1; },
       "joints[1].neurons[0].motor[1].joint: expected 0..1, got -1"},
      {"dangling neuron",
       [](Genome& g) {
         g.joints[1].neurons[0].motor.push_back({LegRelation::kSame, 0, 0, 1.0});
         g.joints[1].neurons[0].motor.push_back({LegRelation::kFrontBack, 0, 3, 1.0});
       },
       "joints[1].neurons[0].motor[3].neuron: expected 0..1, got 3"},
      {"self", [](Genome& g) { g.joints[1].neurons[1].motor[0].neuron = 1; },
       "joints[1].neurons[1].motor[0]: expected a source other than the neuron itself, got a self-synapse (same leg, "
       "joint 1, neuron 1)"},
      {"duplicate", [](Genome& g) { g.joints[1].neurons[0].motor.push_back(g.joints[1].neurons[0].motor[0]); },
       "joints[1].neurons[0].motor[2]: expected a source not used by another motor synapse of this neuron, got the "
       "source of motor[0] (same, joint 1, neuron 1)"},
      {"weight high", [](Genome& g) { g.joints[0].neurons[0].motor[0].weight = 4.5; },
       "joints[0].neurons[0].motor[0].weight: expected a finite value in [0, 4], got 4.5"},
      {"weight low", [](Genome& g) { g.joints[0].neurons[0].motor[0].weight = -0.25; },
       "joints[0].neurons[0].motor[0].weight: expected a finite value in [0, 4], got -0.25"},
      {"weight nan",
       [](Genome& g) { g.joints[0].neurons[0].motor[0].weight = std::numeric_limits<double>::quiet_NaN(); },
       "joints[0].neurons[0].motor[0].weight: expected a finite value in [0, 4], got nan"},
      {"sensor source", [](Genome& g) { g.joints[1].neurons[0].sensory[0].source = static_cast<SensorSource>(6); },
       "joints[1].neurons[0].sensory[0].source: expected a sensor source 0..5, got 6"},
      {"sensor weight", [](Genome& g) { g.joints[1].neurons[0].sensory[0].weight = -1.5; },
       "joints[1].neurons[0].sensory[0].weight: expected a finite value in [-1, 1], got -1.5"},
      {"sensor inf",
       [](Genome& g) { g.joints[1].neurons[0].sensory[0].weight = std::numeric_limits<double>::infinity(); },
       "joints[1].neurons[0].sensory[0].weight: expected a finite value in [-1, 1], got inf"},
      {"sensor duplicate",
       [](Genome& g) { g.joints[1].neurons[0].sensory.push_back({SensorSource::kOwnFoot, 0.1}); },
       "joints[1].neurons[0].sensory[1].source: expected a source not used by another sensory synapse of this "
       "neuron, got the source of sensory[0]"},
  };
  for (const auto& c : cases) {
    Genome g = validate_base();
    c.edit(g);
    const auto message = validate(g, file_limits());
    ASSERT_TRUE(message.has_value()) << c.name;
    EXPECT_EQ(*message, c.message) << c.name;
  }
}

TEST(Validate, UsesTheGivenLimits) {
  Genome g = validate_base();
  GenomeLimits limits = file_limits();
  limits.joints_max = 1;
  EXPECT_EQ(validate(g, limits).value_or(""), "joints: expected 1..1 joints, got 2");
  limits = file_limits();
  limits.weight_max = 1.5;
  EXPECT_EQ(validate(g, limits).value_or(""),
            "joints[0].neurons[0].motor[0].weight: expected a finite value in [0, 1.5], got 2");
  limits = file_limits();
  limits.joints_max = 8;  // never more than the 4 physical joints
  g.joints.resize(5, g.joints[0]);
  EXPECT_EQ(validate(g, limits).value_or(""), "joints: expected 1..4 joints, got 5");
}

}  // namespace
}  // namespace quadevo
