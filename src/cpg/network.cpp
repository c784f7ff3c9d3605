#include "cpg/network.hpp"

#include <stdexcept>

namespace quadevo {

std::string Network::neuron_name(int i) const {
  const auto k = static_cast<std::size_t>(i);
  const int lg = leg[k];
  const int j = joint[k];
  const int first = joint_begin[static_cast<std::size_t>(lg * evolved_joints + j)];
  return std::string(leg_name(lg)) + "." + phys_joint_name(kEvolvedToPhys[static_cast<std::size_t>(j)]) +
         ".n" + std::to_string(i - first);
}

void Network::check() const {
  const int n = neuron_count();
  auto fail = [](const std::string& what) { throw std::logic_error("Network: " + what); };
  if (evolved_joints < 0 || evolved_joints > kMaxEvolvedJoints) fail("evolved_joints out of range");
  if (n != kLegs * neurons_per_leg) fail("neuron count is not 4 * neurons_per_leg");
  if (leg.size() != op.size() || joint.size() != op.size()) fail("per-neuron sizes differ");
  if (joint_begin.size() != static_cast<std::size_t>(kLegs * evolved_joints + 1)) fail("joint_begin size");
  if (!joint_begin.empty() && (joint_begin.front() != 0 || joint_begin.back() != n)) fail("joint_begin bounds");
  if (motor_begin.size() != static_cast<std::size_t>(n + 1) || sensor_begin.size() != static_cast<std::size_t>(n + 1))
    fail("row index sizes");
  if (motor_begin.back() != motor_synapse_count() || motor_gain.size() != motor_src.size() ||
      motor_weight.size() != motor_src.size())
    fail("motor synapse sizes");
  if (sensor_begin.back() != sensor_synapse_count() || sensor_weight.size() != sensor_src.size())
    fail("sensor synapse sizes");
  for (int s : motor_src)
    if (s < 0 || s >= n) fail("motor source out of range");
  for (int s : sensor_src)
    if (s < 0 || s >= kSensors) fail("sensor source out of range");
}

NetworkCost network_cost(const Network& net, int substeps) {
  NetworkCost c;
  c.neurons = net.neuron_count();
  c.synapses = net.motor_synapse_count() + net.sensor_synapse_count();
  // Per derivative evaluation: one multiply-add per synapse, and 4 for the
  // neuron's own terms (u, b*v, and the two in dv). RK4 has 4 evaluations.
  const long per_eval = c.synapses + 4L * c.neurons;
  c.multiply_adds = per_eval * 4L * substeps;
  return c;
}

NetworkCost conventional_cost(int substeps) {
  NetworkCost c;
  c.neurons = 2 * kLegs * kJointsPerLeg;
  c.synapses = c.neurons;  // each neuron inhibited by its partner
  c.multiply_adds = (c.synapses + 4L * c.neurons) * 4L * substeps;
  return c;
}

}  // namespace quadevo
