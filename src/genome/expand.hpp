#pragma once
// Symmetric expansion (Section III-A, Fig. 2b): one leg's tree becomes the
// four-leg network by mirroring left<->right and front<->back. The rule is in
// docs/model.md.
#include "cpg/network.hpp"
#include "genome/genome.hpp"

namespace quadevo {

// Neuron (leg, joint, k) gets global index leg*N_leg + (neurons of joints
// before `joint`) + k, i.e. i = (leg-1)*N^neuron + l of the paper.
// A motor synapse (rel, jj, kk, w) into a neuron on leg L reads neuron
// (L ^ rel, jj, kk) with gain w * J_src. Sensor sources map to absolute
// sensors; roll's weight flips sign on right legs.
Network expand(const Genome& g);

}  // namespace quadevo
