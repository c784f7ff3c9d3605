#pragma once
// The phenotype key of a genome: a 128-bit hash of what an episode can see of
// it. Two genomes with the same key expand to networks whose joint signals are
// the same, bit for bit, as long as every inner state stays bounded
// (OscillatorState::bounded), so in one world they score the same (docs/performance.md#phenotype-cache).
//
// What an episode cannot see, and the key leaves out:
// - a silent neuron: one that reaches no joint signal. A neuron with J != 0
//   feeds eq. 4; under the paper's coupling a source's gain in eq. 1 is
//   w * J_src, so a J = 0 neuron feeds no one; under the inhibitory coupling
//   it is w, so a J = 0 neuron is heard if it feeds a heard neuron with w != 0.
//   Every synapse into a silent neuron is dead; its place (its index, which
//   sets the initial inner states of the neurons after it) is kept.
// - a synapse whose gain is zero (it adds an exact 0 to its sum);
// - a sensory synapse of weight 0.
// What is kept is kept in the genome's own order, since the order of a sum of
// doubles matters.
#include <cstdint>
#include <string>

#include "cpg/params.hpp"
#include "genome/genome.hpp"

namespace quadevo {

struct PhenotypeKey {
  std::uint64_t hi = 0, lo = 0;
  bool operator==(const PhenotypeKey&) const = default;
};

struct PhenotypeKeyHash {
  std::size_t operator()(const PhenotypeKey& k) const { return static_cast<std::size_t>(k.hi ^ (k.lo * 0x9e3779b97f4a7c15ULL)); }
};

// The canonical bytes that the key hashes (for tests and debugging).
std::string canonical_phenotype(const Genome& genome, CouplingMode coupling);
PhenotypeKey phenotype_key(const Genome& genome, CouplingMode coupling);

// Per neuron of the leg tree (joint-major order): does it reach a joint signal?
std::vector<bool> heard_neurons(const Genome& genome, CouplingMode coupling);

}  // namespace quadevo
