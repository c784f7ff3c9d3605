#pragma once
// Small genomes and libraries for the adapt tests.
#include "adapt/library.hpp"
#include "genome/genome.hpp"

namespace quadevo::test {

// `joints` evolved joints with the given neuron counts; every joint's
// neurons inhibit each other (Matsuoka pairs oscillate), alternating
// operators, a diagonal coupling on joint 0 and a pitch synapse on the last
// neuron, so that different shapes give clearly different targets.
// `first_op` is the operator of joint 0's first neuron.
inline Genome shaped_genome(const std::vector<int>& neurons, double weight = 2.0, int first_op = 1) {
  Genome g;
  for (std::size_t j = 0; j < neurons.size(); ++j) {
    JointNode joint;
    for (int k = 0; k < neurons[j]; ++k) {
      NeuronNode n;
      n.op = (k % 2 == 0) ? 1 : -1;
      if (j == 0 && k == 0) n.op = first_op;
      for (int o = 0; o < neurons[j]; ++o)
        if (o != k) n.motor.push_back({LegRelation::kSame, static_cast<int>(j), o, weight});
      if (j > 0) n.motor.push_back({LegRelation::kSame, 0, 0, 1.0});
      if (j == 0 && k == 0) n.motor.push_back({LegRelation::kDiagonal, 0, 0, 0.5});
      if (k + 1 == neurons[j]) n.sensory.push_back({SensorSource::kPitch, 0.3});
      joint.neurons.push_back(n);
    }
    g.joints.push_back(joint);
  }
  return g;
}

inline LibraryEntry entry(const std::string& label, const Genome& g) {
  LibraryEntry e;
  e.label = label;
  e.condition = parse_label(label, "test");
  e.genome = g;
  return e;
}

}  // namespace quadevo::test
