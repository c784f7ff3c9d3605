#pragma once
// The reality gap between the world and the controller (EpisodeSettings:
// sensor_noise_deg, contact_error, control_delay_samples; docs/deploy.md#robustness):
// noise and flipped contacts on what the controller reads, and a delay on
// what it sends. One per episode loop; nothing is allocated after construction.
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "body/legs.hpp"
#include "cpg/oscillator.hpp"
#include "eval/world.hpp"

namespace quadevo {

class RealityGap {
 public:
  RealityGap(const EpisodeSettings& settings, const JointAngles& stance);

  // Start of an episode: the noise stream of `seed`, the servos' queue full of the stance.
  void reset(std::uint64_t seed);

  // Noise on pitch and roll (rad), contact readings flipped; no change when both are off.
  void perturb(SensorInputs& inputs);

  // The targets the servos get at sample k, given the controller's `targets`
  // of sample k: those of sample k - delay (the stance before).
  const JointAngles& delayed(int k, const JointAngles& targets);

 private:
  double noise_sigma_ = 0.0;  // rad
  double contact_error_ = 0.0;
  int delay_ = 0;             // samples
  JointAngles stance_{};
  std::vector<JointAngles> queue_;  // ring of delay_ + 1 entries
  Rng rng_;
};

}  // namespace quadevo
