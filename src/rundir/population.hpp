#pragma once
// What a run's population is made of, as the optimisers keep it and the
// checkpoint stores it.
#include "eval/episode.hpp"
#include "genome/genome.hpp"

namespace quadevo {

// A genome with the score of its episode (a bacterium, in the paper's words).
struct Bacterium {
  Genome genome;
  EpisodeResult result;
};

}  // namespace quadevo
