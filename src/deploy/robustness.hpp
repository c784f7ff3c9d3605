#pragma once
// How much of the reality gap a gait survives (docs/deploy.md#robustness):
// the same genome in its own world and in perturbed copies of it (sensor
// noise, contact errors, control delay, heavier body, weaker or slower
// servos, a DC-motor servo, slippery, rough or other rough ground, the other physics
// engine; the ideal robot or servo where the world models a gap or a servo).
// A check before hardware, not a guarantee.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "cpg/network.hpp"
#include "eval/world.hpp"

namespace quadevo {

struct RobustnessCase {
  std::string name;  // short key, e.g. "delay_20ms"
  std::string what;  // what differs from the nominal world
  World world;
  bool stochastic = false;  // depends on the episode seed (noise, contact errors): run several seeds
  // Nonzero: episode s of 1..seeds walks every rough patch of the ground on
  // terrain seed ground_seed_first + s - 1 instead of its own, the same
  // roughness on heightfields no run was scored on (the "other_ground" case).
  std::uint64_t ground_seed_first = 0;
};

// The first terrain seed of the other_ground case: past every seed an
// evolution or a course set uses (1-204 and 20001-55040), so its
// heightfields are unseen.
inline constexpr std::uint64_t kOtherGroundFirstSeed = 70001;

// The standard battery around `nominal` (its first case is `nominal` itself).
std::vector<RobustnessCase> robustness_cases(const World& nominal);

// The transfer cases (issue 38's bar, docs/study.md#transfer), cases of the
// battery above, in this order: 2 control samples of delay (20 ms at the
// default 10 ms), servo torque -30 %, friction x 0.5, torso +25 %, tilt noise
// 3 deg (episode seed 1), and the other engine.
inline constexpr int kTransferCases = 6;
std::vector<RobustnessCase> transfer_cases(const World& nominal);

struct RobustnessResult {
  std::string name, what;
  int episodes = 0;
  double distance_mean = 0.0, distance_min = 0.0;  // m
  double tilt_mean = 0.0;                          // deg
  double fitness_mean = 0.0;
  int falls = 0, diverged = 0;
  // The gait measures (eval/gait_measures.hpp), means over the episodes,
  // but the cost of transport pooled over those that have one: their work
  // over m g times their distances, so that an episode that barely moves
  // does not dominate (NaN: none has one). One episode: its own.
  double stride_hz = 0.0, duty_factor = 0.0, cost_of_transport = NAN, slip_share = 0.0;
};

// Each case once, or over seeds 1..seeds when stochastic (seed replaces the
// episode seed, which drives the noise streams) or on other ground (seed s
// picks the heightfield, the episode seed stays the world's).
std::vector<RobustnessResult> run_robustness(const Network& net, const std::vector<RobustnessCase>& cases, int seeds);

}  // namespace quadevo
