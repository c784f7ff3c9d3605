#pragma once
// From joint-level signals Theta (eq. 4) to the 16 joint-angle targets
// (eqs. 5-8), JointAngles (body/legs.hpp, leg-local angles): the sole's pitch
// is hip_x - knee + ankle, so ankle = knee - hip_x keeps the foot level.
#include "body/legs.hpp"
#include "cpg/network.hpp"
#include "cpg/oscillator.hpp"
#include "cpg/params.hpp"

namespace quadevo {

// Evolved joint j drives kEvolvedToPhys[j] as stance + gain * Theta_j.
// Joints that no neuron drives follow the paper's fallbacks:
//   hip_y (eq. 5): stance + fallback_gain * (hip_x(own) - hip_x(lateral partner)),
//                  i.e. theta_1^(l) - theta_1^(r) on the left, mirrored on the right;
//   knee:          holds its stance angle (no formula applies);
//   ankle (eq. 8): knee - hip_x, which keeps the sole level.
void map_joint_targets(const Network& net, const JointSignals& theta, const JointMapParams& params,
                       const JointAngles& stance, JointAngles& targets);

}  // namespace quadevo
