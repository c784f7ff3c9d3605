#pragma once
// Shared by the optimisers' sources only.
#include <atomic>
#include <cstdint>
#include <memory>

#include "bp/optimiser.hpp"

namespace quadevo {

// Phases of the random streams: Rng::stream(seed, {phase, generation, individual}).
// kInitPhase is Bacterial Programming's, so BP, the GA and random search
// start from the same generation 0.
enum OptimiserPhase : std::uint64_t { kInitPhase = 1, kGaPhase = 11, kRandomPhase = 12, kCmaesPhase = 13 };

std::unique_ptr<Optimiser> make_cmaes(const RunConfig& config, BatchEvaluator& evaluator, const std::atomic<bool>* stop);

}  // namespace quadevo
