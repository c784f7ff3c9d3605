#include <gtest/gtest.h>

#include "cpg/joint_map.hpp"
#include "genome/expand.hpp"

namespace quadevo {
namespace {

Genome genome_with_joints(int joints) {
  Genome g;
  for (int j = 0; j < joints; ++j) {
    JointNode node;
    node.neurons.push_back(NeuronNode{});
    g.joints.push_back(node);
  }
  return g;
}

JointAngles test_stance() {
  JointAngles s{};
  for (auto& leg : s) leg = {0.05, 0.3, 0.6, 0.3};
  return s;
}

// Theta distinct per leg and joint so every mapping is visible.
JointSignals test_theta() {
  JointSignals t{};
  for (int leg = 0; leg < kLegs; ++leg)
    for (int j = 0; j < kMaxEvolvedJoints; ++j) t[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)] = 0.1 * (leg + 1) + 0.01 * (j + 1);
  return t;
}

TEST(JointMap, OneJointDrivesHipXOnly) {
  const Network net = expand(genome_with_joints(1));
  JointMapParams p;
  JointAngles out{};
  const auto stance = test_stance();
  const auto theta = test_theta();
  map_joint_targets(net, theta, p, stance, out);
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    EXPECT_DOUBLE_EQ(out[l][kHipX], 0.3 + p.gain * theta[l][0]);
    EXPECT_DOUBLE_EQ(out[l][kKnee], 0.6);  // holds stance
    EXPECT_DOUBLE_EQ(out[l][kAnkle], out[l][kKnee] - out[l][kHipX]);  // eq. 8
    const auto partner = static_cast<std::size_t>(leg ^ 1);
    EXPECT_DOUBLE_EQ(out[l][kHipY], 0.05 + p.hip_y_fallback_gain * (out[l][kHipX] - out[partner][kHipX]));  // eq. 5
  }
  // Left and right hip_y deviations are opposite: a lateral sway.
  EXPECT_DOUBLE_EQ(out[kFrontLeft][kHipY] - 0.05, -(out[kFrontRight][kHipY] - 0.05));
}

TEST(JointMap, TwoJointsDriveHipXAndKnee) {
  const Network net = expand(genome_with_joints(2));
  JointMapParams p;
  JointAngles out{};
  const auto theta = test_theta();
  map_joint_targets(net, theta, p, test_stance(), out);
  EXPECT_DOUBLE_EQ(out[2][kHipX], 0.3 + p.gain * theta[2][0]);
  EXPECT_DOUBLE_EQ(out[2][kKnee], 0.6 + p.gain * theta[2][1]);
  EXPECT_DOUBLE_EQ(out[2][kAnkle], out[2][kKnee] - out[2][kHipX]);
}

TEST(JointMap, ThreeJointsDriveHipY) {
  const Network net = expand(genome_with_joints(3));
  JointMapParams p;
  JointAngles out{};
  const auto theta = test_theta();
  map_joint_targets(net, theta, p, test_stance(), out);
  EXPECT_DOUBLE_EQ(out[1][kHipY], 0.05 + p.gain * theta[1][2]);
  EXPECT_DOUBLE_EQ(out[1][kAnkle], out[1][kKnee] - out[1][kHipX]);
}

TEST(JointMap, FourJointsDriveAnkle) {
  const Network net = expand(genome_with_joints(4));
  JointMapParams p;
  JointAngles out{};
  const auto theta = test_theta();
  map_joint_targets(net, theta, p, test_stance(), out);
  for (int leg = 0; leg < kLegs; ++leg) {
    const auto l = static_cast<std::size_t>(leg);
    EXPECT_DOUBLE_EQ(out[l][kHipX], 0.3 + p.gain * theta[l][0]);
    EXPECT_DOUBLE_EQ(out[l][kKnee], 0.6 + p.gain * theta[l][1]);
    EXPECT_DOUBLE_EQ(out[l][kHipY], 0.05 + p.gain * theta[l][2]);
    EXPECT_DOUBLE_EQ(out[l][kAnkle], 0.3 + p.gain * theta[l][3]);
  }
}

}  // namespace
}  // namespace quadevo
