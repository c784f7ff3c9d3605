// Symmetric expansion of one leg's tree to the 4-leg network, and its cost
// (src/genome/expand.cpp, rule in docs/model.md).
#include <gtest/gtest.h>

#include <stdexcept>

#include "cpg/network.hpp"
#include "cpg/params.hpp"
#include "genome/expand.hpp"
#include "genome/json.hpp"
#include "genome/ops.hpp"
#include "genome_test_util.hpp"

namespace quadevo {
namespace {

using test::genome_with_ops;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

TEST(Expand, NeuronIndexingIsLegMajorThenJointThenNeuron) {
  const Genome g = genome_with_ops({{1, -1}, {0, 1, -1}});
  EXPECT_EQ(g.neurons_per_leg(), 5);
  EXPECT_EQ(g.neurons_per_joint_text(), "2;3");
  const Network net = expand(g);
  EXPECT_EQ(net.evolved_joints, 2);
  EXPECT_EQ(net.neurons_per_leg, 5);
  ASSERT_EQ(net.neuron_count(), 20);
  const int ops[5] = {1, -1, 0, 1, -1};
  const int joints[5] = {0, 0, 1, 1, 1};
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(net.leg[at(i)], i / 5) << i;
    EXPECT_EQ(net.joint[at(i)], joints[i % 5]) << i;
    EXPECT_EQ(net.op[at(i)], ops[i % 5]) << i;
  }
  const std::vector<int> joint_begin = {0, 2, 5, 7, 10, 12, 15, 17, 20};
  EXPECT_EQ(net.joint_begin, joint_begin);
}

TEST(Expand, MotorSourceIsTheXorLegAndGainIsWeightTimesSourceOperator) {
  Genome g = genome_with_ops({{1, -1}, {0, 1}});
  // Neuron (joint 1, neuron 1) hears: lateral (0,1) with J=-1, diagonal (1,0) with J=0,
  // front_back (0,0) with J=+1.
  auto& motor = g.joints[1].neurons[1].motor;
  motor.push_back({LegRelation::kLateral, 0, 1, 2.5});
  motor.push_back({LegRelation::kDiagonal, 1, 0, 3.0});
  motor.push_back({LegRelation::kFrontBack, 0, 0, 1.5});
  ASSERT_EQ(validate(g, file_limits()), std::nullopt);
  const Network net = expand(g);
  const int per_leg = 4;
  for (int leg = 0; leg < kLegs; ++leg) {
    const int i = leg * per_leg + 3;  // local index of (1, 1)
    ASSERT_EQ(net.motor_begin[at(i) + 1] - net.motor_begin[at(i)], 3);
    const auto b = at(net.motor_begin[at(i)]);
    EXPECT_EQ(net.motor_src[b + 0], (leg ^ 1) * per_leg + 1);
    EXPECT_EQ(net.motor_src[b + 1], (leg ^ 3) * per_leg + 2);
    EXPECT_EQ(net.motor_src[b + 2], (leg ^ 2) * per_leg + 0);
    EXPECT_DOUBLE_EQ(net.motor_gain[b + 0], -2.5);
    EXPECT_DOUBLE_EQ(net.motor_gain[b + 1], 0.0);
    EXPECT_DOUBLE_EQ(net.motor_gain[b + 2], 1.5);
    EXPECT_DOUBLE_EQ(net.motor_weight[b + 0], 2.5);
    EXPECT_DOUBLE_EQ(net.motor_weight[b + 1], 3.0);
  }
  // Concrete: hind-left (leg 2) lateral -> hind-right (leg 3).
  EXPECT_EQ(net.motor_src[at(net.motor_begin[at(2 * per_leg + 3)])], 3 * per_leg + 1);
}

TEST(Expand, SensorsMapToAbsoluteSourcesAndRollFlipsOnTheRight) {
  Genome g = genome_with_ops({{1}});
  g.joints[0].neurons[0].sensory = {{SensorSource::kPitch, 0.1},       {SensorSource::kRoll, 0.3},
                                    {SensorSource::kOwnFoot, 0.4},     {SensorSource::kLateralFoot, 0.5},
                                    {SensorSource::kFrontBackFoot, 0.6}, {SensorSource::kDiagonalFoot, 0.7}};
  const Network net = expand(g);
  // Expected absolute contact sensor per leg for own, lateral, front_back, diagonal.
  const int feet[kLegs][4] = {{kFrontLeft, kFrontRight, kHindLeft, kHindRight},
                              {kFrontRight, kFrontLeft, kHindRight, kHindLeft},
                              {kHindLeft, kHindRight, kFrontLeft, kFrontRight},
                              {kHindRight, kHindLeft, kFrontRight, kFrontLeft}};
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto b = at(net.sensor_begin[at(leg)]);
    ASSERT_EQ(net.sensor_begin[at(leg) + 1] - net.sensor_begin[at(leg)], 6);
    EXPECT_EQ(net.sensor_src[b + 0], kPitch);
    EXPECT_DOUBLE_EQ(net.sensor_weight[b + 0], 0.1);  // pitch is the same for every leg
    EXPECT_EQ(net.sensor_src[b + 1], kRoll);
    EXPECT_DOUBLE_EQ(net.sensor_weight[b + 1], is_right(leg) ? -0.3 : 0.3);
    for (int f = 0; f < 4; ++f) {
      EXPECT_EQ(net.sensor_src[b + 2 + at(f)], kContact0 + feet[leg][f]) << "leg " << leg << " foot relation " << f;
      EXPECT_DOUBLE_EQ(net.sensor_weight[b + 2 + at(f)], 0.4 + 0.1 * f);
    }
  }
}

TEST(Expand, MirroredLegsHaveTheSameStructure) {
  GenomeLimits dense = file_limits();
  dense.motor_density = 0.5;
  dense.sensor_density = 0.5;
  for (std::uint64_t seed = 0; seed < 100; ++seed) {
    Rng rng(seed);
    const Genome g = random_genome(rng, dense);
    const Network net = expand(g);
    ASSERT_NO_THROW(net.check());
    const int per_leg = net.neurons_per_leg;
    ASSERT_EQ(net.neuron_count(), 4 * per_leg);
    for (int local = 0; local < per_leg; ++local) {
      const auto m0 = at(net.motor_begin[at(local)]);
      const int motor_count = net.motor_begin[at(local) + 1] - net.motor_begin[at(local)];
      const auto s0 = at(net.sensor_begin[at(local)]);
      const int sensor_count = net.sensor_begin[at(local) + 1] - net.sensor_begin[at(local)];
      for (int leg = 1; leg < kLegs; ++leg) {
        const int i = leg * per_leg + local;
        EXPECT_EQ(net.op[at(i)], net.op[at(local)]);
        ASSERT_EQ(net.motor_begin[at(i) + 1] - net.motor_begin[at(i)], motor_count);
        const auto m = at(net.motor_begin[at(i)]);
        for (int s = 0; s < motor_count; ++s) {
          // Leg 0's source on leg L0 becomes leg (L0 ^ leg) with the same local index.
          const int src0 = net.motor_src[m0 + at(s)];
          const int expected_src = ((src0 / per_leg) ^ leg) * per_leg + src0 % per_leg;
          EXPECT_EQ(net.motor_src[m + at(s)], expected_src);
          EXPECT_EQ(net.motor_gain[m + at(s)], net.motor_gain[m0 + at(s)]);
        }
        ASSERT_EQ(net.sensor_begin[at(i) + 1] - net.sensor_begin[at(i)], sensor_count);
        const auto sb = at(net.sensor_begin[at(i)]);
        for (int s = 0; s < sensor_count; ++s) {
          const int src0 = net.sensor_src[s0 + at(s)];
          const double w0 = net.sensor_weight[s0 + at(s)];
          if (src0 >= kContact0) {
            EXPECT_EQ(net.sensor_src[sb + at(s)], kContact0 + ((src0 - kContact0) ^ leg));
            EXPECT_EQ(net.sensor_weight[sb + at(s)], w0);
          } else {
            EXPECT_EQ(net.sensor_src[sb + at(s)], src0);
            EXPECT_EQ(net.sensor_weight[sb + at(s)], src0 == kRoll && is_right(leg) ? -w0 : w0);
          }
        }
      }
    }
  }
}

TEST(Expand, IsDeterministic) {
  Rng rng(4);
  const Genome g = random_genome(rng, file_limits());
  const Network a = expand(g), b = expand(g);
  EXPECT_EQ(a.op, b.op);
  EXPECT_EQ(a.motor_src, b.motor_src);
  EXPECT_EQ(a.motor_gain, b.motor_gain);
  EXPECT_EQ(a.sensor_src, b.sensor_src);
  EXPECT_EQ(a.sensor_weight, b.sensor_weight);
}

TEST(Expand, RejectsDanglingSourcesInsteadOfReadingTheWrongNeuron) {
  Genome g = genome_with_ops({{1, -1}, {1}});
  g.joints[1].neurons[0].motor.push_back({LegRelation::kSame, 0, 2, 1.0});  // joint 0 has 2 neurons
  EXPECT_THROW(expand(g), std::invalid_argument);
  g.joints[1].neurons[0].motor.back() = {LegRelation::kSame, 2, 0, 1.0};
  EXPECT_THROW(expand(g), std::invalid_argument);
  g.joints[1].neurons[0].motor.clear();
  g.joints[1].neurons[0].sensory.push_back({static_cast<SensorSource>(6), 1.0});
  EXPECT_THROW(expand(g), std::invalid_argument);
}

TEST(NetworkCost, KnownGenomeAgainstTheConventionalCpg) {
  // The paper's flat-terrain result: 2 joints of 2 mutually inhibiting neurons
  // (16 neurons in all), here with one pitch synapse per leg.
  Genome g = genome_with_ops({{1, -1}, {1, -1}});
  test::add_mutual_inhibition(g, 2.0);
  g.joints[0].neurons[0].sensory.push_back({SensorSource::kPitch, 0.5});
  const Network net = expand(g);
  const int substeps = CpgParams{}.substeps;
  ASSERT_EQ(substeps, 4);
  const NetworkCost cost = network_cost(net, substeps);
  EXPECT_EQ(cost.neurons, 16);
  EXPECT_EQ(cost.synapses, 16 + 4);
  // (20 synapses + 4 * 16 neuron terms) per evaluation, 4 RK4 stages, 4 substeps.
  EXPECT_EQ(cost.multiply_adds, (20 + 64) * 4 * 4);
  const NetworkCost conventional = conventional_cost(substeps);
  EXPECT_EQ(conventional.neurons, 32);
  EXPECT_EQ(conventional.synapses, 32);
  EXPECT_EQ(conventional.multiply_adds, (32 + 128) * 4 * 4);
  EXPECT_DOUBLE_EQ(static_cast<double>(cost.multiply_adds) / static_cast<double>(conventional.multiply_adds),
                   1344.0 / 2560.0);
}

}  // namespace
}  // namespace quadevo
