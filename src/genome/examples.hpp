#pragma once
// Hand-built genomes with known behaviour, for benchmarks, tests and docs.
#include "genome/genome.hpp"

namespace quadevo {

// hip_x: a mutually inhibiting pair (weight 2, inside Matsuoka's oscillation
// range) coupled to the diagonal leg; knee: one neuron fed by hip_x and by its
// own foot. It oscillates open loop and walks on flat ground without falling,
// so its episodes run the full length.
Genome reference_walking_genome();

}  // namespace quadevo
