#include "cpg/joint_map.hpp"

namespace quadevo {

void map_joint_targets(const Network& net, const JointSignals& theta, const JointMapParams& params,
                       const JointAngles& stance, JointAngles& targets) {
  const int nj = net.evolved_joints;
  for (int leg = 0; leg < kLegs; ++leg) {
    auto& t = targets[static_cast<std::size_t>(leg)];
    t = stance[static_cast<std::size_t>(leg)];
    for (int j = 0; j < nj; ++j) {
      const auto pj = static_cast<std::size_t>(kEvolvedToPhys[static_cast<std::size_t>(j)]);
      t[pj] += params.gain * theta[static_cast<std::size_t>(leg)][static_cast<std::size_t>(j)];
    }
  }
  // Fallbacks read the driven hip_x and knee of every leg, so they run after.
  if (nj < 3) {
    JointAngles driven = targets;
    for (int leg = 0; leg < kLegs; ++leg) {
      const auto l = static_cast<std::size_t>(leg);
      const auto partner = static_cast<std::size_t>(leg ^ 1);
      targets[l][kHipY] = stance[l][kHipY] + params.hip_y_fallback_gain * (driven[l][kHipX] - driven[partner][kHipX]);
    }
  }
  if (nj < 4) {
    for (auto& t : targets) t[kAnkle] = t[kKnee] - t[kHipX];
  }
}

}  // namespace quadevo
