#include "genome/phenotype.hpp"

#include <cstring>
#include <vector>

#include "core/rng.hpp"

namespace quadevo {

namespace {

// Index of (joint, neuron) in the leg tree, joint-major.
std::vector<int> first_neuron_of_joints(const Genome& g) {
  std::vector<int> first(g.joints.size() + 1, 0);
  for (std::size_t j = 0; j < g.joints.size(); ++j)
    first[j + 1] = first[j] + static_cast<int>(g.joints[j].neurons.size());
  return first;
}

// The gain a motor synapse has in eq. 1 (its source's J folded in under the paper's coupling).
double motor_gain(const Genome& g, const MotorSynapse& s, CouplingMode coupling) {
  if (coupling == CouplingMode::kInhibitory) return s.weight;
  const int op = g.joints[static_cast<std::size_t>(s.joint)].neurons[static_cast<std::size_t>(s.neuron)].op;
  return s.weight * op;
}

void put(std::string& out, std::uint64_t x) {
  char b[8];
  std::memcpy(b, &x, 8);
  out.append(b, 8);
}
void put(std::string& out, double x) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, 8);
  put(out, bits);
}

std::uint64_t hash_bytes(const std::string& bytes, std::uint64_t seed) {
  std::uint64_t h = mix64(seed ^ bytes.size());
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t w;
    std::memcpy(&w, bytes.data() + i, 8);
    h = mix64(h ^ mix64(w + seed));
  }
  std::uint64_t tail = 0;
  std::memcpy(&tail, bytes.data() + i, bytes.size() - i);
  return mix64(h ^ mix64(tail ^ (seed << 1)));
}

}  // namespace

std::vector<bool> heard_neurons(const Genome& g, CouplingMode coupling) {
  const std::vector<int> first = first_neuron_of_joints(g);
  std::vector<bool> heard(static_cast<std::size_t>(first.back()), false);
  for (std::size_t j = 0; j < g.joints.size(); ++j)
    for (std::size_t n = 0; n < g.joints[j].neurons.size(); ++n)
      heard[static_cast<std::size_t>(first[j]) + n] = g.joints[j].neurons[n].op != 0;
  // Sources of heard neurons are heard (the tree is mirrored on every leg, so
  // a relation to another leg still reaches a heard copy there).
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t j = 0; j < g.joints.size(); ++j) {
      for (std::size_t n = 0; n < g.joints[j].neurons.size(); ++n) {
        if (!heard[static_cast<std::size_t>(first[j]) + n]) continue;
        for (const MotorSynapse& s : g.joints[j].neurons[n].motor) {
          const auto src = static_cast<std::size_t>(first[static_cast<std::size_t>(s.joint)] + s.neuron);
          if (!heard[src] && motor_gain(g, s, coupling) != 0.0) heard[src] = changed = true;
        }
      }
    }
  }
  return heard;
}

std::string canonical_phenotype(const Genome& g, CouplingMode coupling) {
  const std::vector<bool> heard = heard_neurons(g, coupling);
  std::string out;
  out.reserve(256);
  put(out, static_cast<std::uint64_t>(coupling));
  put(out, static_cast<std::uint64_t>(g.joints.size()));
  std::size_t index = 0;
  for (const JointNode& joint : g.joints) {
    put(out, static_cast<std::uint64_t>(joint.neurons.size()));
    for (const NeuronNode& neuron : joint.neurons) {
      const bool h = heard[index++];
      put(out, static_cast<std::uint64_t>(static_cast<std::int64_t>(neuron.op) + 8) | (h ? 0x100u : 0u));
      if (!h) continue;
      for (const MotorSynapse& s : neuron.motor) {
        const double gain = motor_gain(g, s, coupling);
        if (gain == 0.0) continue;
        put(out, std::uint64_t{0x4d00000000000000} | (static_cast<std::uint64_t>(s.leg) << 32) |
                     (static_cast<std::uint64_t>(s.joint) << 16) | static_cast<std::uint64_t>(s.neuron));
        put(out, gain);
      }
      for (const SensorSynapse& s : neuron.sensory) {
        if (s.weight == 0.0) continue;
        put(out, std::uint64_t{0x5300000000000000} | static_cast<std::uint64_t>(s.source));
        put(out, s.weight);
      }
      put(out, ~std::uint64_t{0});  // end of this neuron's synapses
    }
  }
  return out;
}

PhenotypeKey phenotype_key(const Genome& g, CouplingMode coupling) {
  const std::string bytes = canonical_phenotype(g, coupling);
  return {hash_bytes(bytes, 0x51ed270b27cbf3a1ULL), hash_bytes(bytes, 0x2545f4914f6cdd1dULL)};
}

}  // namespace quadevo
