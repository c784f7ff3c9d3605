#pragma once
// The expanded oscillator network: the constant model that one genome becomes
// (genome/expand.hpp) and that the control loop runs. Stored flat, in
// compressed-row form; nothing here changes while an episode runs.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "body/legs.hpp"

namespace quadevo {

// The evolved joints drive physical joints in this order (paper eqs. 5-8,
// docs/model.md): 1st -> hip-x, 2nd -> knee, 3rd -> hip-y, 4th -> ankle.
constexpr int kMaxEvolvedJoints = 4;
inline constexpr std::array<int, kMaxEvolvedJoints> kEvolvedToPhys = {kHipX, kKnee, kHipY, kAnkle};

// The 6 sensory inputs s_l, absolute (not leg-relative).
constexpr int kSensors = 6;
enum Sensor : int { kPitch = 0, kRoll = 1, kContact0 = 2 };  // contact of leg L = kContact0 + L

struct Network {
  int evolved_joints = 0;   // joints driven by neurons, per leg (1..4)
  int neurons_per_leg = 0;  // N^neuron of one leg; global index i = leg*neurons_per_leg + local

  // Per neuron (size n).
  std::vector<std::int8_t> op;      // joint operator J in {+1, -1, 0}
  std::vector<std::int16_t> leg;    // leg of the neuron
  std::vector<std::int16_t> joint;  // evolved joint index (0-based) within its leg

  // Neurons of (leg, evolved joint j) are [joint_begin[leg*evolved_joints + j],
  // joint_begin[leg*evolved_joints + j + 1]); size kLegs*evolved_joints + 1.
  std::vector<int> joint_begin;

  // Motor synapses into neuron i: [motor_begin[i], motor_begin[i+1]).
  // motor_gain = w_ij * J_j, folded at expansion so eq. 1's term is
  // -sum(motor_gain * y_j).
  std::vector<int> motor_begin;
  std::vector<int> motor_src;
  std::vector<double> motor_gain;
  std::vector<double> motor_weight;  // w_ij as in the genome, for reports

  // Sensory synapses into neuron i: [sensor_begin[i], sensor_begin[i+1]);
  // sensor_src is an absolute Sensor index, sensor_weight already carries the
  // mirror's sign (roll flips on the right side).
  std::vector<int> sensor_begin;
  std::vector<int> sensor_src;
  std::vector<double> sensor_weight;

  int neuron_count() const { return static_cast<int>(op.size()); }
  int motor_synapse_count() const { return static_cast<int>(motor_src.size()); }
  int sensor_synapse_count() const { return static_cast<int>(sensor_src.size()); }
  // Name of neuron i for headers, e.g. "leg2.j1.n0".
  std::string neuron_name(int i) const;
  // Check internal consistency (sizes, index ranges); throws std::logic_error.
  void check() const;
};

// Cost of one control step, for the paper's computational-cost claim.
struct NetworkCost {
  int neurons = 0;
  int synapses = 0;             // motor + sensory
  long multiply_adds = 0;       // per control step: synapses + neuron dynamics, times RK stages*substeps
};
NetworkCost network_cost(const Network& net, int substeps);
// The conventional CPG the paper compares against: 2 mutually inhibiting
// neurons per joint on all 16 joints, each inhibited by its partner.
NetworkCost conventional_cost(int substeps);

}  // namespace quadevo
