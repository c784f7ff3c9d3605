#pragma once
// Tree operations that Bacterial Programming needs. Every operator takes the
// Rng first and leaves a genome that validate() accepts under the same limits.
#include <optional>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "genome/genome.hpp"

namespace quadevo {

// All nodes below the root, in tree order: joint 0, its neurons, joint 1, ...
std::vector<NodeRef> enumerate_nodes(const Genome& g);

// A random genome under `limits`; `joints` / `neurons_per_joint` fix those
// counts when given (they must lie within the limits).
Genome random_genome(Rng& rng, const GenomeLimits& limits, std::optional<int> joints = std::nullopt,
                     std::optional<int> neurons_per_joint = std::nullopt);

// Replace the subtree under `node` at random (paper Section III-B).
//  - joint node: new neurons (count, operators, synapses) for that joint, and
//    possibly a joint added or removed, within [joints_min, joints_max];
//  - neuron node: new motor and sensory synapses and weights.
// Synapses elsewhere that point at neurons that no longer exist are dropped.
void mutate_node(Rng& rng, Genome& g, NodeRef node, const GenomeLimits& limits);

// A local step for a neuron node (bp.mutation = "perturb"): each of its motor
// and sensory weights moves by a Gaussian step of sigma * (its range), clamped
// into the range; its synapses and operator stay. `sigma` > 0.
void perturb_neuron(Rng& rng, Genome& g, NodeRef neuron, double sigma, const GenomeLimits& limits);

// Gene transfer (Section III-C): copy the subtree at `from` in `src` over the
// subtree at `to` in `dst`. Both must be of the same kind (joint/neuron).
// The result is repaired to stay valid.
void transfer_subtree(const Genome& src, NodeRef from, Genome& dst, NodeRef to, const GenomeLimits& limits);

// Drop dangling, duplicate and self synapses; clamp weights into range.
void repair(Genome& g, const GenomeLimits& limits);

// Empty when valid; otherwise a message that names the path inside the
// genome, e.g. "joints[1].neurons[0].motor[2].neuron: expected 0..1, got 3".
std::optional<std::string> validate(const Genome& g, const GenomeLimits& limits);

}  // namespace quadevo
