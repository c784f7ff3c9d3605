#pragma once
// The bacterium: one leg's tree of the sensory-motor interconnection
// (paper Section III-A, Fig. 2a). Root -> joint nodes -> neuron nodes ->
// synapses. The tree is mirrored onto all four legs by expand()
// (genome/expand.hpp); synapse sources are therefore leg-relative.
// File format: docs/formats.md.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.hpp"

namespace quadevo {

// Which leg a source sits on, relative to the receiving neuron's leg. Its
// value XORed with the leg index gives the source leg (cpg/network.hpp).
enum class LegRelation : std::uint8_t { kSame = 0, kLateral = 1, kFrontBack = 2, kDiagonal = 3 };

// A motor synapse w_ij from neuron `neuron` of evolved joint `joint` on leg
// `leg` (relative) into the owning neuron. weight in [p_min, p_max].
struct MotorSynapse {
  LegRelation leg = LegRelation::kSame;
  int joint = 0;
  int neuron = 0;
  double weight = 0.0;
  bool operator==(const MotorSynapse&) const = default;
};

// Sensory sources relative to the receiving neuron's leg.
enum class SensorSource : std::uint8_t {
  kPitch = 0,          // body pitch (rad), same for every leg
  kRoll = 1,           // body roll (rad), sign flipped on the right legs
  kOwnFoot = 2,        // contact of the neuron's own foot (0/1)
  kLateralFoot = 3,    // contact of the left-right mirror leg
  kFrontBackFoot = 4,  // contact of the front-back mirror leg
  kDiagonalFoot = 5,   // contact of the diagonal leg
};
constexpr int kSensorSources = 6;

// A sensory synapse m_il. weight in [sensor_min, sensor_max].
struct SensorSynapse {
  SensorSource source = SensorSource::kPitch;
  double weight = 0.0;
  bool operator==(const SensorSynapse&) const = default;
};

struct NeuronNode {
  int op = 1;  // joint operator J: +1, -1 or 0
  std::vector<MotorSynapse> motor;
  std::vector<SensorSynapse> sensory;
  bool operator==(const NeuronNode&) const = default;
};

struct JointNode {
  std::vector<NeuronNode> neurons;
  bool operator==(const JointNode&) const = default;
};

struct Genome {
  std::vector<JointNode> joints;
  bool operator==(const Genome&) const = default;

  int joint_count() const { return static_cast<int>(joints.size()); }
  int neurons_per_leg() const;
  // "2;2": neurons per joint, as in generations.csv.
  std::string neurons_per_joint_text() const;
};

// The search space (Table II and docs/model.md).
struct GenomeLimits {
  int joints_min = 1, joints_max = 3;    // N^joint; at most 4 (the ankle)
  int neurons_min = 1, neurons_max = 4;  // N^neuron per joint
  double weight_min = 0.0, weight_max = 4.0;         // p_min, p_max of motor synapses
  double sensor_min = -1.0, sensor_max = 1.0;        // sensory weights
  double motor_density = 0.1;    // chance that a possible motor synapse exists in a random neuron
  double sensor_density = 0.25;  // chance that a sensory synapse exists in a random neuron
};

// A node of the tree. neuron < 0 names the joint node `joint` (its subtree is
// the joint's neurons); otherwise the neuron node (its subtree: its synapses).
struct NodeRef {
  int joint = 0;
  int neuron = -1;
  bool is_joint() const { return neuron < 0; }
  bool operator==(const NodeRef&) const = default;
};

}  // namespace quadevo
