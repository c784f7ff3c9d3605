#include "body/legs.hpp"

namespace quadevo {

const char* leg_name(int leg) {
  static const char* const names[kLegs] = {"leg1", "leg2", "leg3", "leg4"};
  return (leg >= 0 && leg < kLegs) ? names[leg] : "leg?";
}

const char* phys_joint_name(int joint) {
  static const char* const names[kJointsPerLeg] = {"hip_y", "hip_x", "knee", "ankle"};
  return (joint >= 0 && joint < kJointsPerLeg) ? names[joint] : "joint?";
}

}  // namespace quadevo
