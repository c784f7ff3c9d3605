#pragma once
// Small builders and comparisons shared by the genome tests.
#include <bit>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "genome/genome.hpp"

namespace quadevo::test {

// A genome whose joints have the given operators (one entry per neuron) and no synapses.
inline Genome genome_with_ops(std::initializer_list<std::initializer_list<int>> joints) {
  Genome g;
  for (const auto& ops : joints) {
    JointNode j;
    for (int op : ops) j.neurons.push_back(NeuronNode{op, {}, {}});
    g.joints.push_back(j);
  }
  return g;
}

// Every neuron inhibited by the other neurons of its joint on the same leg.
inline void add_mutual_inhibition(Genome& g, double weight) {
  for (int j = 0; j < g.joint_count(); ++j) {
    auto& neurons = g.joints[static_cast<std::size_t>(j)].neurons;
    for (int k = 0; k < static_cast<int>(neurons.size()); ++k)
      for (int kk = 0; kk < static_cast<int>(neurons.size()); ++kk)
        if (kk != k) neurons[static_cast<std::size_t>(k)].motor.push_back({LegRelation::kSame, j, kk, weight});
  }
}

// Equal structure and bit-identical weights (operator== treats -0.0 == 0.0).
inline bool bit_identical(const Genome& a, const Genome& b) {
  if (!(a == b)) return false;
  for (std::size_t j = 0; j < a.joints.size(); ++j)
    for (std::size_t k = 0; k < a.joints[j].neurons.size(); ++k) {
      const auto& na = a.joints[j].neurons[k];
      const auto& nb = b.joints[j].neurons[k];
      for (std::size_t m = 0; m < na.motor.size(); ++m)
        if (std::bit_cast<std::uint64_t>(na.motor[m].weight) != std::bit_cast<std::uint64_t>(nb.motor[m].weight))
          return false;
      for (std::size_t m = 0; m < na.sensory.size(); ++m)
        if (std::bit_cast<std::uint64_t>(na.sensory[m].weight) != std::bit_cast<std::uint64_t>(nb.sensory[m].weight))
          return false;
    }
  return true;
}

inline int motor_synapses(const Genome& g) {
  int n = 0;
  for (const auto& j : g.joints)
    for (const auto& nn : j.neurons) n += static_cast<int>(nn.motor.size());
  return n;
}

}  // namespace quadevo::test
