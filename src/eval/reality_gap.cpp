#include "eval/reality_gap.hpp"

#include <cmath>

namespace quadevo {

namespace {
constexpr std::uint64_t kGapStreamTag = 0x7265616c69747947ULL;  // "realityG": the gap's own stream of the episode seed
}

RealityGap::RealityGap(const EpisodeSettings& s, const JointAngles& stance)
    : noise_sigma_(s.sensor_noise_deg * M_PI / 180.0),
      contact_error_(s.contact_error),
      delay_(s.control_delay_samples),
      stance_(stance),
      queue_(static_cast<std::size_t>(s.control_delay_samples) + 1, stance),
      rng_(Rng::stream(s.seed, {kGapStreamTag})) {}

void RealityGap::reset(std::uint64_t seed) {
  rng_ = Rng::stream(seed, {kGapStreamTag});
  for (auto& t : queue_) t = stance_;
}

void RealityGap::perturb(SensorInputs& inputs) {
  if (noise_sigma_ > 0.0) {
    inputs[kPitch] += noise_sigma_ * rng_.normal();
    inputs[kRoll] += noise_sigma_ * rng_.normal();
  }
  if (contact_error_ > 0.0) {
    for (int leg = 0; leg < kLegs; ++leg) {
      double& c = inputs[static_cast<std::size_t>(kContact0 + leg)];
      if (rng_.chance(contact_error_)) c = 1.0 - c;
    }
  }
}

const JointAngles& RealityGap::delayed(int k, const JointAngles& targets) {
  if (delay_ == 0) return targets;
  const auto ring = static_cast<std::size_t>(delay_ + 1);
  queue_[static_cast<std::size_t>(k) % ring] = targets;
  return queue_[static_cast<std::size_t>(k + 1) % ring];
}

}  // namespace quadevo
