#include "genome/examples.hpp"

namespace quadevo {

Genome reference_walking_genome() {
  Genome g;
  JointNode hip, knee;
  NeuronNode a, b, k;
  a.motor = {{LegRelation::kSame, 0, 1, 2.0}, {LegRelation::kDiagonal, 0, 0, 0.5}};
  b.motor = {{LegRelation::kSame, 0, 0, 2.0}};
  k.motor = {{LegRelation::kSame, 0, 0, 1.5}};
  k.sensory = {{SensorSource::kOwnFoot, 0.3}};
  hip.neurons = {a, b};
  knee.neurons = {k};
  g.joints = {hip, knee};
  return g;
}

}  // namespace quadevo
